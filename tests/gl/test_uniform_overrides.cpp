// User-set uniform values reach the GPU: `--set`, presets and the uniform
// table's values change the pixels exactly as the formulas say.
//
//  - materialDiffuse=1,0,0 on default.vert + phong.frag (flat normal map)
//    matches a CPU evaluation of equation (1) with Md = (1, 0, 0), and not
//    the one with the default material.
//  - heightAmplitude=0 makes displacement.vert draw what default.vert draws.
//  - A preset saved from one session and loaded into a fresh one draws the
//    same pixels.
//  - The real binary: `render --set materialDiffuse=1,0,0` draws a red plane;
//    `--set nope=1` names 'nope' and still renders.
//
// The in-process tests set values through live::parseSetArgument and
// UniformTable::set, the two steps commands::applyUniformOverrides takes for
// each --set (gl_tests does not link ps_commands); the binary tests run
// applyUniformOverrides itself.
#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "phong_reference.h"
#include "run_program.h"
#include "io/image_io.h"
#include "uniforms/preset.h"
#include "live/shader_session.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::GlTest;

// Per channel, as in test_phong.cpp: the RGBA16F target quantises values up
// to ~2 to within 1e-3, and the GPU's float maths adds ~1e-4.
constexpr double kTolerance = 2.0 / 255.0;
// displacement.vert with a zero amplitude against default.vert: the same
// positions (position + N * 0.0), and a normal rebuilt from finite
// differences of a flat field, which is exactly N; only float rounding of
// normalize(cross(...)) may differ.
constexpr double kFlatTolerance = 1.0 / 255.0;
// A pixel "differs" between two renders by more than this in some channel.
constexpr double kDiffers = 0.05;
constexpr double kEdgeMargin = 2.0;  // pixels near the plane's outline are not compared
constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kGridStep = 4;

double maxChannelDifference(glm::dvec4 a, glm::dvec4 b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

struct ImageComparison {
  double maxError = 0.0;
  int differing = 0;  // pixels more than kDiffers apart
  int pixels = 0;
  std::string worst;
};

ImageComparison compareImages(const ps::Image& a, const ps::Image& b) {
  ImageComparison c;
  if (a.empty() || a.width != b.width || a.height != b.height) {
    ADD_FAILURE() << "images of different sizes";
    return c;
  }
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const glm::dvec4 p = test::pixel(a, x, y), q = test::pixel(b, x, y);
      const double d = maxChannelDifference(p, q);
      ++c.pixels;
      c.differing += d > kDiffers;
      if (d > c.maxError) {
        c.maxError = d;
        std::ostringstream s;
        s << "pixel (" << x << ", " << y << "): (" << p.r << ", " << p.g << ", " << p.b << ") against (" << q.r << ", "
          << q.g << ", " << q.b << ")";
        c.worst = s.str();
      }
    }
  }
  return c;
}

class UniformOverrideTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    plane_.emplace(render::GpuMesh::upload(render::makePlane(32)));
    textures_.normalMap = test::flatNormalMap();
    // phong.frag samples no probe; a loud colour would show if it did.
    textures_.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("ps_uniform_overrides_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  // A session on shipped shaders, built; null (with a failure) when it does not build.
  static std::unique_ptr<live::ShaderSession> session(const std::string& vertex, const std::string& fragment) {
    auto s = std::make_unique<live::ShaderSession>(
        live::ProgramSources{test::sourcePath("shaders/" + vertex), test::sourcePath("shaders/" + fragment)});
    if (!s->reload("start").ok) {
      ADD_FAILURE() << vertex << " + " << fragment << " do not build:\n" << s->lastOutcome().report();
      return nullptr;
    }
    return s;
  }

  // `--set argument`, as applyUniformOverrides does it.
  static void set(live::ShaderSession& s, const std::string& argument) {
    auto parsed = live::parseSetArgument(argument);
    ASSERT_TRUE(parsed) << argument << ": " << parsed.error();
    auto applied = s.uniforms().set(parsed->first, parsed->second);
    ASSERT_TRUE(applied) << argument << ": " << applied.error();
  }

  // Draws with the table setting the user's uniforms (the default
  // SceneParams only for time and the camera), as the window and the render
  // command do.
  ps::Image render(const live::ShaderSession& s) {
    auto target = render::RenderTarget::create(kWidth, kHeight, 0);
    if (!target) {
      ADD_FAILURE() << target.error();
      return {};
    }
    const render::SceneParams params = render::defaultSceneParams();
    render::drawFrame({s.program(), *plane_, camera_, params, textures_}, *target,
                      [&](const gl::Program& program) { s.uniforms().apply(program); });
    ps::Image image = target->readPixels();
    if (GLenum e = glGetError(); e != GL_NO_ERROR) {
      ADD_FAILURE() << "GL error 0x" << std::hex << e << " while rendering";
      return {};
    }
    return image;
  }

  struct Tally {
    int compared = 0;
    double maxError = 0.0;
    std::string worst;
    int differFromOther = 0;  // compared pixels more than kDiffers away from the other reference
  };

  // The plane's pixels (away from its outline) against equation (1) with
  // `expected`, and how many of them are far from equation (1) with `other`.
  Tally compareWithEquationOne(const ps::Image& image, const render::SceneParams& expected,
                               const render::SceneParams& other) {
    Tally t;
    const glm::dvec3 eye(camera_.position());
    const glm::dvec3 N(0.0, 1.0, 0.0);
    test::samplePlane(image, camera_, kGridStep, kEdgeMargin, [&](const test::PlanePixel& p) {
      const glm::dvec4& got = p.rendered;
      const glm::dvec3 want = test::phongReference(p.hit, N, eye, expected).total;
      const glm::dvec3 otherWant = test::phongReference(p.hit, N, eye, other).total;
      ++t.compared;
      const double error = maxChannelDifference(got, glm::dvec4(want, 1.0));
      if (error > t.maxError) {
        t.maxError = error;
        std::ostringstream s;
        s << "pixel (" << p.x << ", " << p.y << "): rendered (" << got.r << ", " << got.g << ", " << got.b
          << "), equation (1) gives (" << want.r << ", " << want.g << ", " << want.b << ")";
        t.worst = s.str();
      }
      t.differFromOther += maxChannelDifference(got, glm::dvec4(otherWant, 1.0)) > kDiffers;
    });
    return t;
  }

  render::OrbitCamera camera_;
  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
  fs::path dir_;
};

TEST_F(UniformOverrideTest, SetMaterialDiffuseMatchesEquationOneWithRed) {
  auto s = session("default.vert", "phong.frag");
  ASSERT_TRUE(s);
  set(*s, "materialDiffuse=1,0,0");
  ASSERT_EQ(s->uniforms().find("materialDiffuse")->value, (std::vector<double>{1, 0, 0}));

  const render::SceneParams defaults = render::defaultSceneParams();
  render::SceneParams red = defaults;
  red.material.diffuse = {1.0f, 0.0f, 0.0f};
  const Tally t = compareWithEquationOne(render(*s), red, defaults);
  EXPECT_GE(t.compared, 100) << "too few plane pixels were compared";
  EXPECT_LE(t.maxError, kTolerance) << "worst: " << t.worst;
  // The default material's picture is another one: the value reached the GPU.
  EXPECT_GE(t.differFromOther, t.compared * 9 / 10)
      << t.differFromOther << " of " << t.compared << " pixels differ from the default material's";
  RecordProperty("compared", t.compared);
  RecordProperty("maxError", std::to_string(t.maxError));

  // And the table's defaults are the app's: without the --set, the default reference holds.
  auto plain = session("default.vert", "phong.frag");
  ASSERT_TRUE(plain);
  const Tally d = compareWithEquationOne(render(*plain), defaults, red);
  EXPECT_LE(d.maxError, kTolerance) << "worst: " << d.worst;
  EXPECT_GE(d.differFromOther, d.compared * 9 / 10);
}

