#include "cli/options.h"

#include <gtest/gtest.h>

#include "base/image.h"
#include "cli/window_help.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <regex>
#include <string>
#include <variant>
#include <vector>

namespace {

using ps::cli::BenchFramesOptions;
using ps::cli::MeshChoice;
using ps::cli::NormalMapOptions;
using ps::cli::ParseOutcome;
using ps::cli::ProbeOptions;
using ps::cli::RenderOptions;
using ps::cli::WindowOptions;

constexpr int kUsageError = 2;

// Parses the arguments after the program name, which is supplied here.
ParseOutcome parse(std::initializer_list<const char*> args) {
  std::vector<const char*> argv{"ProgrammableShading"};
  argv.insert(argv.end(), args.begin(), args.end());
  return ps::cli::parseCommandLine(int(argv.size()), argv.data());
}

// The outcome is a usage error: no command, exit code 2 and something on stderr.
void expectUsageError(const ParseOutcome& outcome) {
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, kUsageError);
  EXPECT_FALSE(outcome.error.empty());
  EXPECT_NE(outcome.error.find("--help"), std::string::npos) << outcome.error;
  EXPECT_TRUE(outcome.output.empty());
}

template <class T>
T commandAs(const ParseOutcome& outcome) {
  EXPECT_TRUE(outcome.error.empty()) << outcome.error;
  if (!outcome.command || !std::holds_alternative<T>(*outcome.command)) {
    ADD_FAILURE() << "the parse gave no command of the expected kind; error: " << outcome.error;
    return T{};
  }
  return std::get<T>(*outcome.command);
}

// ---- the window (no subcommand) ----

TEST(CliWindow, NoArgumentsGiveTheDefaults) {
  const ParseOutcome outcome = parse({});
  ASSERT_TRUE(outcome.command.has_value()) << outcome.error;
  ASSERT_TRUE(std::holds_alternative<WindowOptions>(*outcome.command));
  const auto& w = std::get<WindowOptions>(*outcome.command);
  EXPECT_EQ(w.files.vertex, "shaders/default.vert");
  EXPECT_EQ(w.files.fragment, "shaders/phong.frag");
  EXPECT_EQ(w.files.lightProbe, "images/lightprobe.jpg");
  EXPECT_EQ(w.files.normalMap, "images/normalmap.png");
  EXPECT_EQ(w.samples, 4);
  EXPECT_EQ(w.windowSize.width, 1024);
  EXPECT_EQ(w.windowSize.height, 768);
  EXPECT_EQ(outcome.exitCode, 0);
  EXPECT_TRUE(outcome.output.empty());
  EXPECT_TRUE(outcome.error.empty());
}

TEST(CliWindow, FourPositionalsInOrder) {
  const auto w = commandAs<WindowOptions>(parse({"a.vert", "b.frag", "probe.hdr", "normals.png"}));
  EXPECT_EQ(w.files.vertex, "a.vert");
  EXPECT_EQ(w.files.fragment, "b.frag");
  EXPECT_EQ(w.files.lightProbe, "probe.hdr");
  EXPECT_EQ(w.files.normalMap, "normals.png");
}

TEST(CliWindow, RedrawPolicyAndFrameLog) {
  const auto plain = commandAs<WindowOptions>(parse({}));
  EXPECT_EQ(plain.redrawScene, ps::cli::RedrawChoice::OnChange);
  EXPECT_TRUE(plain.frameLog.empty());
  const auto measured = commandAs<WindowOptions>(parse({"--redraw-scene", "always", "--frame-log", "f.txt"}));
  EXPECT_EQ(measured.redrawScene, ps::cli::RedrawChoice::Always);
  EXPECT_EQ(measured.frameLog, "f.txt");
  EXPECT_EQ(commandAs<WindowOptions>(parse({"--redraw-scene", "whole"})).redrawScene, ps::cli::RedrawChoice::Whole);
  const auto bad = parse({"--redraw-scene", "sometimes"});
  EXPECT_FALSE(bad.command);
  EXPECT_NE(bad.error.find("on-change"), std::string::npos) << bad.error;
}

