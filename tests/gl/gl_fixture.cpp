#include "gl_fixture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "shader/program_builder.h"
#include "platform/egl_context.h"
#include "render/mesh_data.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace ps::test {

namespace {

struct ContextState {
  bool tried = false;
  std::unique_ptr<platform::EglContext> context;
  std::string whyNot;
};

ContextState& contextState() {
  static ContextState state;
  return state;
}

}  // namespace

bool ensureGlContext(std::string* whyNot) {
  ContextState& s = contextState();
  if (!s.tried) {
    s.tried = true;
    // As the program does (app/main.cpp): Mesa's cache hands back binaries
    // without their warnings, so a test of diagnostics would pass or fail
    // by what an earlier run left in ~/.cache.
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    auto created = platform::EglContext::create();
    if (created) {
      s.context = std::make_unique<platform::EglContext>(std::move(*created));
    } else {
      s.whyNot = created.error();
    }
  }
  if (!s.context && whyNot) *whyNot = s.whyNot;
  return bool(s.context);
}

std::unique_ptr<gl::ThreadContext> sharedGlContext(std::string* whyNot) {
  if (!ensureGlContext(whyNot)) return nullptr;
  auto shared = contextState().context->createShared();
  if (!shared) {
    *whyNot = shared.error();
    return nullptr;
  }
  return std::move(*shared);
}

platform::EglContext* testEglContext() { return ensureGlContext() ? contextState().context.get() : nullptr; }

ScopedEnv::ScopedEnv(std::string name, const std::string& value) : name_(std::move(name)) {
  if (const char* old = std::getenv(name_.c_str())) old_ = old;
  setenv(name_.c_str(), value.c_str(), 1);
}

ScopedEnv::~ScopedEnv() {
  if (old_) {
    setenv(name_.c_str(), old_->c_str(), 1);
  } else {
    unsetenv(name_.c_str());
  }
}

bool runningUnderCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

void GlTest::SetUp() { PS_REQUIRE_GL_CONTEXT(); }

std::filesystem::path sourcePath(const std::string& relative) { return std::filesystem::path(PS_SOURCE_DIR) / relative; }

std::string readFileText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ADD_FAILURE() << "cannot read " << path;
    return {};
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<gl::Program> buildShippedProgram(const std::string& vertex, const std::string& fragment) {
  auto built = live::buildProgram({sourcePath("shaders/" + vertex), sourcePath("shaders/" + fragment)});
  if (!built.ok()) {
    ADD_FAILURE() << vertex << " + " << fragment << " do not build:\n" << built.report() << built.rawLog;
    return std::nullopt;
  }
  return std::move(built.program);
}

ps::Image solidImage(int width, int height, glm::vec3 rgb) {
  ps::Image image(width, height, 4);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = image.at(x, y);
      p[0] = rgb.r;
      p[1] = rgb.g;
      p[2] = rgb.b;
      p[3] = 1.0f;
    }
  }
  return image;
}

gl::Texture2D flatNormalMap() {
  return render::uploadTexture(solidImage(4, 4, {0.5f, 0.5f, 1.0f}), GL_REPEAT);
}

ps::Image renderFrame(const gl::Program& program, const render::GpuMesh& mesh, const render::OrbitCamera& camera,
                          const render::SceneParams& params, const render::SceneTextures& textures, int width,
                          int height) {
  auto target = render::RenderTarget::create(width, height, 0);
  if (!target) {
    ADD_FAILURE() << "cannot create a " << width << "x" << height << " render target: " << target.error();
    return {};
  }
  render::drawFrame({program, mesh, camera, params, textures}, *target);
  ps::Image image = target->readPixels();
  if (GLenum e = glGetError(); e != GL_NO_ERROR) {
    ADD_FAILURE() << "GL error 0x" << std::hex << e << " while rendering";
    return {};
  }
  return image;
}

glm::dmat4 viewProjection(const render::OrbitCamera& camera, int width, int height) {
  return glm::dmat4(camera.projection(float(width) / float(height))) * glm::dmat4(camera.view());
}

std::optional<glm::dvec2> projectToImage(const glm::dmat4& viewProj, glm::dvec3 world, int width, int height) {
  const glm::dvec4 clip = viewProj * glm::dvec4(world, 1.0);
  if (clip.w <= 0.0) return std::nullopt;
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  // GL window coordinates have y up; image rows count down from the top.
  return glm::dvec2((ndc.x * 0.5 + 0.5) * width, (0.5 - ndc.y * 0.5) * height);
}

