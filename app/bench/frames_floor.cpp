#include "bench/frames_floor.h"

#include <cstddef>
#include <memory>

#include "base/image.h"

namespace ps::bench {

namespace {

Result<GLuint> compile(GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char log[4096] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  return fail(std::string("the floor's ") + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
              " shader does not compile: " + log);
}

Result<GLuint> link(const FloorScene& scene) {
  auto vs = compile(GL_VERTEX_SHADER, scene.vertexSource);
  if (!vs) return fail(vs.error());
  auto fs = compile(GL_FRAGMENT_SHADER, scene.fragmentSource);
  if (!fs) {
    glDeleteShader(*vs);
    return fail(fs.error());
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  // The contract's locations, bound by name as ours are (shaders/README.md).
  glBindAttribLocation(program, 0, "position");
  glBindAttribLocation(program, 1, "normal");
  glBindAttribLocation(program, 2, "uv");
  glBindAttribLocation(program, 3, "tangent");
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  char log[4096] = {};
  glGetProgramInfoLog(program, sizeof log, nullptr, log);
  glDeleteProgram(program);
  return fail(std::string("the floor's program does not link: ") + log);
}

void uploadMesh(FloorGl& f, const render::MeshData& mesh) {
  glGenVertexArrays(1, &f.vao);
  glBindVertexArray(f.vao);
  glGenBuffers(1, &f.vertexBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, f.vertexBuffer);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(render::Vertex)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &f.indexBuffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, f.indexBuffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
               GL_STATIC_DRAW);
  const auto stride = GLsizei(sizeof(render::Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(render::Vertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(render::Vertex, normal)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(render::Vertex, uv)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(render::Vertex, tangent)));
  glBindVertexArray(0);
  f.indexCount = GLsizei(mesh.indices.size());
}

void uploadTextures(FloorGl& f, const FloorScene& scene) {
  glGenTextures(2, f.textures);
  for (int unit = 0; unit < 2; ++unit) {
    glBindTexture(GL_TEXTURE_2D, f.textures[unit]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, scene.textureSize, scene.textureSize, 0, GL_RGBA, GL_FLOAT,
                 scene.texels.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    const GLint wrap = unit == 0 ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

Status makeTarget(FloorGl& f) {
  glGenTextures(1, &f.resolvedColor);
  glBindTexture(GL_TEXTURE_2D, f.resolvedColor);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, f.width, f.height, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &f.resolvedFbo);
  glBindFramebuffer(GL_FRAMEBUFFER, f.resolvedFbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, f.resolvedColor, 0);
  glGenRenderbuffers(1, &f.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, f.depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, f.samples, GL_DEPTH_COMPONENT24, f.width, f.height);
  if (f.samples > 0) {
    glGenRenderbuffers(1, &f.msaaColor);
    glBindRenderbuffer(GL_RENDERBUFFER, f.msaaColor);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, f.samples, GL_RGBA16F, f.width, f.height);
    glGenFramebuffers(1, &f.msaaFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, f.msaaFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.msaaColor);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return fail("the floor's framebuffer is incomplete: status " + std::to_string(status));
  return {};
}

}  // namespace

Result<FloorGl> createFloor(const FloorScene& scene) {
  FloorGl f;
  f.width = scene.width;
  f.height = scene.height;
  f.samples = scene.samples > 1 ? scene.samples : 0;
  auto program = link(scene);
  if (!program) return fail(program.error());
  f.program = *program;
  uploadMesh(f, *scene.mesh);
  uploadTextures(f, scene);
  if (auto made = makeTarget(f); !made) {
    destroyFloor(f);
    return fail(made.error());
  }
  f.values = scene.uniforms;
  for (const UniformValue& v : f.values) {
    const GLint location = glGetUniformLocation(f.program, v.name.c_str());
    if (location >= 0) f.uniforms.push_back({location, v.type, &v});
  }
  return f;
}

void drawFloorFrame(const FloorGl& f) {
  glBindFramebuffer(GL_FRAMEBUFFER, f.samples > 0 ? f.msaaFbo : f.resolvedFbo);
  glViewport(0, 0, f.width, f.height);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_FRAMEBUFFER_SRGB);
  if (f.samples > 0) glEnable(GL_MULTISAMPLE);
  glUseProgram(f.program);
  for (const FloorUniform& u : f.uniforms) {
    const float* fv = u.value->floats.data();
    const GLint* iv = u.value->ints.data();
    const GLuint* uv = u.value->uints.data();
    switch (u.type) {
      case GL_FLOAT: glUniform1fv(u.location, 1, fv); break;
      case GL_FLOAT_VEC2: glUniform2fv(u.location, 1, fv); break;
      case GL_FLOAT_VEC3: glUniform3fv(u.location, 1, fv); break;
      case GL_FLOAT_VEC4: glUniform4fv(u.location, 1, fv); break;
      case GL_FLOAT_MAT2: glUniformMatrix2fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT3: glUniformMatrix3fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT4: glUniformMatrix4fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT2x3: glUniformMatrix2x3fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT3x2: glUniformMatrix3x2fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT2x4: glUniformMatrix2x4fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT4x2: glUniformMatrix4x2fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT3x4: glUniformMatrix3x4fv(u.location, 1, GL_FALSE, fv); break;
      case GL_FLOAT_MAT4x3: glUniformMatrix4x3fv(u.location, 1, GL_FALSE, fv); break;
      case GL_INT_VEC2: case GL_BOOL_VEC2: glUniform2iv(u.location, 1, iv); break;
      case GL_INT_VEC3: case GL_BOOL_VEC3: glUniform3iv(u.location, 1, iv); break;
      case GL_INT_VEC4: case GL_BOOL_VEC4: glUniform4iv(u.location, 1, iv); break;
      case GL_UNSIGNED_INT: glUniform1uiv(u.location, 1, uv); break;
      case GL_UNSIGNED_INT_VEC2: glUniform2uiv(u.location, 1, uv); break;
      case GL_UNSIGNED_INT_VEC3: glUniform3uiv(u.location, 1, uv); break;
      case GL_UNSIGNED_INT_VEC4: glUniform4uiv(u.location, 1, uv); break;
      default: glUniform1iv(u.location, 1, iv); break;  // int, bool, every sampler
    }
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, f.textures[0]);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, f.textures[1]);
  glBindVertexArray(f.vao);
  glDrawElements(GL_TRIANGLES, f.indexCount, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glUseProgram(0);
  if (f.samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, f.msaaFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, f.resolvedFbo);
    glBlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::vector<float> readFloorPixels(const FloorGl& f) {
  std::vector<float> bottomUp(std::size_t(f.width) * std::size_t(f.height) * 4), image(bottomUp.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.resolvedFbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, f.width, f.height, GL_RGBA, GL_FLOAT, bottomUp.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  copyRowsFlipped(bottomUp.data(), image.data(), f.width, f.height, 4);
  return image;
}

void destroyFloor(FloorGl& f) {
  glDeleteProgram(f.program);
  glDeleteVertexArrays(1, &f.vao);
  const GLuint buffers[2] = {f.vertexBuffer, f.indexBuffer};
  glDeleteBuffers(2, buffers);
  glDeleteTextures(2, f.textures);
  glDeleteTextures(1, &f.resolvedColor);
  const GLuint fbos[2] = {f.msaaFbo, f.resolvedFbo};
  glDeleteFramebuffers(2, fbos);
  const GLuint rbs[2] = {f.msaaColor, f.depth};
  glDeleteRenderbuffers(2, rbs);
  f = FloorGl{};
}

}  // namespace ps::bench