TEST(CliWindow, ViewportQuality) {
  EXPECT_EQ(commandAs<WindowOptions>(parse({})).viewportQuality, ps::cli::ViewportQualityChoice::Auto);
  EXPECT_EQ(commandAs<WindowOptions>(parse({"--viewport-quality", "fast"})).viewportQuality,
            ps::cli::ViewportQualityChoice::Fast);
  EXPECT_EQ(commandAs<WindowOptions>(parse({"--viewport-quality", "full"})).viewportQuality,
            ps::cli::ViewportQualityChoice::Full);
  const auto bad = parse({"--viewport-quality", "best"});
  EXPECT_FALSE(bad.command);
  EXPECT_NE(bad.error.find("fast"), std::string::npos) << bad.error;
}

TEST(CliWindow, BuildThread) {
  EXPECT_EQ(commandAs<WindowOptions>(parse({})).buildThread, ps::cli::BuildThreadChoice::On);
  EXPECT_EQ(commandAs<WindowOptions>(parse({"--build-thread", "off"})).buildThread, ps::cli::BuildThreadChoice::Off);
  EXPECT_EQ(commandAs<WindowOptions>(parse({"--build-thread", "on"})).buildThread, ps::cli::BuildThreadChoice::On);
  const auto bad = parse({"--build-thread", "maybe"});
  EXPECT_FALSE(bad.command);
  EXPECT_NE(bad.error.find("off"), std::string::npos) << bad.error;
}

TEST(CliWindow, FewerPositionalsKeepTheRestAtDefaults) {
  const auto one = commandAs<WindowOptions>(parse({"mine.vert"}));
  EXPECT_EQ(one.files.vertex, "mine.vert");
  EXPECT_EQ(one.files.fragment, "shaders/phong.frag");
  EXPECT_EQ(one.files.lightProbe, "images/lightprobe.jpg");
  EXPECT_EQ(one.files.normalMap, "images/normalmap.png");

  const auto two = commandAs<WindowOptions>(parse({"mine.vert", "mine.frag"}));
  EXPECT_EQ(two.files.vertex, "mine.vert");
  EXPECT_EQ(two.files.fragment, "mine.frag");
  EXPECT_EQ(two.files.lightProbe, "images/lightprobe.jpg");
  EXPECT_EQ(two.files.normalMap, "images/normalmap.png");

  const auto three = commandAs<WindowOptions>(parse({"mine.vert", "mine.frag", "mine.jpg"}));
  EXPECT_EQ(three.files.lightProbe, "mine.jpg");
  EXPECT_EQ(three.files.normalMap, "images/normalmap.png");
}

TEST(CliWindow, BadWindowSizeIsAUsageError) {
  expectUsageError(parse({"--window-size", "12"}));
  expectUsageError(parse({"--window-size", "0x768"}));
}

TEST(CliWindow, WindowSizeAndSamples) {
  const auto w = commandAs<WindowOptions>(parse({"--window-size", "640x480", "--samples", "8"}));
  EXPECT_EQ(w.windowSize.width, 640);
  EXPECT_EQ(w.windowSize.height, 480);
  EXPECT_EQ(w.samples, 8);
}

TEST(CliWindow, TooManyPositionalsIsAUsageError) {
  expectUsageError(parse({"a.vert", "b.frag", "c.jpg", "d.png", "e.extra"}));
}

TEST(CliWindow, UnknownOptionIsAUsageError) {
  const ParseOutcome outcome = parse({"--no-such-option"});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("--no-such-option"), std::string::npos) << outcome.error;
}

TEST(CliWindow, SamplesMustBeASupportedCount) {
  expectUsageError(parse({"--samples", "3"}));
  expectUsageError(parse({"--samples", "32"}));
  expectUsageError(parse({"--samples", "many"}));
}

// ---- render ----

TEST(CliRender, OutIsRequired) {
  const ParseOutcome outcome = parse({"render"});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("--out"), std::string::npos) << outcome.error;
}

TEST(CliRender, DefaultsWithOnlyOut) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "frame.png"}));
  EXPECT_EQ(r.out, "frame.png");
  EXPECT_EQ(r.mesh, MeshChoice::Plane);
  EXPECT_EQ(r.size.width, 1024);
  EXPECT_EQ(r.size.height, 768);
  EXPECT_EQ(r.time, 0.0f);
  EXPECT_EQ(r.samples, 4);
  EXPECT_EQ(r.files.vertex, "shaders/default.vert");
  EXPECT_EQ(r.files.fragment, "shaders/phong.frag");
  EXPECT_EQ(r.files.lightProbe, "images/lightprobe.jpg");
  EXPECT_EQ(r.files.normalMap, "images/normalmap.png");
}

