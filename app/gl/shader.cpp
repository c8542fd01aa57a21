#include "gl/shader.h"

namespace ps::gl {

namespace detail {
void deleteShader(GLuint id) { glDeleteShader(id); }
}  // namespace detail

Shader::Compiled Shader::compile(GLenum stage, const std::vector<std::string>& sources) {
  // An empty file expands to no strings at all, and glShaderSource with a
  // null array is GL_INVALID_VALUE, an error left for whoever checks next.
  std::vector<const GLchar*> pointers{""};
  std::vector<GLint> lengths{0};
  if (!sources.empty()) {
    pointers.clear();
    lengths.clear();
  }
  for (const std::string& s : sources) {
    pointers.push_back(s.data());
    lengths.push_back(GLint(s.size()));
  }

  Shader result;
  result.stage_ = stage;
  result.handle_ = Handle<detail::deleteShader>(glCreateShader(stage));
  const GLuint id = result.handle_.id();
  glShaderSource(id, GLsizei(pointers.size()), pointers.data(), lengths.data());
  glCompileShader(id);

  GLint status = GL_FALSE;
  GLint logLength = 0;
  glGetShaderiv(id, GL_COMPILE_STATUS, &status);
  glGetShaderiv(id, GL_INFO_LOG_LENGTH, &logLength);
  std::string log(std::size_t(logLength > 1 ? logLength : 0), '\0');
  if (logLength > 1) {
    glGetShaderInfoLog(id, logLength, nullptr, log.data());
    log.resize(log.size() - 1);  // drop the terminating NUL the driver counted
  }

  if (status != GL_TRUE) result.handle_.reset();
  return Compiled{std::move(result), std::move(log)};
}

const char* stageName(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    default: return "shader";
  }
}

}  // namespace ps::gl