Ray rayThroughImagePoint(const render::OrbitCamera& camera, int width, int height, double x, double y) {
  const glm::dmat4 inverse = glm::inverse(viewProjection(camera, width, height));
  const double ndcX = 2.0 * x / width - 1.0;
  const double ndcY = 1.0 - 2.0 * y / height;
  auto unproject = [&](double z) {
    const glm::dvec4 p = inverse * glm::dvec4(ndcX, ndcY, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  const glm::dvec3 nearPoint = unproject(-1.0);
  const glm::dvec3 farPoint = unproject(1.0);
  return {glm::dvec3(camera.position()), glm::normalize(farPoint - nearPoint)};
}

std::optional<glm::dvec3> hitGround(const Ray& ray) {
  if (std::abs(ray.direction.y) < 1e-12) return std::nullopt;
  const double t = -ray.origin.y / ray.direction.y;
  if (t <= 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

ProjectedQuad::ProjectedQuad(const render::OrbitCamera& camera, int width, int height) {
  const double s = render::kPlaneHalfSize;
  const glm::dmat4 vp = viewProjection(camera, width, height);
  // The four corners in order round the border.
  const glm::dvec3 world[4] = {{-s, 0, s}, {s, 0, s}, {s, 0, -s}, {-s, 0, -s}};
  valid_ = true;
  for (const auto& w : world) {
    auto p = projectToImage(vp, w, width, height);
    if (!p) {
      valid_ = false;
      ADD_FAILURE() << "a plane corner is behind the camera; the outline is not a quadrilateral";
      return;
    }
    corners_.push_back(*p);
  }
  // Orient the corners so that the inside is on the left of each edge in
  // image coordinates, whichever way the projection turned them.
  double area = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = corners_[i];
    const auto& b = corners_[(i + 1) % 4];
    area += a.x * b.y - b.x * a.y;
  }
  if (area < 0.0) std::swap(corners_[1], corners_[3]);
}

double ProjectedQuad::insideDistance(glm::dvec2 p) const {
  double inside = 1e300;
  for (std::size_t i = 0; i < corners_.size(); ++i) {
    const glm::dvec2 a = corners_[i];
    const glm::dvec2 b = corners_[(i + 1) % corners_.size()];
    const glm::dvec2 e = b - a;
    // Positive area orientation: the interior is where cross(e, p - a) > 0.
    const double d = (e.x * (p.y - a.y) - e.y * (p.x - a.x)) / glm::length(e);
    inside = std::min(inside, d);
  }
  return inside;
}

glm::dvec4 pixel(const ps::Image& image, int x, int y) {
  const float* p = image.at(x, y);
  return {p[0], p[1], p[2], image.channels > 3 ? p[3] : 1.0};
}

OffPlaneCounts samplePlane(const ps::Image& image, const render::OrbitCamera& camera, int step, double margin,
                           const std::function<void(const PlanePixel&)>& visit) {
  OffPlaneCounts counts;
  const ProjectedQuad outline(camera, image.width, image.height);
  if (image.empty() || !outline.valid()) return counts;
  for (int y = step / 2; y < image.height; y += step) {
    for (int x = step / 2; x < image.width; x += step) {
      const glm::dvec2 centre(x + 0.5, y + 0.5);
      const double inside = outline.insideDistance(centre);
      const glm::dvec4 got = pixel(image, x, y);
      if (inside < -margin) {
        ++counts.offPlane;
        if (got.r != 0.0 || got.g != 0.0 || got.b != 0.0) ++counts.offPlaneLit;
        continue;
      }
      if (inside <= margin) continue;
      const auto hit = hitGround(rayThroughImagePoint(camera, image.width, image.height, centre.x, centre.y));
      if (!hit || std::abs(hit->x) > render::kPlaneHalfSize || std::abs(hit->z) > render::kPlaneHalfSize) {
        ADD_FAILURE() << "test geometry: pixel (" << x << ", " << y << ") is inside the projected outline but its ray "
                      << "misses the plane";
        continue;
      }
      visit({x, y, *hit, got});
    }
  }
  return counts;
}

}  // namespace ps::test