TEST(CliRender, ShortOutFlag) {
  const auto r = commandAs<RenderOptions>(parse({"render", "-o", "short.exr"}));
  EXPECT_EQ(r.out, "short.exr");
}

TEST(CliRender, AllOptions) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "t.png", "--mesh", "teapot", "--size",
                                                 "320x200", "--time", "1.5", "--samples", "0"}));
  EXPECT_EQ(r.out, "t.png");
  EXPECT_EQ(r.mesh, MeshChoice::Teapot);
  EXPECT_EQ(r.size.width, 320);
  EXPECT_EQ(r.size.height, 200);
  EXPECT_FLOAT_EQ(r.time, 1.5f);
  EXPECT_EQ(r.samples, 0);
}

TEST(CliRender, PositionalsAfterRenderGoToRender) {
  const auto r = commandAs<RenderOptions>(parse({"render", "x.vert", "y.frag", "--out", "o.png"}));
  EXPECT_EQ(r.files.vertex, "x.vert");
  EXPECT_EQ(r.files.fragment, "y.frag");
  EXPECT_EQ(r.files.lightProbe, "images/lightprobe.jpg");
  EXPECT_EQ(r.files.normalMap, "images/normalmap.png");
}

TEST(CliRender, MeshNameIgnoresCase) {
  EXPECT_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "TEAPOT"})).mesh,
            MeshChoice::Teapot);
  EXPECT_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "TeaPot"})).mesh,
            MeshChoice::Teapot);
  EXPECT_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "Plane"})).mesh,
            MeshChoice::Plane);
  EXPECT_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "plane"})).mesh,
            MeshChoice::Plane);
}

TEST(CliRender, UnknownMeshIsAUsageError) {
  expectUsageError(parse({"render", "--out", "o.png", "--mesh", "cone"}));
  expectUsageError(parse({"render", "--out", "o.png", "--mesh", "obj"}));
  expectUsageError(parse({"render", "--out", "o.png", "--mesh", ".obj"}));
}

TEST(CliRender, EveryBuiltInMeshAndAnObjFile) {
  const std::pair<const char*, MeshChoice> named[] = {{"quad", MeshChoice::Quad},     {"sphere", MeshChoice::Sphere},
                                                      {"Cube", MeshChoice::Cube},     {"TORUS", MeshChoice::Torus},
                                                      {"teapot", MeshChoice::Teapot}, {"plane", MeshChoice::Plane}};
  for (const auto& [name, kind] : named) {
    const auto r = commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", name}));
    EXPECT_EQ(r.mesh, kind) << name;
    EXPECT_TRUE(r.files.mesh.empty()) << name;
  }
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "models/Boat.OBJ"}));
  EXPECT_EQ(r.mesh, MeshChoice::Obj);
  EXPECT_EQ(r.files.mesh, "models/Boat.OBJ");
  EXPECT_TRUE(r.fitMesh);
  EXPECT_FALSE(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--mesh", "b.obj", "--no-fit"})).fitMesh);
  const auto w = commandAs<WindowOptions>(parse({"--mesh", "torus"}));
  EXPECT_EQ(w.mesh, MeshChoice::Torus);
  EXPECT_FALSE(commandAs<WindowOptions>(parse({"--mesh", "b.obj", "--no-fit"})).fitMesh);
}

// `ProgrammableShading shader.frag`: one fragment shader alone goes on the
// quad with the built-in vertex shader; a vertex shader alone keeps its place.
TEST(CliFragmentAlone, AFragmentShaderAloneGetsTheQuad) {
  const auto w = commandAs<WindowOptions>(parse({"plasma.frag"}));
  EXPECT_EQ(w.files.fragment, "plasma.frag");
  EXPECT_EQ(w.files.vertex, "shaders/quad.vert");
  EXPECT_EQ(w.mesh, MeshChoice::Quad);
  const auto r = commandAs<RenderOptions>(parse({"render", "a/b.FS", "--out", "o.png"}));
  EXPECT_EQ(r.files.fragment, "a/b.FS");
  EXPECT_EQ(r.files.vertex, "shaders/quad.vert");
  EXPECT_EQ(r.mesh, MeshChoice::Quad);
  // --mesh still picks the mesh, and the built-in vertex shader stays.
  const auto s = commandAs<RenderOptions>(parse({"render", "p.frag", "--mesh", "sphere", "--out", "o.png"}));
  EXPECT_EQ(s.mesh, MeshChoice::Sphere);
  EXPECT_EQ(s.files.vertex, "shaders/quad.vert");
}

