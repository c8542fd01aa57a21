// Course shaders as they are (issue 12): a #version 120 pair that reads
// fixed-function state (shaders/course/phong120.*) draws, on the
// compatibility-profile context the program asks for first, the picture of
// its #version 330 core twin below, which reads the same values through the
// shader contract's uniforms. Within 2/255 on the plane and on the teapot.
// It also holds that the program knows which kind it is
// (gl::Program::readsFixedFunctionState), since only that kind is fed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl/loader.h"
#include "gl_fixture.h"
#include "render/plane.h"
#include "render/teapot.h"
#include "shader/program_builder.h"

namespace {

using namespace ps;

constexpr int kWidth = 240, kHeight = 180;

// The twin: the same Phong in eye space, from the contract's uniforms.
constexpr const char* kTwinVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
uniform mat4 modelViewMatrix;
uniform mat3 normalMatrix;
uniform mat4 mvp;
out vec3 eyePosition;
out vec3 eyeNormal;
out vec2 texCoord;
void main() {
  eyePosition = vec3(modelViewMatrix * vec4(position, 1.0));
  eyeNormal = normalMatrix * normal;
  texCoord = uv;
  gl_Position = mvp * vec4(position, 1.0);
}
)";

constexpr const char* kTwinFragment = R"(#version 330 core
in vec3 eyePosition;
in vec3 eyeNormal;
in vec2 texCoord;
uniform mat4 viewMatrix;
uniform vec3 lightPosition;
uniform vec3 lightAmbient;
uniform vec3 lightDiffuse;
uniform vec3 lightSpecular;
uniform vec3 materialAmbient;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float shininess;
out vec4 fragColor;
void main() {
  vec3 N = normalize(eyeNormal);
  vec3 L = normalize(vec3(viewMatrix * vec4(lightPosition, 1.0)) - eyePosition);
  vec3 V = normalize(-eyePosition);
  vec3 R = reflect(-L, N);
  float diffuse = max(dot(N, L), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(R, V), 0.0), shininess) : 0.0;
  vec3 colour = materialAmbient * lightAmbient + diffuse * materialDiffuse * lightDiffuse +
                specular * materialSpecular * lightSpecular;
  fragColor = vec4(colour, 1.0);
}
)";

// The texture coordinates as colour, from gl_MultiTexCoord0 and from the
// contract's uv; each with the vertex shader of its kind.
constexpr const char* kCourseUvFragment = R"(#version 120
varying vec2 texCoord;
void main() { gl_FragColor = vec4(texCoord, 0.5, 1.0); }
)";
constexpr const char* kTwinUvFragment = R"(#version 330 core
in vec2 texCoord;
out vec4 fragColor;
void main() { fragColor = vec4(texCoord, 0.5, 1.0); }
)";

