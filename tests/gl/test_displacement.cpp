// shaders/displacement.vert, read back through transform feedback: the
// displaced positions must follow its height function h(u, v, t) and the
// normals it rebuilds by finite differences must agree with the ANALYTIC
// normal of the displaced surface, normalize(cross(dP/du, dP/dv)) with
// dP/du = 2T + (dh/du) N and dP/dv = 2B + (dh/dv) N.
//
// The height function below is copied from the shader (it is the function
// under test: its weights, directions, frequencies and phases); its partial
// derivatives are worked out by hand with the chain rule, in double precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "vertex_capture.h"

namespace {

using namespace ps;
using test::GlTest;

constexpr double kTau = 6.28318530718;
constexpr double kWorldPerUv = 2.0;  // the plane spans -1..1 over uv 0..1
// The shader's central differences with step 1/1024 have a truncation error
// of about (step^2 / 6) h''' — a few thousandths of a degree at these
// settings (llvmpipe: 0.02 to 0.08 degree) — and float rounding adds less.
// One-sided differences (the handout's first version) are off by 1.4 to 1.8
// degrees at these settings, so this bound still tells the two apart.
constexpr double kMaxNormalErrorDegrees = 0.5;
// Positions: float evaluation of sines of arguments up to ~150 radians,
// scaled by amplitudes of at most 0.12.
constexpr double kPositionTolerance = 1e-5;

struct Wave {
  double weight;
  double cycles;  // the extra frequency factor inside TAU * cycles * dot(q, dir)
  glm::dvec2 direction;
  double timeRate;
  double phase;
};

// From displacement.vert's height(): h = amplitude * sum of
// weight * sin(TAU * cycles * dot(uv * frequency, direction) + timeRate * t + phase).
constexpr Wave kWaves[] = {
    {0.50, 1.0, {0.96, 0.28}, 1.1, 0.0},
    {0.28, 1.7, {-0.42, 0.91}, 1.7, 0.0},
    {0.15, 2.9, {0.64, -0.77}, 2.3, 1.3},
    {0.07, 5.3, {-0.98, -0.20}, 3.1, 0.4},
};

struct HeightSetting {
  double amplitude;
  double frequency;
  double time;
};

struct HeightSample {
  double h;
  double dhdu;
  double dhdv;
};

HeightSample heightAndSlope(glm::dvec2 uv, const HeightSetting& s) {
  HeightSample out{0.0, 0.0, 0.0};
  for (const Wave& w : kWaves) {
    // phase(u, v) = TAU * cycles * frequency * (dir.x u + dir.y v) + timeRate t + phase
    const double k = kTau * w.cycles * s.frequency;
    const double angle = k * glm::dot(uv, w.direction) + w.timeRate * s.time + w.phase;
    out.h += w.weight * std::sin(angle);
    // d/du sin(angle) = cos(angle) * k * dir.x, and likewise for v.
    out.dhdu += w.weight * std::cos(angle) * k * w.direction.x;
    out.dhdv += w.weight * std::cos(angle) * k * w.direction.y;
  }
  out.h *= s.amplitude;
  out.dhdu *= s.amplitude;
  out.dhdv *= s.amplitude;
  return out;
}

glm::dvec3 analyticNormal(const HeightSample& h) {
  const glm::dvec3 T(1.0, 0.0, 0.0), B(0.0, 0.0, -1.0), N(0.0, 1.0, 0.0);  // the plane's frame
  const glm::dvec3 dPdu = T * kWorldPerUv + N * h.dhdu;
  const glm::dvec3 dPdv = B * kWorldPerUv + N * h.dhdv;
  return glm::normalize(glm::cross(dPdu, dPdv));
}

double angleDegrees(glm::dvec3 a, glm::dvec3 b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / 3.14159265358979323846;
}

using Captured = test::CapturedVertex;

class DisplacementTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    program_ = test::buildCaptureProgram("displacement.vert");
    ASSERT_TRUE(program_.has_value());
    planeData_ = render::makePlane(100);
    plane_.emplace(render::GpuMesh::upload(planeData_));
  }

  // Runs the vertex shader once per plane vertex and returns what it wrote.
  std::vector<Captured> capture(const HeightSetting& s) {
    render::SceneParams params = render::defaultSceneParams();
    params.height = {float(s.amplitude), float(s.frequency)};
    params.time = float(s.time);
    program_->use();
    render::setProgramUniforms(*program_, render::cameraFrameValues(render::OrbitCamera(), params.time, 4.0f / 3.0f));
    render::setUserUniformsFromParams(*program_, params);
    return test::captureVertices(*program_, *plane_);
  }

  void checkSetting(const HeightSetting& s) {
    SCOPED_TRACE(::testing::Message() << "amplitude " << s.amplitude << ", frequency " << s.frequency << ", time "
                                      << s.time);
    const std::vector<Captured> got = capture(s);
    if (HasFailure()) return;

    double worstAngle = 0.0, worstHeight = 0.0, worstPlanar = 0.0, worstUv = 0.0, worstLength = 0.0;
    double maxTilt = 0.0, maxAbsHeight = 0.0;
    int beyondAmplitude = 0;
    std::string worstAngleAt;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const render::Vertex& v = planeData_.vertices[i];
      const Captured& c = got[i];
      const glm::dvec2 uv(v.uv);
      const HeightSample expected = heightAndSlope(uv, s);
      const glm::dvec3 position(c.position[0], c.position[1], c.position[2]);
      const glm::dvec3 normal(c.normal[0], c.normal[1], c.normal[2]);

      worstHeight = std::max(worstHeight, std::abs(position.y - expected.h));
      // Displacement is along the plane's normal only.
      worstPlanar = std::max({worstPlanar, std::abs(position.x - v.position.x), std::abs(position.z - v.position.z)});
      worstUv = std::max({worstUv, std::abs(c.uv[0] - double(v.uv.x)), std::abs(c.uv[1] - double(v.uv.y))});
      worstLength = std::max(worstLength, std::abs(glm::length(normal) - 1.0));
      const double angle = angleDegrees(normal, analyticNormal(expected));
      if (angle > worstAngle) {
        worstAngle = angle;
        std::ostringstream at;
        at << "uv (" << uv.x << ", " << uv.y << "): captured (" << normal.x << ", " << normal.y << ", " << normal.z
           << "), analytic (" << analyticNormal(expected).x << ", " << analyticNormal(expected).y << ", "
           << analyticNormal(expected).z << ")";
        worstAngleAt = at.str();
      }
      maxTilt = std::max(maxTilt, angleDegrees(normal, {0.0, 1.0, 0.0}));
      maxAbsHeight = std::max(maxAbsHeight, std::abs(position.y));
      if (std::abs(position.y) > s.amplitude * (1.0 + 1e-6)) ++beyondAmplitude;
    }

    EXPECT_LE(worstAngle, kMaxNormalErrorDegrees) << "worst normal at " << worstAngleAt;
    EXPECT_LE(worstHeight, kPositionTolerance) << "displaced y differs from h(u, v)";
    EXPECT_LE(worstPlanar, 1e-6) << "x and z must not move: the plane's normal is +y";
    EXPECT_EQ(worstUv, 0.0) << "vUv must pass uv through";
    EXPECT_LE(worstLength, 1e-5) << "vNormal must be unit length";
    EXPECT_EQ(beyondAmplitude, 0) << "the height must stay within +-amplitude";
    // The test must see real waves, not a flat plane that trivially agrees.
    EXPECT_GE(maxAbsHeight, 0.5 * s.amplitude) << "the displacement is too small to test anything";
    EXPECT_GE(maxTilt, 5.0) << "the normals hardly tilt, so the derivative is not really tested";
    RecordProperty("worstAngleDegrees", std::to_string(worstAngle));
    std::ostringstream height;
    height << worstHeight;
    RecordProperty("worstHeight", height.str());
    RecordProperty("maxTiltDegrees", std::to_string(maxTilt));
  }

  std::optional<gl::Program> program_;
  render::MeshData planeData_;
  std::optional<render::GpuMesh> plane_;
};

TEST_F(DisplacementTest, DefaultWavesAtTimeZero) {
  const auto d = render::defaultSceneParams();
  checkSetting({d.height.amplitude, d.height.frequency, 0.0});
}

TEST_F(DisplacementTest, TallerLongerWavesLaterInTime) { checkSetting({0.12, 2.5, 1.7}); }

TEST_F(DisplacementTest, ShallowFineWavesAtNegativeTime) { checkSetting({0.02, 7.0, -3.25}); }

// The same waves at two times must differ: time really moves them.
TEST_F(DisplacementTest, TimeMovesTheWaves) {
  const std::vector<Captured> a = capture({0.05, 4.0, 0.0});
  const std::vector<Captured> b = capture({0.05, 4.0, 0.5});
  ASSERT_EQ(a.size(), b.size());
  double largest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, double(std::abs(a[i].position[1] - b[i].position[1])));
  EXPECT_GE(largest, 0.02) << "heights at t = 0 and t = 0.5 are nearly the same";
}

}  // namespace