TEST(CliFragmentAlone, AVertexShaderOrTwoShadersAreAsBefore) {
  const auto v = commandAs<WindowOptions>(parse({"wave.vert"}));
  EXPECT_EQ(v.files.vertex, "wave.vert");
  EXPECT_EQ(v.files.fragment, "shaders/phong.frag");
  EXPECT_EQ(v.mesh, MeshChoice::Plane);
  const auto two = commandAs<WindowOptions>(parse({"a.frag", "b.frag"}));
  EXPECT_EQ(two.files.vertex, "a.frag");
  EXPECT_EQ(two.mesh, MeshChoice::Plane);
}

TEST(CliFragmentAlone, AShaderWithAnotherExtensionIsJudgedByItsText) {
  const auto dir = std::filesystem::temp_directory_path() / ("ps_cli_sniff_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto fragment = (dir / "effect.glsl").string(), vertex = (dir / "move.glsl").string();
  std::ofstream(fragment) << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
  std::ofstream(vertex) << "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
  EXPECT_EQ(commandAs<WindowOptions>(parse({fragment.c_str()})).files.fragment, fragment);
  EXPECT_EQ(commandAs<WindowOptions>(parse({vertex.c_str()})).files.vertex, vertex);
  // A file that is not there is not guessed at: the usual message follows.
  EXPECT_EQ(commandAs<WindowOptions>(parse({(dir / "gone.glsl").c_str()})).mesh, MeshChoice::Plane);
  std::filesystem::remove_all(dir);
}

// The message a user meets names the bad value and lists the good ones, in
// words rather than in the text of CLI11's transformer ("{plane->0,teapot->1}").
void expectWordsOnly(const ParseOutcome& outcome, const std::string& words) {
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find(words), std::string::npos) << outcome.error;
  for (const char* raw : {"->", "{", "}", "FAILED", "Check "})
    EXPECT_EQ(outcome.error.find(raw), std::string::npos) << "CLI11's own text leaks: " << outcome.error;
}

TEST(CliRender, UnknownMeshListsTheMeshes) {
  expectWordsOnly(parse({"render", "--out", "o.png", "--mesh", "cone"}), "--mesh: unknown mesh 'cone' (plane, teapot, quad, sphere, cube, torus, or a FILE.obj)");
  // Case is kept as typed in the message.
  expectWordsOnly(parse({"render", "--out", "o.png", "--mesh", "Cone"}), "unknown mesh 'Cone'");
}

TEST(CliRender, UnknownReadbackListsTheChoices) {
  expectWordsOnly(parse({"render", "--out", "o.png", "--readback", "fast"}),
                  "--readback: unknown readback 'fast' (async, sync)");
  EXPECT_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--readback", "SYNC"})).readback,
            ps::cli::ReadbackChoice::Sync);
}

TEST(CliRender, ValuesFromAShortListAreListedInWords) {
  expectWordsOnly(parse({"render", "--out", "o.png", "--samples", "3"}),
                  "--samples: '3' is not one of 0, 1, 2, 4, 8, 16");
  // CLI11 said only "--samples: many".
  expectWordsOnly(parse({"render", "--out", "o.png", "--samples", "many"}),
                  "--samples: 'many' is not one of 0, 1, 2, 4, 8, 16");
  expectWordsOnly(parse({"render", "--out", "o.png", "--samples", "4.0"}), "'4.0' is not one of");
  expectWordsOnly(parse({"render", "--out", "o.png", "--supersample", "3"}),
                  "--supersample: '3' is not one of 1, 2, 4");
  expectWordsOnly(parse({"render", "--out", "o.png", "--bits", "12"}), "--bits: '12' is not one of 8, 16, 32");
  expectWordsOnly(parse({"--samples", "5"}), "--samples: '5' is not one of 0, 1, 2, 4, 8, 16");
}

TEST(CliRender, FpsMustBeAboveZeroSaidShortly) {
  for (const char* fps : {"0", "-2", "nan", "inf", "fast"}) {
    const ParseOutcome outcome = parse({"render", "--out", "o.png", "--fps", fps});
    expectWordsOnly(outcome, std::string("--fps: must be above 0, got '") + fps + "'");
    // CLI11's PositiveNumber wrote out the largest double, 300-odd digits.
    EXPECT_LT(outcome.error.size(), 120u) << outcome.error;
  }
  EXPECT_DOUBLE_EQ(commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--fps", "0.5"})).fps, 0.5);
}

TEST(CliRender, SizeAcceptsUpperCaseX) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--size", "16X9"}));
  EXPECT_EQ(r.size.width, 16);
  EXPECT_EQ(r.size.height, 9);
}