TEST_F(UniformOverrideTest, SetHeightAmplitudeZeroFlattensTheDisplacedPlane) {
  auto flat = session("default.vert", "phong.frag");
  auto displaced = session("displacement.vert", "phong.frag");
  ASSERT_TRUE(flat && displaced);
  ASSERT_NE(displaced->uniforms().find("heightAmplitude"), nullptr);
  const ps::Image reference = render(*flat);
  const ps::Image waves = render(*displaced);

  set(*displaced, "heightAmplitude=0");
  const ps::Image flattened = render(*displaced);

  const ImageComparison same = compareImages(flattened, reference);
  EXPECT_LE(same.maxError, kFlatTolerance) << "worst: " << same.worst;
  RecordProperty("flatMaxError", std::to_string(same.maxError));

  // The default amplitude (0.05) moves the plane and tilts its normals.
  const ImageComparison different = compareImages(waves, reference);
  EXPECT_GE(different.differing, different.pixels / 10)
      << "the default waves differ from the flat plane in only " << different.differing << " of " << different.pixels
      << " pixels";
}

TEST_F(UniformOverrideTest, PresetRoundTripThroughTheFileGivesTheSamePixels) {
  auto edited = session("displacement.vert", "phong.frag");
  ASSERT_TRUE(edited);
  for (const char* argument : {"materialDiffuse=0.9,0.5,0.1", "shininess=8", "heightAmplitude=0.12",
                               "lightPosition=-1,1.5,0.5", "lightSpecular=0.5,0.6,0.7"}) {
    set(*edited, argument);
  }
  const fs::path file = dir_ / "phong.frag.preset.json";
  const auto saved = live::savePreset(file, edited->uniforms());
  ASSERT_TRUE(saved) << saved.error();

  auto fresh = session("displacement.vert", "phong.frag");
  ASSERT_TRUE(fresh);
  const ps::Image before = render(*fresh);
  const live::PresetLoad loaded = live::loadPreset(file, fresh->uniforms());
  ASSERT_TRUE(loaded.ok()) << (loaded.problems.empty() ? std::string("unreadable") : loaded.problems.front());
  for (const char* name : {"materialDiffuse", "shininess", "heightAmplitude", "lightPosition", "lightSpecular"}) {
    EXPECT_NE(std::find(loaded.applied.begin(), loaded.applied.end(), name), loaded.applied.end()) << name;
    EXPECT_EQ(fresh->uniforms().find(name)->value, edited->uniforms().find(name)->value) << name;
  }

  const ps::Image expected = render(*edited);
  const ps::Image got = render(*fresh);
  const ImageComparison c = compareImages(got, expected);
  // The same program and the same numbers (JSON keeps a double exactly).
  EXPECT_EQ(c.maxError, 0.0) << "worst: " << c.worst;
  const ImageComparison changed = compareImages(before, got);
  EXPECT_GE(changed.differing, changed.pixels / 10) << "the preset hardly changed the picture";
}

// --- the real binary -------------------------------------------------------

using test::RunResult;
using test::runProgram;

class UniformOverrideCommand : public UniformOverrideTest {
 protected:
  void SetUp() override {
    UniformOverrideTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << "the program is not built: " << PS_APP_BINARY;
    // Copies of the shaders, so that no phong.frag.preset.json beside the
    // shipped ones can load by itself; a flat normal map and a grey probe.
    fs::copy_file(test::sourcePath("shaders/default.vert"), dir_ / "default.vert");
    fs::copy_file(test::sourcePath("shaders/phong.frag"), dir_ / "phong.frag");
    ASSERT_TRUE(io::writeImage(dir_ / "normal.png", test::solidImage(8, 8, {0.5f, 0.5f, 1.0f})));
    ASSERT_TRUE(io::writeImage(dir_ / "probe.png", test::solidImage(8, 8, {0.5f, 0.5f, 0.5f})));
  }