class CourseShaders : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    if (!gl::hasFixedFunctionState()) GTEST_SKIP() << "this driver offers no compatibility-profile context";
    auto course = test::buildShippedProgram("course/phong120.vert", "course/phong120.frag");
    ASSERT_TRUE(course.has_value());
    course_.emplace(std::move(*course));
    auto twin = live::buildProgramFromText(kTwinVertex, "twin.vert", kTwinFragment, "twin.frag");
    ASSERT_TRUE(twin.program.has_value()) << twin.report();
    twin_.emplace(std::move(*twin.program));
    const std::string courseVertex = test::readFileText(test::sourcePath("shaders/course/phong120.vert"));
    auto courseUv = live::buildProgramFromText(courseVertex, "phong120.vert", kCourseUvFragment, "uv120.frag");
    ASSERT_TRUE(courseUv.program.has_value()) << courseUv.report();
    courseUv_.emplace(std::move(*courseUv.program));
    auto twinUv = live::buildProgramFromText(kTwinVertex, "twin.vert", kTwinUvFragment, "uv.frag");
    ASSERT_TRUE(twinUv.program.has_value()) << twinUv.report();
    twinUv_.emplace(std::move(*twinUv.program));
    auto teapot = render::makeTeapot();
    ASSERT_TRUE(teapot) << teapot.error();
    teapot_.emplace(render::GpuMesh::upload(*teapot));
    plane_.emplace(render::GpuMesh::upload(render::makePlane(32)));
    textures_.normalMap = test::flatNormalMap();
  }

  // The largest channel difference, in 1/255 steps, and how many pixels are lit.
  std::pair<double, int> compare(const render::GpuMesh& mesh, bool uv = false,
                                 const render::SceneParams& params = render::defaultSceneParams()) {
    const ps::Image a = test::renderFrame(uv ? *courseUv_ : *course_, mesh, camera_, params, textures_, kWidth, kHeight);
    const ps::Image b = test::renderFrame(uv ? *twinUv_ : *twin_, mesh, camera_, params, textures_, kWidth, kHeight);
    EXPECT_FALSE(a.empty());
    EXPECT_FALSE(b.empty());
    double worst = a.empty() || b.empty() ? 255.0 : 0.0;
    int lit = 0;
    for (int y = 0; y < std::min(a.height, b.height); ++y)
      for (int x = 0; x < std::min(a.width, b.width); ++x) {
        const auto pa = test::pixel(a, x, y), pb = test::pixel(b, x, y);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(pa[c] - pb[c]) * 255.0);
        lit += pb.r + pb.g + pb.b > 0.05;
      }
    return {worst, lit};
  }

  std::optional<gl::Program> course_, twin_, courseUv_, twinUv_;
  std::optional<render::GpuMesh> teapot_, plane_;
  render::SceneTextures textures_;
  render::OrbitCamera camera_;
};

TEST_F(CourseShaders, TheProgramKnowsWhichReadsFixedFunctionState) {
  EXPECT_TRUE(course_->readsFixedFunctionState());
  EXPECT_FALSE(twin_->readsFixedFunctionState());
}

TEST_F(CourseShaders, AVersion120PairDrawsItsCoreTwinsPictureOnThePlane) {
  const auto [worst, lit] = compare(*plane_);
  EXPECT_LE(worst, 2.0) << "largest difference, in 1/255";
  EXPECT_GT(lit, kWidth * kHeight / 8) << "too little is lit for the comparison to mean much";
}

TEST_F(CourseShaders, AVersion120PairDrawsItsCoreTwinsPictureOnTheTeapot) {
  const auto [worst, lit] = compare(*teapot_);
  EXPECT_LE(worst, 2.0) << "largest difference, in 1/255";
  EXPECT_GT(lit, kWidth * kHeight / 8);
}

}  // namespace

namespace {

TEST_F(CourseShaders, GlMultiTexCoord0IsTheMeshsUv) {
  for (const render::GpuMesh* mesh : {&*plane_, &*teapot_}) {
    const auto [worst, lit] = compare(*mesh, true);
    EXPECT_LE(worst, 2.0) << "largest difference, in 1/255";
    EXPECT_GT(lit, kWidth * kHeight / 8);
  }
}

}  // namespace

namespace {

// The light and material come from the scene's values (the Uniforms panel's
// "Fixed-function state"), not from constants: other values, same match.
TEST_F(CourseShaders, OtherLightAndMaterialValuesReachTheFixedFunctionState) {
  render::SceneParams params = render::defaultSceneParams();
  params.material = {{0.2f, 0.05f, 0.0f}, {0.9f, 0.3f, 0.1f}, {0.5f, 0.9f, 0.5f}, 90.0f};
  params.light = {{-1.5f, 1.0f, 2.0f}, {0.1f, 0.2f, 0.3f}, {0.8f, 0.7f, 1.0f}, {1.0f, 0.6f, 0.2f}};
  for (const render::GpuMesh* mesh : {&*plane_, &*teapot_}) {
    const auto [worst, lit] = compare(*mesh, false, params);
    EXPECT_LE(worst, 2.0) << "largest difference, in 1/255";
    EXPECT_GT(lit, kWidth * kHeight / 8);
  }
}

}  // namespace