TEST(CliRender, SizeLimitsAreInclusive) {
  const auto small = commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--size", "1x1"}));
  EXPECT_EQ(small.size.width, 1);
  EXPECT_EQ(small.size.height, 1);
  const std::string side = std::to_string(ps::kMaxImageSide);
  const std::string largest = side + "x" + side;
  const auto large = commandAs<RenderOptions>(parse({"render", "--out", "o.png", "--size", largest.c_str()}));
  EXPECT_EQ(large.size.width, ps::kMaxImageSide);
  EXPECT_EQ(large.size.height, ps::kMaxImageSide);
}

// One limit: the parser refuses what the renderer would (render::kMaxStillSize
// is ps::kMaxImageSide), and the message names it.
TEST(CliRender, SizeOverTheLimitNamesTheLimit) {
  const std::string side = std::to_string(ps::kMaxImageSide);
  const std::string over = std::to_string(ps::kMaxImageSide + 1);
  for (const std::string& size : {over + "x10", "10x" + over, over + "x" + over}) {
    const ParseOutcome outcome = parse({"render", "--out", "o.png", "--size", size.c_str()});
    expectUsageError(outcome);
    EXPECT_NE(outcome.error.find("--size: each side must be between 1 and " + side + ", got " + size),
              std::string::npos)
        << outcome.error;
  }
  const ParseOutcome window = parse({"--window-size", (over + "x10").c_str()});
  expectUsageError(window);
  EXPECT_NE(window.error.find("--window-size: each side must be between 1 and " + side), std::string::npos)
      << window.error;
  const ParseOutcome bench = parse({"bench", "reload", "--size", ("10x" + over).c_str()});
  expectUsageError(bench);
  EXPECT_NE(bench.error.find("between 1 and " + side), std::string::npos) << bench.error;
}

TEST(CliProbe, SizeKeepsToTheSameLimit) {
  const std::string side = std::to_string(ps::kMaxImageSide);
  const std::string over = std::to_string(ps::kMaxImageSide + 1);
  EXPECT_EQ(commandAs<ProbeOptions>(parse({"probe", "env.exr", "probe.png", "--size", side.c_str()})).size,
            ps::kMaxImageSide);
  expectUsageError(parse({"probe", "env.exr", "probe.png", "--size", over.c_str()}));
  EXPECT_EQ(commandAs<NormalMapOptions>(parse({"normalmap", "n.png", "--size", side.c_str()})).size,
            ps::kMaxImageSide);
  expectUsageError(parse({"normalmap", "n.png", "--size", over.c_str()}));
}

class CliBadSize : public ::testing::TestWithParam<const char*> {};

TEST_P(CliBadSize, IsAUsageError) {
  const ParseOutcome outcome = parse({"render", "--out", "o.png", "--size", GetParam()});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("--size"), std::string::npos) << outcome.error;
}

INSTANTIATE_TEST_SUITE_P(Cli, CliBadSize,
                         ::testing::Values("12", "0x5", "5x0", "axb", "10x10x", "99999x10", "10x99999",
                                           "16385x1", "-4x4", "10*10", "x10", "10x", ""));

// KNOWN BUG, disabled until parse.cpp is fixed (run with
// --gtest_also_run_disabled_tests): parseSize reads each side with sscanf's
// %d, which has undefined behaviour on overflow; glibc keeps the low 32 bits,
// so "4294967297x10" is accepted as 1x10 and "4294968320x768" as 1024x768.
TEST(CliRender, SizeThatOverflowsIntIsAUsageError) {
  for (const char* size : {"4294967297x10", "4294968320x768", "10x4294967306"}) {
    const ParseOutcome outcome = parse({"render", "--out", "o.png", "--size", size});
    EXPECT_FALSE(outcome.command.has_value()) << size << " was accepted";
    EXPECT_EQ(outcome.exitCode, kUsageError) << size;
  }
}

