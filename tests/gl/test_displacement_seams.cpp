// displacement.vert on the teapot (issue 12, the handout's extension 4):
// each Bezier patch has its own uv square, so a height field of uv moved
// the two copies of a seam vertex to different places and the background
// showed through the cracks. The height is now a function of the surface
// point, so the copies of a vertex (the same rest position, one per patch
// that meets there) must land on the same displaced point, at every setting
// the sliders offer. Read back through transform feedback, per vertex.
//
// Counting enclosed background pixels in a render, as the issue proposed,
// does not separate the two here: at 320x240 the uv version left 0 to 37
// such pixels and this one 0 to 11, pockets where a spike's or the knob's
// silhouette meets the body's, so the test measures the seams themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "render/scene_renderer.h"
#include "render/teapot.h"
#include "vertex_capture.h"

namespace {

using namespace ps;
using test::GlTest;

// The copies of a rest position: vertices within 1e-5 of each other.
using Key = std::tuple<long, long, long>;
Key keyOf(glm::vec3 p) {
  const auto q = [](float v) { return long(std::lround(double(v) * 1e5)); };
  return {q(p.x), q(p.y), q(p.z)};
}

class DisplacementSeamsTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    program_ = test::buildCaptureProgram("displacement.vert");
    ASSERT_TRUE(program_.has_value());
    auto teapot = render::makeTeapot();
    ASSERT_TRUE(teapot) << teapot.error();
    data_ = std::move(*teapot);
    teapot_.emplace(render::GpuMesh::upload(data_));
    std::map<Key, std::vector<std::size_t>> byPosition;
    for (std::size_t i = 0; i < data_.vertices.size(); ++i)
      byPosition[keyOf(data_.vertices[i].position)].push_back(i);
    // Where the copies' own normals disagree the surface has a crease or a
    // singular point, and no displacement along the normal keeps them
    // together; those are counted apart.
    for (auto& [key, indices] : byPosition) {
      if (indices.size() < 2) continue;
      float spread = 0.0f;
      for (std::size_t a = 1; a < indices.size(); ++a)
        spread = std::max(spread, glm::length(data_.vertices[indices[0]].normal - data_.vertices[indices[a]].normal));
      (spread <= 0.05f ? copies_ : creases_).push_back(std::move(indices));
    }
  }

  // The largest distance between two displaced copies of one rest point.
  double worstSeamGap(float amplitude, float frequency, float time) {
    render::SceneParams params = render::defaultSceneParams();
    params.height = {amplitude, frequency};
    params.time = time;
    program_->use();
    render::setProgramUniforms(*program_, render::cameraFrameValues(render::OrbitCamera(), time, 4.0f / 3.0f));
    render::setUserUniformsFromParams(*program_, params);
    const auto got = test::captureVertices(*program_, *teapot_);
    double worst = 0.0;
    for (const auto& indices : copies_)
      for (std::size_t a = 1; a < indices.size(); ++a) {
        const auto& p = got[indices[0]].position;
        const auto& q = got[indices[a]].position;
        worst = std::max(worst, double(glm::length(glm::vec3(p[0], p[1], p[2]) - glm::vec3(q[0], q[1], q[2]))));
      }
    return worst;
  }

  render::MeshData data_;
  std::optional<gl::Program> program_;
  std::optional<render::GpuMesh> teapot_;
  std::vector<std::vector<std::size_t>> copies_;   // the copies of a smooth seam point
  std::vector<std::vector<std::size_t>> creases_;  // of a point whose copies' normals disagree
};

TEST_F(DisplacementSeamsTest, EveryCopyOfASeamVertexLandsOnTheSamePoint) {
  ASSERT_GT(copies_.size(), 500u) << "the teapot's patches should share their edges' vertices";
  // None: the tessellator gives every copy the mean of their normals, so
  // the handle's lower end, where six patches meet with normals up to 1.68
  // apart, moves as one point too (render/teapot.cpp).
  EXPECT_EQ(creases_.size(), 0u) << "seam points whose copies have different normals would move apart";
  // A pixel of a 1920-wide view of the 2-unit teapot is about 0.002 units.
  constexpr double kTolerance = 2e-4;
  for (float amplitude : {0.05f, 0.1f, 0.2f})
    for (float frequency : {0.5f, 4.0f, 16.0f})
      for (float time : {0.0f, 2.3f})
        EXPECT_LE(worstSeamGap(amplitude, frequency, time), kTolerance)
            << "amplitude " << amplitude << ", frequency " << frequency << ", time " << time
            << ": copies of a seam vertex moved apart";
}

}  // namespace