  RunResult renderWith(const std::string& setArgument, const fs::path& out) {
    return runProgram({"render", (dir_ / "default.vert").string(), (dir_ / "phong.frag").string(),
                       (dir_ / "probe.png").string(), (dir_ / "normal.png").string(), "--set", setArgument, "--out",
                       out.string(), "--mesh", "plane", "--size", "96x72", "--samples", "0", "--plane-quads", "32"});
  }

  // The mean colour of the lit (non-black) pixels, and how many there are.
  struct Lit {
    glm::dvec3 mean{0.0};
    int count = 0;
    int total = 0;
  };
  static Lit litPixels(const ps::Image& image) {
    Lit lit;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        const glm::dvec4 c = test::pixel(image, x, y);
        ++lit.total;
        if (c.r + c.g + c.b <= 0.0) continue;
        lit.mean += glm::dvec3(c);
        ++lit.count;
      }
    }
    if (lit.count > 0) lit.mean /= double(lit.count);
    return lit;
  }
};

TEST_F(UniformOverrideCommand, RenderWithSetMaterialDiffuseDrawsARedPlane) {
  const fs::path out = dir_ / "x.png";
  const RunResult r = renderWith("materialDiffuse=1,0,0", out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto image = io::loadImage(out);
  ASSERT_TRUE(image) << image.error();
  const Lit lit = litPixels(*image);
  EXPECT_GE(lit.count, lit.total / 10) << "too little of the image is lit";
  // Md = (1, 0, 0): red is the diffuse term plus 0.03 ambient; green and
  // blue only the ambient (0.06, 0.15) and the white highlight.
  EXPECT_GT(lit.mean.r, 2.0 * lit.mean.g) << "mean " << lit.mean.r << ", " << lit.mean.g << ", " << lit.mean.b;
  EXPECT_GT(lit.mean.r, 1.5 * lit.mean.b) << "mean " << lit.mean.r << ", " << lit.mean.g << ", " << lit.mean.b;
  int redDominant = 0;
  for (int y = 0; y < image->height; ++y) {
    for (int x = 0; x < image->width; ++x) {
      const glm::dvec4 c = test::pixel(*image, x, y);
      redDominant += c.r > c.g && c.r > c.b;
    }
  }
  EXPECT_GE(redDominant, lit.count * 3 / 4) << redDominant << " of " << lit.count << " lit pixels are mostly red";
}

TEST_F(UniformOverrideCommand, AnUnknownUniformIsNamedAndNothingIsWritten) {
  const fs::path out = dir_ / "x.png";
  const RunResult r = renderWith("nope=1", out);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("'nope'"), std::string::npos) << "the message should name 'nope':\n" << r.output;
  EXPECT_NE(r.output.find("no image written"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << "a batch job must not get a wrong picture:\n" << r.output;
}

TEST_F(UniformOverrideCommand, APresetThatDoesNotParseIsExitTwoWithItsPosition) {
  const fs::path preset = dir_ / "bad.json";
  std::ofstream(preset) << "{\n  \"shininess\": 3,\n  oops\n}\n";
  const fs::path out = dir_ / "x.png";
  const RunResult r = runProgram({"render", (dir_ / "default.vert").string(), (dir_ / "phong.frag").string(),
                                  (dir_ / "probe.png").string(), (dir_ / "normal.png").string(), "--preset",
                                  preset.string(), "--out", out.string(), "--size", "16x16"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find(preset.string() + ":3"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
  // The same preset beside the fragment shader, loaded by itself, is held to the same rule.
  fs::copy_file(preset, dir_ / "phong.frag.preset.json");
  const RunResult beside = runProgram({"render", (dir_ / "default.vert").string(), (dir_ / "phong.frag").string(),
                                       (dir_ / "probe.png").string(), (dir_ / "normal.png").string(), "--out",
                                       out.string(), "--size", "16x16"});
  EXPECT_EQ(beside.exitCode, 2) << beside.output;
  EXPECT_FALSE(fs::exists(out)) << beside.output;
}

}  // namespace