// KNOWN BUG, disabled until parse.cpp is fixed: addSize throws its
// ValidationError under the name "--size" whatever the option is called, so a
// bad --window-size is reported as "--size: expected WIDTHxHEIGHT ...".
TEST(CliWindow, BadWindowSizeErrorNamesTheWindowSizeOption) {
  const ParseOutcome outcome = parse({"--window-size", "12"});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("--window-size"), std::string::npos) << outcome.error;
}

TEST(CliRender, SamplesThreeIsRejected) {
  const ParseOutcome outcome = parse({"render", "--out", "o.png", "--samples", "3"});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("samples"), std::string::npos) << outcome.error;
}

TEST(CliRender, TimeMustBeANumber) {
  expectUsageError(parse({"render", "--out", "o.png", "--time", "noon"}));
}

TEST(CliRender, TooManyPositionalsIsAUsageError) {
  expectUsageError(parse({"render", "--out", "o.png", "a", "b", "c", "d", "e"}));
}

TEST(CliRender, UnknownOptionIsAUsageError) {
  expectUsageError(parse({"render", "--out", "o.png", "--frame-rate", "30"}));
}

// ---- probe ----

TEST(CliProbe, InOutSizeExposure) {
  const auto p = commandAs<ProbeOptions>(parse({"probe", "env.exr", "probe.png", "--size", "256", "--exposure", "1.5"}));
  EXPECT_EQ(p.in, "env.exr");
  EXPECT_EQ(p.out, "probe.png");
  EXPECT_EQ(p.size, 256);
  EXPECT_FLOAT_EQ(p.exposure, 1.5f);
}

TEST(CliProbe, Defaults) {
  const auto p = commandAs<ProbeOptions>(parse({"probe", "env.hdr", "probe.exr"}));
  EXPECT_EQ(p.in, "env.hdr");
  EXPECT_EQ(p.out, "probe.exr");
  EXPECT_EQ(p.size, 512);
  EXPECT_EQ(p.exposure, 0.0f);
}

TEST(CliProbe, NegativeExposureWithEquals) {
  const auto p = commandAs<ProbeOptions>(parse({"probe", "env.hdr", "probe.exr", "--exposure=-2"}));
  EXPECT_FLOAT_EQ(p.exposure, -2.0f);
}

TEST(CliProbe, MissingOutIsAUsageError) {
  const ParseOutcome outcome = parse({"probe", "env.exr"});
  expectUsageError(outcome);
  EXPECT_NE(outcome.error.find("OUT"), std::string::npos) << outcome.error;
}

TEST(CliProbe, MissingBothIsAUsageError) { expectUsageError(parse({"probe"})); }

TEST(CliProbe, SizeOutOfRangeIsAUsageError) {
  expectUsageError(parse({"probe", "env.exr", "probe.png", "--size", "4"}));
  expectUsageError(parse({"probe", "env.exr", "probe.png", "--size", "8193"}));
  expectUsageError(parse({"probe", "env.exr", "probe.png", "--size", "big"}));
}

TEST(CliProbe, ExtraPositionalIsAUsageError) {
  expectUsageError(parse({"probe", "env.exr", "probe.png", "third.png"}));
}

// ---- normalmap ----

TEST(CliNormalMap, OutAndSize) {
  const auto n = commandAs<NormalMapOptions>(parse({"normalmap", "ripples.png", "--size", "1024"}));
  EXPECT_EQ(n.out, "ripples.png");
  EXPECT_EQ(n.size, 1024);
}

TEST(CliNormalMap, DefaultSize) {
  const auto n = commandAs<NormalMapOptions>(parse({"normalmap", "ripples.png"}));
  EXPECT_EQ(n.out, "ripples.png");
  EXPECT_EQ(n.size, 512);
}

TEST(CliNormalMap, MissingOutIsAUsageError) { expectUsageError(parse({"normalmap"})); }

TEST(CliNormalMap, SizeOutOfRangeIsAUsageError) {
  expectUsageError(parse({"normalmap", "ripples.png", "--size", "7"}));
}

// ---- help and version ----

