#include "uniforms/uniform_reflection.h"

#include <algorithm>

namespace ps::live {

namespace {

struct TypeInfo {
  GLenum type;
  const char* name;
  ScalarKind kind;
  int columns;  // 1 for scalars and vectors
  int rows;     // components of a vector, rows of a matrix
  bool sampler;
};

constexpr auto F = ScalarKind::Float;
constexpr auto I = ScalarKind::Int;
constexpr auto U = ScalarKind::Uint;
constexpr auto B = ScalarKind::Bool;

const TypeInfo kTypes[] = {
    {GL_FLOAT, "float", F, 1, 1, false},
    {GL_FLOAT_VEC2, "vec2", F, 1, 2, false},
    {GL_FLOAT_VEC3, "vec3", F, 1, 3, false},
    {GL_FLOAT_VEC4, "vec4", F, 1, 4, false},
    {GL_INT, "int", I, 1, 1, false},
    {GL_INT_VEC2, "ivec2", I, 1, 2, false},
    {GL_INT_VEC3, "ivec3", I, 1, 3, false},
    {GL_INT_VEC4, "ivec4", I, 1, 4, false},
    {GL_UNSIGNED_INT, "uint", U, 1, 1, false},
    {GL_UNSIGNED_INT_VEC2, "uvec2", U, 1, 2, false},
    {GL_UNSIGNED_INT_VEC3, "uvec3", U, 1, 3, false},
    {GL_UNSIGNED_INT_VEC4, "uvec4", U, 1, 4, false},
    {GL_BOOL, "bool", B, 1, 1, false},
    {GL_BOOL_VEC2, "bvec2", B, 1, 2, false},
    {GL_BOOL_VEC3, "bvec3", B, 1, 3, false},
    {GL_BOOL_VEC4, "bvec4", B, 1, 4, false},
    {GL_FLOAT_MAT2, "mat2", F, 2, 2, false},
    {GL_FLOAT_MAT3, "mat3", F, 3, 3, false},
    {GL_FLOAT_MAT4, "mat4", F, 4, 4, false},
    {GL_FLOAT_MAT2x3, "mat2x3", F, 2, 3, false},
    {GL_FLOAT_MAT2x4, "mat2x4", F, 2, 4, false},
    {GL_FLOAT_MAT3x2, "mat3x2", F, 3, 2, false},
    {GL_FLOAT_MAT3x4, "mat3x4", F, 3, 4, false},
    {GL_FLOAT_MAT4x2, "mat4x2", F, 4, 2, false},
    {GL_FLOAT_MAT4x3, "mat4x3", F, 4, 3, false},
    {GL_SAMPLER_1D, "sampler1D", I, 1, 1, true},
    {GL_SAMPLER_2D, "sampler2D", I, 1, 1, true},
    {GL_SAMPLER_3D, "sampler3D", I, 1, 1, true},
    {GL_SAMPLER_CUBE, "samplerCube", I, 1, 1, true},
    {GL_SAMPLER_1D_SHADOW, "sampler1DShadow", I, 1, 1, true},
    {GL_SAMPLER_2D_SHADOW, "sampler2DShadow", I, 1, 1, true},
    {GL_SAMPLER_1D_ARRAY, "sampler1DArray", I, 1, 1, true},
    {GL_SAMPLER_2D_ARRAY, "sampler2DArray", I, 1, 1, true},
    {GL_SAMPLER_1D_ARRAY_SHADOW, "sampler1DArrayShadow", I, 1, 1, true},
    {GL_SAMPLER_2D_ARRAY_SHADOW, "sampler2DArrayShadow", I, 1, 1, true},
    {GL_SAMPLER_2D_MULTISAMPLE, "sampler2DMS", I, 1, 1, true},
    {GL_SAMPLER_2D_MULTISAMPLE_ARRAY, "sampler2DMSArray", I, 1, 1, true},
    {GL_SAMPLER_CUBE_SHADOW, "samplerCubeShadow", I, 1, 1, true},
    {GL_SAMPLER_BUFFER, "samplerBuffer", I, 1, 1, true},
    {GL_SAMPLER_2D_RECT, "sampler2DRect", I, 1, 1, true},
    {GL_SAMPLER_2D_RECT_SHADOW, "sampler2DRectShadow", I, 1, 1, true},
    {GL_INT_SAMPLER_1D, "isampler1D", I, 1, 1, true},
    {GL_INT_SAMPLER_2D, "isampler2D", I, 1, 1, true},
    {GL_INT_SAMPLER_3D, "isampler3D", I, 1, 1, true},
    {GL_INT_SAMPLER_CUBE, "isamplerCube", I, 1, 1, true},
    {GL_INT_SAMPLER_1D_ARRAY, "isampler1DArray", I, 1, 1, true},
    {GL_INT_SAMPLER_2D_ARRAY, "isampler2DArray", I, 1, 1, true},
    {GL_INT_SAMPLER_2D_MULTISAMPLE, "isampler2DMS", I, 1, 1, true},
    {GL_INT_SAMPLER_2D_MULTISAMPLE_ARRAY, "isampler2DMSArray", I, 1, 1, true},
    {GL_INT_SAMPLER_BUFFER, "isamplerBuffer", I, 1, 1, true},
    {GL_INT_SAMPLER_2D_RECT, "isampler2DRect", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_1D, "usampler1D", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_2D, "usampler2D", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_3D, "usampler3D", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_CUBE, "usamplerCube", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_1D_ARRAY, "usampler1DArray", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_ARRAY, "usampler2DArray", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE, "usampler2DMS", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE_ARRAY, "usampler2DMSArray", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_BUFFER, "usamplerBuffer", I, 1, 1, true},
    {GL_UNSIGNED_INT_SAMPLER_2D_RECT, "usampler2DRect", I, 1, 1, true},
};

const TypeInfo* info(GLenum type) {
  for (const auto& t : kTypes) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

}  // namespace

int componentCount(GLenum type) {
  const auto* t = info(type);
  return t ? t->columns * t->rows : 0;
}
int matrixColumns(GLenum type) { return isMatrix(type) ? info(type)->columns : 0; }
int matrixRows(GLenum type) { return isMatrix(type) ? info(type)->rows : 0; }
ScalarKind scalarKind(GLenum type) {
  const auto* t = info(type);
  return t ? t->kind : ScalarKind::Float;
}
bool isMatrix(GLenum type) {
  const auto* t = info(type);
  return t && t->columns > 1;
}
bool isSampler(GLenum type) {
  const auto* t = info(type);
  return t && t->sampler;
}
bool isKnownType(GLenum type) { return info(type) != nullptr; }
const char* typeName(GLenum type) {
  const auto* t = info(type);
  return t ? t->name : "unknown";
}
std::optional<GLenum> typeFromName(std::string_view name) {
  // GLSL's other spelling of the square matrices.
  if (name == "mat2x2") return GLenum(GL_FLOAT_MAT2);
  if (name == "mat3x3") return GLenum(GL_FLOAT_MAT3);
  if (name == "mat4x4") return GLenum(GL_FLOAT_MAT4);
  for (const auto& t : kTypes) {
    if (name == t.name) return t.type;
  }
  return std::nullopt;
}

std::vector<ReflectedUniform> reflectUniforms(const gl::Program& program) {
  std::vector<ReflectedUniform> out;
  if (!program) return out;
  const GLuint id = program.id();
  GLint count = 0;
  GLint maxLength = 0;
  glGetProgramiv(id, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(id, GL_ACTIVE_UNIFORM_MAX_LENGTH, &maxLength);
  std::string buffer(std::size_t(std::max(maxLength, 1)) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    const GLuint index = GLuint(i);
    GLint blockIndex = -1;
    glGetActiveUniformsiv(id, 1, &index, GL_UNIFORM_BLOCK_INDEX, &blockIndex);
    if (blockIndex != -1) continue;
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(id, index, GLsizei(buffer.size()), &length, &size, &type, buffer.data());
    std::string name(buffer.data(), std::size_t(length));
    if (name.starts_with("gl_")) continue;  // built-ins some drivers list
    ReflectedUniform u;
    u.type = type;
    u.arraySize = std::max(size, 1);
    if (name.ends_with("[0]")) {
      name.resize(name.size() - 3);
      u.isArray = true;
    }
    u.isArray = u.isArray || size > 1;
    u.name = std::move(name);
    u.location = program.uniformLocation(u.isArray ? u.name + "[0]" : u.name);
    if (isSampler(type)) {
      for (int e = 0; e < u.arraySize; ++e) {
        const GLint l = u.isArray ? program.uniformLocation(u.name + "[" + std::to_string(e) + "]") : u.location;
        GLint unit = 0;
        if (l >= 0) glGetUniformiv(id, l, &unit);
        u.textureUnits.push_back(unit);
      }
    }
    out.push_back(std::move(u));
  }
  return out;
}

}  // namespace ps::live
