// The shaders File > New starts from (shaders/templates/): each builds
// without a warning, with its partner and with the shipped shader of the
// other stage, and the pair draws a lit plane, not the error pattern.
#include <gtest/gtest.h>

#include <string>

#include "gl_fixture.h"
#include "render/plane.h"
#include "render/scene_params.h"
#include "shader/program_builder.h"

namespace {

using namespace ps;

class ShaderTemplates : public test::GlTest {};

void expectCleanBuild(const std::string& vertex, const std::string& fragment) {
  const auto outcome = live::buildProgram({test::sourcePath("shaders/" + vertex), test::sourcePath("shaders/" + fragment)});
  EXPECT_TRUE(outcome.ok()) << vertex << " + " << fragment << ":\n" << outcome.report();
  EXPECT_TRUE(outcome.diagnostics.empty()) << vertex << " + " << fragment << " warns:\n" << outcome.report();
}

TEST_F(ShaderTemplates, EachBuildsWithoutWarningsWithItsPartnerAndTheShippedShaders) {
  expectCleanBuild("templates/new.vert", "templates/new.frag");
  expectCleanBuild("templates/new.vert", "phong.frag");
  expectCleanBuild("default.vert", "templates/new.frag");
}

TEST_F(ShaderTemplates, ThePairDrawsTheLitPlane) {
  auto program = test::buildShippedProgram("templates/new.vert", "templates/new.frag");
  ASSERT_TRUE(program.has_value());
  const auto plane = render::GpuMesh::upload(render::makePlane(8));
  render::SceneTextures textures;
  textures.normalMap = test::flatNormalMap();
  textures.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
  const render::SceneParams params = render::defaultSceneParams();
  const ps::Image image = test::renderFrame(*program, plane, render::OrbitCamera{}, params, textures, 64, 48);
  ASSERT_FALSE(image.empty());
  // The default camera looks down at the plane's centre, which the light
  // above it lights: brighter than the ambient term alone, and bluish as
  // the default diffuse colour is.
  const auto centre = image.at(32, 24);
  EXPECT_GT(centre[2], params.material.ambient.b + 0.05f) << "the centre is not lit";
  EXPECT_GT(centre[2], centre[0]);
  // A corner is off the plane: the clear colour.
  EXPECT_LT(image.at(0, 0)[2], 0.01f);
}

}  // namespace