TEST(CliHelp, TopLevelHelpListsTheSubcommandsAndExitsZero) {
  for (const char* flag : {"--help", "-h"}) {
    const ParseOutcome outcome = parse({flag});
    EXPECT_FALSE(outcome.command.has_value()) << flag;
    EXPECT_EQ(outcome.exitCode, 0) << flag;
    EXPECT_TRUE(outcome.error.empty()) << flag;
    EXPECT_NE(outcome.output.find("render"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("probe"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("normalmap"), std::string::npos) << outcome.output;
    EXPECT_NE(outcome.output.find("--version"), std::string::npos) << outcome.output;
  }
}

TEST(CliHelp, TopLevelHelpEndsWithTheWindowControls) {
  const ParseOutcome outcome = parse({"--help"});
  EXPECT_EQ(outcome.exitCode, 0);
  const std::string footer = ps::cli::windowControlsHelp();
  ASSERT_FALSE(footer.empty());
  const std::size_t at = outcome.output.find(footer);
  ASSERT_NE(at, std::string::npos) << outcome.output;
  // After every option and subcommand.
  EXPECT_GT(at, outcome.output.find("--window-size")) << outcome.output;
  EXPECT_GT(at, outcome.output.find("normalmap")) << outcome.output;
  for (const char* control : {"left-drag", "right-drag", "arrow keys", "Esc"})
    EXPECT_NE(outcome.output.find(control), std::string::npos) << control << " missing from:\n" << outcome.output;
}

TEST(CliHelp, SubcommandHelpLeavesTheWindowControlsOut) {
  for (auto args : {std::initializer_list<const char*>{"render", "--help"}, {"probe", "--help"}, {"bench", "reload", "--help"}}) {
    const ParseOutcome outcome = parse(args);
    EXPECT_EQ(outcome.exitCode, 0);
    EXPECT_FALSE(outcome.output.empty());
    EXPECT_EQ(outcome.output.find("left-drag"), std::string::npos) << outcome.output;
  }
}

TEST(CliHelp, RenderHelpShowsRendersOwnOptions) {
  const ParseOutcome outcome = parse({"render", "--help"});
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, 0);
  EXPECT_TRUE(outcome.error.empty()) << outcome.error;
  EXPECT_NE(outcome.output.find("--out"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("--mesh"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("--time"), std::string::npos) << outcome.output;
  // The window's own option belongs to the top level, not to render.
  EXPECT_EQ(outcome.output.find("--window-size"), std::string::npos) << outcome.output;
}

TEST(CliHelp, ProbeHelpShowsProbesOwnOptions) {
  const ParseOutcome outcome = parse({"probe", "--help"});
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, 0);
  EXPECT_NE(outcome.output.find("--exposure"), std::string::npos) << outcome.output;
  EXPECT_EQ(outcome.output.find("--out"), std::string::npos) << outcome.output;
}

TEST(CliHelp, HelpWinsOverAMissingRequiredOption) {
  // "render --help" must not complain that --out is missing.
  const ParseOutcome outcome = parse({"render", "--help"});
  EXPECT_EQ(outcome.exitCode, 0);
  EXPECT_TRUE(outcome.error.empty()) << outcome.error;
}

TEST(CliVersion, PrintsNameAndVersion) {
  const ParseOutcome outcome = parse({"--version"});
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, 0);
  EXPECT_TRUE(outcome.error.empty());
  const std::string prefix = "ProgrammableShading ";
  ASSERT_GT(outcome.output.size(), prefix.size());
  EXPECT_EQ(outcome.output.substr(0, prefix.size()), prefix);
  // A version number follows: it starts with a digit.
  EXPECT_NE(std::string("0123456789").find(outcome.output[prefix.size()]), std::string::npos) << outcome.output;
  EXPECT_EQ(outcome.output, ps::cli::versionString() + "\n");
}

TEST(CliVersion, VersionStringIsNameThenDottedNumbers) {
  EXPECT_TRUE(std::regex_match(ps::cli::versionString(), std::regex(R"(ProgrammableShading \d+\.\d+(\.\d+)*)")))
      << ps::cli::versionString();
}

}  // namespace

TEST(CliRender, ExportOptionsHaveTheirDefaults) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "a.png"}));
  EXPECT_EQ(r.supersample, 1);
  EXPECT_FALSE(r.transparent);
  EXPECT_EQ(r.bits, 0);
  EXPECT_EQ(r.quality, 95);
  EXPECT_FALSE(r.frames.has_value());
  EXPECT_DOUBLE_EQ(r.fps, 30.0);
  EXPECT_EQ(r.readback, ps::cli::ReadbackChoice::Async);
  EXPECT_TRUE(r.fromImage.empty());
}

