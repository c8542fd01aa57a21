// phong.frag with normal maps that are not flat, on the plane and on the
// teapot, against a CPU evaluation of equation (1) with the mapped normal
//   N' = normalize(T m.x + B m.y + N m.z),  m = 2 texel - 1,
//   N = normalize(n), T = normalize(t - N (N.t)), B = cross(N, T) * sign(t.w)
// (shaders/README.md, render/mesh_data.h). A flat map hides a wrong tangent
// frame, a swapped T and B or a lost handedness; a tilted and a bumpy map
// do not.
//
// The CPU needs each pixel's interpolated position, normal, tangent and uv:
// a test-only fragment shader writes them, one per pass, through the same
// vertex shader and the same rasterisation, so pixel (x, y) of every pass is
// the same fragment. The uv goes in two passes (whole 64ths and the rest), as
// a half float alone would blur the bumpy map's lookup.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <sstream>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "phong_reference.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/teapot.h"
#include "shader/program_builder.h"

namespace {

using namespace ps;
using test::GlTest;

constexpr int kWidth = 256;
constexpr int kHeight = 192;
// Per channel, as in the flat-map tests (RGBA16F output, GPU float maths);
// see the test for the bumpy map's.
constexpr double kTolerance = 2.0 / 255.0;

constexpr const char* kAttributes = R"(#version 330 core
in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;
uniform int which;
out vec4 colour;
void main() {
    if (which == 0) colour = vec4(vWorldPosition, 1.0);
    else if (which == 1) colour = vec4(vNormal, 1.0);
    else if (which == 2) colour = vec4(vTangent.xyz, 1.0);
    else if (which == 3) colour = vec4(floor(vUv * 64.0) / 64.0, vTangent.w, 1.0);
    else colour = vec4(fract(vUv * 64.0), 0.0, 1.0);
}
)";

// One pixel's interpolated vertex outputs; covered is false off the mesh.
struct Fragment {
  bool covered = false;
  glm::dvec3 position, normal, tangent;
  glm::dvec2 uv;
  double handedness = 1.0;
};

// Bilinear lookup as GL does it with GL_REPEAT (texel centres at (i + 0.5) /
// size), in an image stored top row first and uploaded flipped, so that uv
// (0, 0) is the image's bottom-left corner.
glm::dvec3 sampleBilinear(const ps::Image& image, glm::dvec2 uv) {
  const auto texel = [&](int i, int j) {
    i = ((i % image.width) + image.width) % image.width;
    j = ((j % image.height) + image.height) % image.height;
    const float* p = image.at(i, image.height - 1 - j);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  const double x = uv.x * image.width - 0.5, y = uv.y * image.height - 0.5;
  const int i = int(std::floor(x)), j = int(std::floor(y));
  const double a = x - i, b = y - j;
  return (1 - a) * (1 - b) * texel(i, j) + a * (1 - b) * texel(i + 1, j) + (1 - a) * b * texel(i, j + 1) +
         a * b * texel(i + 1, j + 1);
}

glm::dvec3 mappedNormal(const Fragment& f, const ps::Image& map) {
  const glm::dvec3 N = glm::normalize(f.normal);
  const glm::dvec3 T = glm::normalize(f.tangent - N * glm::dot(N, f.tangent));
  const glm::dvec3 B = glm::cross(N, T) * (f.handedness < 0.0 ? -1.0 : 1.0);
  const glm::dvec3 m = sampleBilinear(map, f.uv) * 2.0 - 1.0;
  return glm::normalize(T * m.x + B * m.y + N * m.z);
}

// A map whose every texel tilts the normal the same way: towards +T by
// `alongT` and +B by `alongB` (in -1..1, before normalising).
ps::Image tiltedMap(double alongT, double alongB) {
  const glm::dvec3 n = glm::normalize(glm::dvec3(alongT, alongB, 1.0));
  return test::solidImage(4, 4, glm::vec3(n * 0.5 + 0.5));
}

// 8 x 8 texels of random tilts up to 0.6 each way, a fixed seed.
ps::Image bumpyMap() {
  std::mt19937 random(148);
  std::uniform_real_distribution<double> tilt(-0.6, 0.6);
  ps::Image image(8, 8, 4);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const glm::dvec3 n = glm::normalize(glm::dvec3(tilt(random), tilt(random), 1.0));
      float* p = image.at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = float(n[c] * 0.5 + 0.5);
      p[3] = 1.0f;
    }
  }
  return image;
}

