#include "gl/program.h"

#include <algorithm>
#include <cassert>
#include <string>
#include <string_view>

#include <glm/gtc/type_ptr.hpp>

namespace ps::gl {

namespace detail {
void deleteProgram(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

namespace {

// Active built-in uniforms and conventional attributes: GL lists them with
// their gl_ names (at location -1). The inputs every profile has
// (gl_VertexID, gl_InstanceID, ...) are not fixed-function state.
bool readsFixedFunction(GLuint id) {
  const auto anyNamed = [id](GLenum countQuery, GLenum lengthQuery, auto getActive, auto isState) {
    GLint count = 0, longest = 0;
    glGetProgramiv(id, countQuery, &count);
    glGetProgramiv(id, lengthQuery, &longest);
    std::string name(std::size_t(std::max(longest, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
      GLsizei length = 0;
      GLint size = 0;
      GLenum type = 0;
      getActive(id, GLuint(i), GLsizei(name.size()), &length, &size, &type, name.data());
      if (isState(std::string_view(name.data(), std::size_t(length)))) return true;
    }
    return false;
  };
  // gl_DepthRange and gl_NumSamples are built-in uniforms of every profile.
  const auto builtinUniform = [](std::string_view n) {
    return n.starts_with("gl_") && !n.starts_with("gl_DepthRange") && n != "gl_NumSamples";
  };
  const auto conventionalAttribute = [](std::string_view n) {
    return n.starts_with("gl_") && n != "gl_VertexID" && n != "gl_InstanceID" && n != "gl_DrawID" &&
           n != "gl_BaseVertex" && n != "gl_BaseInstance";
  };
  return anyNamed(GL_ACTIVE_UNIFORMS, GL_ACTIVE_UNIFORM_MAX_LENGTH, glGetActiveUniform, builtinUniform) ||
         anyNamed(GL_ACTIVE_ATTRIBUTES, GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, glGetActiveAttrib, conventionalAttribute);
}

}  // namespace

Program::Linked Program::link(const std::vector<const Shader*>& shaders, const LinkOptions& options) {
  Program result;
  result.handle_ = Handle<detail::deleteProgram>(glCreateProgram());
  const GLuint id = result.handle_.id();
  for (const Shader* s : shaders) glAttachShader(id, s->id());
  for (const auto& [name, location] : options.attributeLocations) glBindAttribLocation(id, location, name.c_str());
  if (!options.feedbackVaryings.empty()) {
    std::vector<const GLchar*> names;
    for (const auto& v : options.feedbackVaryings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(id, GLsizei(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(id);
  // The program keeps its own copy of the code; detaching lets the caller
  // free the shader objects whenever it likes.
  for (const Shader* s : shaders) glDetachShader(id, s->id());

  GLint status = GL_FALSE;
  GLint logLength = 0;
  glGetProgramiv(id, GL_LINK_STATUS, &status);
  glGetProgramiv(id, GL_INFO_LOG_LENGTH, &logLength);
  std::string log;
  if (logLength > 1) {
    log.resize(std::size_t(logLength));
    glGetProgramInfoLog(id, logLength, nullptr, log.data());
    log.resize(log.size() - 1);
  }
  if (status != GL_TRUE)
    result.handle_.reset();
  else
    result.fixedFunction_ = readsFixedFunction(id);
  return Linked{std::move(result), std::move(log)};
}

void Program::use() const { glUseProgram(handle_.id()); }

GLint Program::uniformLocation(std::string_view name) const {
  auto it = locations_.find(std::string(name));
  if (it != locations_.end()) return it->second;
  const std::string key(name);
  const GLint location = glGetUniformLocation(handle_.id(), key.c_str());
  locations_.emplace(key, location);
  return location;
}

// The setters talk to the bound program (glUniform*), which keeps them valid on
// a 3.3 context where glProgramUniform* (4.1) may be missing. Callers bind
// first with use(); the assert catches a forgotten bind in debug builds.
namespace {
template <class F>
void onBound([[maybe_unused]] GLuint program, F&& f) {
#ifndef NDEBUG
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  assert(GLuint(current) == program && "Program::set needs the program bound with use()");
#endif
  f();
}
}  // namespace

void Program::set(std::string_view name, float v) const {
  if (GLint l = uniformLocation(name); l >= 0) onBound(id(), [&] { glUniform1f(l, v); });
}
void Program::set(std::string_view name, int v) const {
  if (GLint l = uniformLocation(name); l >= 0) onBound(id(), [&] { glUniform1i(l, v); });
}
void Program::set(std::string_view name, const glm::vec2& v) const {
  if (GLint l = uniformLocation(name); l >= 0) onBound(id(), [&] { glUniform2fv(l, 1, glm::value_ptr(v)); });
}
void Program::set(std::string_view name, const glm::vec3& v) const {
  if (GLint l = uniformLocation(name); l >= 0) onBound(id(), [&] { glUniform3fv(l, 1, glm::value_ptr(v)); });
}
void Program::set(std::string_view name, const glm::vec4& v) const {
  if (GLint l = uniformLocation(name); l >= 0) onBound(id(), [&] { glUniform4fv(l, 1, glm::value_ptr(v)); });
}
void Program::set(std::string_view name, const glm::mat3& v) const {
  if (GLint l = uniformLocation(name); l >= 0)
    onBound(id(), [&] { glUniformMatrix3fv(l, 1, GL_FALSE, glm::value_ptr(v)); });
}
void Program::set(std::string_view name, const glm::mat4& v) const {
  if (GLint l = uniformLocation(name); l >= 0)
    onBound(id(), [&] { glUniformMatrix4fv(l, 1, GL_FALSE, glm::value_ptr(v)); });
}

namespace {
// Whole elements of `components` numbers: a short or ragged span is a
// programmer error, not something to send to GL.
GLsizei elements(std::size_t size, int components) {
  assert(components >= 1 && components <= 4 && size % std::size_t(components) == 0);
  return GLsizei(size / std::size_t(components));
}
}  // namespace

void Program::setFloats(GLint location, int components, std::span<const float> v) const {
  if (location < 0) return;
  const GLsizei n = elements(v.size(), components);
  onBound(id(), [&] {
    switch (components) {
      case 1: glUniform1fv(location, n, v.data()); break;
      case 2: glUniform2fv(location, n, v.data()); break;
      case 3: glUniform3fv(location, n, v.data()); break;
      case 4: glUniform4fv(location, n, v.data()); break;
    }
  });
}

void Program::setInts(GLint location, int components, std::span<const GLint> v) const {
  if (location < 0) return;
  const GLsizei n = elements(v.size(), components);
  onBound(id(), [&] {
    switch (components) {
      case 1: glUniform1iv(location, n, v.data()); break;
      case 2: glUniform2iv(location, n, v.data()); break;
      case 3: glUniform3iv(location, n, v.data()); break;
      case 4: glUniform4iv(location, n, v.data()); break;
    }
  });
}

void Program::setUints(GLint location, int components, std::span<const GLuint> v) const {
  if (location < 0) return;
  const GLsizei n = elements(v.size(), components);
  onBound(id(), [&] {
    switch (components) {
      case 1: glUniform1uiv(location, n, v.data()); break;
      case 2: glUniform2uiv(location, n, v.data()); break;
      case 3: glUniform3uiv(location, n, v.data()); break;
      case 4: glUniform4uiv(location, n, v.data()); break;
    }
  });
}

void Program::setMatrices(GLint location, int columns, int rows, std::span<const float> v) const {
  if (location < 0) return;
  assert(columns >= 2 && columns <= 4 && rows >= 2 && rows <= 4);
  const std::size_t size = std::size_t(columns * rows);
  assert(v.size() % size == 0);
  const GLsizei n = GLsizei(v.size() / size);
  // glUniformMatrixCxRfv: C columns of R rows; the square forms have no "x".
  using Setter = void (*)(GLint, GLsizei, GLboolean, const GLfloat*);
  const Setter setters[3][3] = {
      {glUniformMatrix2fv, glUniformMatrix2x3fv, glUniformMatrix2x4fv},
      {glUniformMatrix3x2fv, glUniformMatrix3fv, glUniformMatrix3x4fv},
      {glUniformMatrix4x2fv, glUniformMatrix4x3fv, glUniformMatrix4fv},
  };
  onBound(id(), [&] { setters[columns - 2][rows - 2](location, n, GL_FALSE, v.data()); });
}

}  // namespace ps::gl