TEST(CliRender, ExportAndSequenceOptions) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--out", "f_%04d.exr", "--supersample", "4",
                                                 "--transparent", "--bits", "32", "--frames", "120", "--fps", "24",
                                                 "--readback", "sync", "--quality", "70"}));
  EXPECT_EQ(r.supersample, 4);
  EXPECT_TRUE(r.transparent);
  EXPECT_EQ(r.bits, 32);
  EXPECT_EQ(r.frames, 120);
  EXPECT_DOUBLE_EQ(r.fps, 24.0);
  EXPECT_EQ(r.readback, ps::cli::ReadbackChoice::Sync);
  EXPECT_EQ(r.quality, 70);
}

TEST(CliRender, BadExportValuesAreUsageErrors) {
  expectUsageError(parse({"render", "--out", "a.png", "--supersample", "3"}));
  expectUsageError(parse({"render", "--out", "a.png", "--bits", "12"}));
  expectUsageError(parse({"render", "--out", "a.png", "--fps", "0"}));
  expectUsageError(parse({"render", "--out", "a.png", "--frames", "0"}));
  expectUsageError(parse({"render", "--out", "a.png", "--quality", "101"}));
  expectUsageError(parse({"render", "--out", "a.png", "--readback", "later"}));
}

TEST(CliRender, FromImageExcludesTheOptionsThatDescribeAScene) {
  const auto r = commandAs<RenderOptions>(parse({"render", "--from-image", "shot.png", "--out", "again.png"}));
  EXPECT_EQ(r.fromImage, "shot.png");
  expectUsageError(parse({"render", "--from-image", "shot.png", "--out", "b.png", "--mesh", "teapot"}));
  expectUsageError(parse({"render", "--from-image", "shot.png", "--out", "b.png", "--set", "shininess=2"}));
  expectUsageError(parse({"render", "my.vert", "--from-image", "shot.png", "--out", "b.png"}));
}

// ---- scene files (issue 11) ----

TEST(CliScene, RenderSceneTakesTheFileAndKeepsTheExportOptions) {
  const auto r = commandAs<RenderOptions>(
      parse({"render", "--scene", "scenes/boat.json", "--out", "boat.png", "--size", "64x32", "--time", "2"}));
  EXPECT_EQ(r.scene, "scenes/boat.json");
  EXPECT_EQ(r.size.width, 64);
  EXPECT_EQ(r.time, 2.0f);
}

TEST(CliScene, RenderSceneExcludesWhatTheSceneDescribes) {
  expectUsageError(parse({"render", "--scene", "a.json", "--mesh", "cube", "--out", "x.png"}));
  expectUsageError(parse({"render", "--scene", "a.json", "a.vert", "a.frag", "--out", "x.png"}));
  expectUsageError(parse({"render", "--scene", "a.json", "--set", "shininess=3", "--out", "x.png"}));
  expectUsageError(parse({"render", "--scene", "a.json", "--from-image", "a.png", "--out", "x.png"}));
}

TEST(CliScene, OneJsonArgumentIsASceneForTheWindow) {
  const auto w = commandAs<WindowOptions>(parse({"scenes/materials.json"}));
  EXPECT_EQ(w.scene, "scenes/materials.json");
  EXPECT_EQ(w.files.vertex, "shaders/default.vert");
  const auto shaders = commandAs<WindowOptions>(parse({"a.vert", "b.frag"}));
  EXPECT_TRUE(shaders.scene.empty());
}

// bench frames' headless IDE is 1600x1000 unless --ide-size says otherwise;
// the scenes' --size leaves it alone, and a bad size is refused in words.
TEST(CliBenchFrames, IdeSizeIsItsOwnOption) {
  const auto plain = commandAs<BenchFramesOptions>(parse({"bench", "frames", "--size", "64x36"}));
  EXPECT_EQ(plain.ideSize.width, 1600);
  EXPECT_EQ(plain.ideSize.height, 1000);
  ASSERT_TRUE(plain.size.has_value());
  EXPECT_EQ(plain.size->width, 64);
  const auto sized = commandAs<BenchFramesOptions>(parse({"bench", "frames", "--ide-size", "800x500"}));
  EXPECT_EQ(sized.ideSize.width, 800);
  EXPECT_EQ(sized.ideSize.height, 500);
  EXPECT_FALSE(sized.size.has_value());
  const ParseOutcome bad = parse({"bench", "frames", "--ide-size", "800"});
  expectUsageError(bad);
  EXPECT_NE(bad.error.find("--ide-size"), std::string::npos) << bad.error;
}