// True when the map's texels span more than two pixels around f, so GL
// samples mip level 0 as the CPU does; false where the surface turns away
// (mip-mapped minification) or at a patch seam (the uv jumps).
bool magnified(const Fragment& before, const Fragment& f, const Fragment& after, const ps::Image& map) {
  const glm::dvec2 step = glm::max(glm::abs(f.uv - before.uv), glm::abs(after.uv - f.uv));
  return step.x * map.width < 0.5 && step.y * map.height < 0.5;
}

struct Result {
  int compared = 0;
  int minified = 0;  // pixels left out: see magnified()
  int changedByMap = 0;  // pixels where the map moved the shading by more than 10/255
  double maxError = 0.0;
  std::string worst;
};

class NormalMapping : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto phong = test::buildShippedProgram("default.vert", "phong.frag");
    ASSERT_TRUE(phong.has_value());
    phong_.emplace(std::move(*phong));
    auto attributes = live::buildProgramFromText(test::readFileText(test::sourcePath("shaders/default.vert")),
                                                 "default.vert", kAttributes, "attributes.frag");
    ASSERT_TRUE(attributes.ok()) << attributes.report() << attributes.rawLog;
    attributes_ = std::move(attributes.program);
    textures_.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
    params_ = render::defaultSceneParams();
    params_.material.shininess = 8.0f;
  }

  ps::Image draw(const gl::Program& program, const render::GpuMesh& mesh, const render::OrbitCamera& camera,
                 int which) {
    auto target = render::RenderTarget::create(kWidth, kHeight, 0);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    render::FrameInputs in{program, mesh, camera, params_, textures_};
    in.clearColor = glm::vec4(0.0f);
    if (which < 0) {
      render::drawFrame(in, *target);
    } else {
      render::drawFrame(in, *target, [which](const gl::Program& p) { glUniform1i(p.uniformLocation("which"), which); });
    }
    return target->readPixels();
  }

  std::vector<Fragment> fragments(const render::GpuMesh& mesh, const render::OrbitCamera& camera) {
    ps::Image pass[5];
    for (int i = 0; i < 5; ++i) pass[i] = draw(*attributes_, mesh, camera, i);
    std::vector<Fragment> out(std::size_t(kWidth) * kHeight);
    if (pass[4].empty()) return out;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        Fragment& f = out[std::size_t(y) * kWidth + x];
        const auto p = [&](int i) { return test::pixel(pass[i], x, y); };
        f.covered = p(0).a > 0.5;
        f.position = glm::dvec3(p(0));
        f.normal = glm::dvec3(p(1));
        f.tangent = glm::dvec3(p(2));
        f.uv = glm::dvec2(p(3)) + glm::dvec2(p(4)) / 64.0;
        f.handedness = p(3).b;
      }
    }
    return out;
  }

  // Renders phong.frag with `map` and compares every pixel whose
  // neighbours are covered too with equation (1) at the mapped normal.
  Result compare(const render::GpuMesh& mesh, const render::OrbitCamera& camera, const ps::Image& map) {
    Result r;
    const std::vector<Fragment> frags = fragments(mesh, camera);
    textures_.normalMap = render::uploadTexture(map, GL_REPEAT);
    const ps::Image shaded = draw(*phong_, mesh, camera, -1);
    if (shaded.empty()) return r;
    const glm::dvec3 eye(camera.position());
    const auto at = [&](int x, int y) -> const Fragment& { return frags[std::size_t(y) * kWidth + x]; };
    for (int y = 1; y + 1 < kHeight; ++y) {
      for (int x = 1; x + 1 < kWidth; ++x) {
        if (!(at(x, y).covered && at(x - 1, y).covered && at(x + 1, y).covered && at(x, y - 1).covered &&
              at(x, y + 1).covered))
          continue;
        const Fragment& f = at(x, y);
        if (!magnified(at(x - 1, y), f, at(x + 1, y), map) || !magnified(at(x, y - 1), f, at(x, y + 1), map)) {
          ++r.minified;
          continue;
        }
        const glm::dvec3 expected = test::phongReference(f.position, mappedNormal(f, map), eye, params_).total;
        const glm::dvec3 unmapped = test::phongReference(f.position, glm::normalize(f.normal), eye, params_).total;
        const glm::dvec4 got = test::pixel(shaded, x, y);
        ++r.compared;
        if (glm::length(expected - unmapped) > 10.0 / 255.0) ++r.changedByMap;
        for (int c = 0; c < 3; ++c) {
          const double error = std::abs(got[c] - expected[c]);
          if (error > r.maxError) {
            r.maxError = error;
            std::ostringstream s;
            s << "pixel (" << x << ", " << y << ") uv (" << f.uv.x << ", " << f.uv.y << ") channel " << c
              << ": rendered " << got[c] << ", expected " << expected[c] << " (flat map: " << unmapped[c] << ")";
            r.worst = s.str();
          }
        }
      }
    }
    return r;
  }

  void expectMatch(const Result& r, int minCompared, double tolerance = kTolerance) {
    EXPECT_GE(r.compared, minCompared) << "too few pixels were compared";
    EXPECT_GE(r.changedByMap, r.compared / 4) << "the map hardly changes the shading, so it tests little";
    EXPECT_LE(r.maxError, tolerance) << "worst: " << r.worst;
    RecordProperty("compared", r.compared);
    RecordProperty("minified", r.minified);
    RecordProperty("maxError", std::to_string(r.maxError));
  }

  std::optional<render::GpuMesh> plane() { return render::GpuMesh::upload(render::makePlane(32)); }
  std::optional<render::GpuMesh> teapot() {
    auto data = render::makeTeapot(8);
    EXPECT_TRUE(data) << data.error();
    if (!data) return std::nullopt;
    return render::GpuMesh::upload(*data);
  }

  std::optional<gl::Program> phong_, attributes_;
  render::SceneTextures textures_;
  render::SceneParams params_;
};

