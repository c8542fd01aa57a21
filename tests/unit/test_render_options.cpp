// `render`'s options as the scene value and output spec the export core
// takes (cli::sceneOf, cli::outputOf), and --quiet.
#include <gtest/gtest.h>

#include <initializer_list>
#include <variant>
#include <vector>

#include "cli/options.h"

namespace {

using ps::cli::RenderOptions;

RenderOptions parseRender(std::initializer_list<const char*> args) {
  std::vector<const char*> argv{"ProgrammableShading", "render"};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto outcome = ps::cli::parseCommandLine(int(argv.size()), argv.data());
  EXPECT_TRUE(outcome.error.empty()) << outcome.error;
  if (!outcome.command || !std::holds_alternative<RenderOptions>(*outcome.command)) {
    ADD_FAILURE() << "not a render command";
    return {};
  }
  return std::get<RenderOptions>(*outcome.command);
}

TEST(RenderOptions, QuietIsOffUnlessAsked) {
  EXPECT_FALSE(parseRender({"--out", "a.png"}).quiet);
  EXPECT_TRUE(parseRender({"--out", "a.png", "--quiet"}).quiet);
}

TEST(RenderOptions, TheSceneValueHoldsMeshPlaneAndTimeWithTheDefaultCamera) {
  const RenderOptions r = parseRender({"--out", "a.png", "--mesh", "teapot", "--plane-quads", "33", "--time", "2.25"});
  const ps::SceneState scene = ps::cli::sceneOf(r);
  EXPECT_EQ(scene.mesh, ps::MeshKind::Teapot);
  EXPECT_EQ(scene.planeQuads, 33);
  EXPECT_FLOAT_EQ(scene.time, 2.25f);
  const ps::SceneState home;
  EXPECT_EQ(scene.camera.distance, home.camera.distance);
  EXPECT_EQ(scene.camera.pitch, home.camera.pitch);
  EXPECT_EQ(scene.lens.fovY, home.lens.fovY);
}

TEST(RenderOptions, TheOutputSpecHoldsSizeSamplingBackgroundAndEncoding) {
  const RenderOptions r = parseRender({"--out", "a.png", "--size", "320x200", "--samples", "8", "--supersample", "2",
                                       "--transparent", "--bits", "16", "--quality", "70"});
  const ps::OutputSpec o = ps::cli::outputOf(r);
  EXPECT_EQ(o.width, 320);
  EXPECT_EQ(o.height, 200);
  EXPECT_EQ(o.samples, 8);
  EXPECT_EQ(o.supersample, 2);
  EXPECT_TRUE(o.transparent);
  EXPECT_EQ(o.bits, 16);
  EXPECT_EQ(o.jpegQuality, 70);
  const ps::OutputSpec plain = ps::cli::outputOf(parseRender({"--out", "a.png"}));
  EXPECT_EQ(plain.width, 1024);
  EXPECT_EQ(plain.height, 768);
  EXPECT_FALSE(plain.transparent);
  EXPECT_EQ(plain.bits, 0);
}

}  // namespace
