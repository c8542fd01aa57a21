#include "vertex_capture.h"

#include <gtest/gtest.h>

#include "gl/buffer.h"
#include "gl_fixture.h"
#include "render/render_target.h"
#include "shader/program_builder.h"

namespace ps::test {

std::optional<gl::Program> buildCaptureProgram(const std::string& vertexFile) {
  const std::string text = readFileText(sourcePath("shaders/" + vertexFile));
  if (text.empty()) return std::nullopt;
  gl::LinkOptions options;
  options.feedbackVaryings = kCapturedVaryings;
  auto built = live::buildProgramFromText(text, vertexFile, kCaptureFragment, "capture.frag", options);
  if (!built.ok()) {
    ADD_FAILURE() << built.report() << built.rawLog;
    return std::nullopt;
  }
  return std::move(*built.program);
}

std::vector<CapturedVertex> captureVertices(const gl::Program& program, const render::GpuMesh& mesh) {
  const std::size_t count = mesh.vertexCount();
  std::vector<CapturedVertex> out(count);
  program.use();
  const gl::Buffer feedback = gl::Buffer::create();
  feedback.upload(GL_TRANSFORM_FEEDBACK_BUFFER, nullptr, count * sizeof(CapturedVertex), GL_STATIC_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback.id());
  GLuint query = 0;
  glGenQueries(1, &query);

  // A headless context has no default framebuffer, and drawing with
  // framebuffer 0 bound is an invalid operation even with rasterisation
  // discarded, so a small complete one is bound.
  auto target = render::RenderTarget::create(4, 4, 0);
  if (!target) {
    ADD_FAILURE() << target.error();
    return out;
  }
  target->bindForDrawing();
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, query);
  glBeginTransformFeedback(GL_POINTS);
  mesh.draw(GL_POINTS);
  glEndTransformFeedback();
  glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
  glDisable(GL_RASTERIZER_DISCARD);

  GLuint written = 0;
  glGetQueryObjectuiv(query, GL_QUERY_RESULT, &written);
  glDeleteQueries(1, &query);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback.id());
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(count * sizeof(CapturedVertex)), out.data());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);

  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  EXPECT_EQ(written, count) << "transform feedback did not capture every vertex";
  return out;
}

}  // namespace ps::test