TEST_F(NormalMapping, TiltedMapOnThePlaneTurnsTheNormalAsTheFramePredicts) {
  auto mesh = plane();
  const render::OrbitCamera camera;
  expectMatch(compare(*mesh, camera, tiltedMap(0.5, 0.0)), 3000);
  expectMatch(compare(*mesh, camera, tiltedMap(0.0, -0.5)), 3000);
}

TEST_F(NormalMapping, BumpyMapOnThePlaneMatchesTexelForTexel) {
  auto mesh = plane();
  render::OrbitCamera camera;
  camera.orbit(0.7f, 0.2f);
  // A texel's normal is interpolated before it is normalised, on the GPU in
  // half floats: a little more error than for a constant map.
  expectMatch(compare(*mesh, camera, bumpyMap()), 3000, 3.0 / 255.0);
}

TEST_F(NormalMapping, TiltedMapOnTheTeapotFollowsItsTangents) {
  auto mesh = teapot();
  ASSERT_TRUE(mesh);
  render::OrbitCamera camera;
  camera.orbit(0.4f, 0.0f);
  expectMatch(compare(*mesh, camera, tiltedMap(0.6, 0.3)), 2000);
}

TEST_F(NormalMapping, BumpyMapOnTheTeapotMatches) {
  auto mesh = teapot();
  ASSERT_TRUE(mesh);
  render::OrbitCamera camera;
  camera.orbit(-0.9f, 0.1f);
  expectMatch(compare(*mesh, camera, bumpyMap()), 2000, 3.0 / 255.0);
}

}  // namespace
