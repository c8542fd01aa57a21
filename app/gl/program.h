#pragma once
// A linked program, and uniform setters that quietly skip names the program
// does not have: the app feeds every shader the same uniforms, and a shader
// that ignores one (or that the compiler optimised away) is not an error.
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gl/handle.h"
#include "gl/shader.h"

namespace ps::gl {

namespace detail {
void deleteProgram(GLuint id);
}

struct LinkOptions {
  // Attribute names bound to fixed locations before linking, so shaders
  // without layout qualifiers still see the mesh's attributes.
  std::vector<std::pair<std::string, GLuint>> attributeLocations;
  // Vertex outputs captured by transform feedback (interleaved), for tests
  // that read what a vertex shader computed.
  std::vector<std::string> feedbackVaryings;
};

class Program {
 public:
  struct Linked;

  static Linked link(const std::vector<const Shader*>& shaders, const LinkOptions& options = {});

  GLuint id() const { return handle_.id(); }
  explicit operator bool() const { return bool(handle_); }
  void use() const;

  // True when the program reads fixed-function state: a built-in uniform
  // (gl_ModelViewMatrix, gl_LightSource, gl_FrontMaterial, ...) or a
  // conventional attribute (gl_Vertex, gl_Normal, gl_MultiTexCoord0, ...),
  // as course shaders written for #version 120 do. Only a
  // compatibility-profile context keeps that state.
  bool readsFixedFunctionState() const { return fixedFunction_; }

  // -1 when the program has no active uniform of that name.
  GLint uniformLocation(std::string_view name) const;
  bool has(std::string_view name) const { return uniformLocation(name) >= 0; }

  // Setters act on the bound program: call use() first.
  void set(std::string_view name, float v) const;
  void set(std::string_view name, int v) const;
  void set(std::string_view name, const glm::vec2& v) const;
  void set(std::string_view name, const glm::vec3& v) const;
  void set(std::string_view name, const glm::vec4& v) const;
  void set(std::string_view name, const glm::mat3& v) const;
  void set(std::string_view name, const glm::mat4& v) const;

  // Typed setters at a location, for values whose GLSL type is only known at
  // run time (the uniform table's): v holds whole elements of `components`
  // (1..4) numbers each, set from `location` on, one element per array slot.
  // Bools and samplers take the int form. A location of -1 is skipped, as GL
  // does. The program must be bound (use()).
  void setFloats(GLint location, int components, std::span<const float> v) const;
  void setInts(GLint location, int components, std::span<const GLint> v) const;
  void setUints(GLint location, int components, std::span<const GLuint> v) const;
  // columns x rows (2..4 each) float matrices, column after column.
  void setMatrices(GLint location, int columns, int rows, std::span<const float> v) const;

 private:
  Handle<detail::deleteProgram> handle_;
  // Looked up lazily; mutable because caching does not change what the
  // program is. std::string keys so string_view lookups need one copy only
  // the first time.
  mutable std::unordered_map<std::string, GLint> locations_;
  bool fixedFunction_ = false;
};

struct Program::Linked {
  Program program;  // empty when linking failed
  std::string log;
  bool ok() const { return bool(program); }
};

}  // namespace ps::gl
