#include "bench/uniform_snapshot.h"

namespace ps::bench {

UniformShape uniformShape(GLenum type) {
  switch (type) {
    case GL_FLOAT: return {'f', 1};
    case GL_FLOAT_VEC2: return {'f', 2};
    case GL_FLOAT_VEC3: return {'f', 3};
    case GL_FLOAT_VEC4: return {'f', 4};
    case GL_FLOAT_MAT2: return {'f', 4};
    case GL_FLOAT_MAT3: return {'f', 9};
    case GL_FLOAT_MAT4: return {'f', 16};
    case GL_FLOAT_MAT2x3: case GL_FLOAT_MAT3x2: return {'f', 6};
    case GL_FLOAT_MAT2x4: case GL_FLOAT_MAT4x2: return {'f', 8};
    case GL_FLOAT_MAT3x4: case GL_FLOAT_MAT4x3: return {'f', 12};
    case GL_INT: case GL_BOOL: return {'i', 1};
    case GL_INT_VEC2: case GL_BOOL_VEC2: return {'i', 2};
    case GL_INT_VEC3: case GL_BOOL_VEC3: return {'i', 3};
    case GL_INT_VEC4: case GL_BOOL_VEC4: return {'i', 4};
    case GL_UNSIGNED_INT: return {'u', 1};
    case GL_UNSIGNED_INT_VEC2: return {'u', 2};
    case GL_UNSIGNED_INT_VEC3: return {'u', 3};
    case GL_UNSIGNED_INT_VEC4: return {'u', 4};
    // Every sampler type the contract's GLSL 3.3 can declare is one int: its unit.
    case GL_SAMPLER_1D: case GL_SAMPLER_2D: case GL_SAMPLER_3D: case GL_SAMPLER_CUBE: case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_2D_ARRAY: case GL_SAMPLER_2D_MULTISAMPLE: case GL_INT_SAMPLER_2D: case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_SAMPLER_BUFFER: case GL_SAMPLER_2D_RECT: return {'i', 1};
    default: return {};
  }
}

std::vector<UniformValue> snapshotUniforms(GLuint program) {
  std::vector<UniformValue> values;
  GLint count = 0, longest = 0;
  glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(program, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  std::vector<char> nameBuffer(std::size_t(longest) + 1);
  for (GLuint index = 0; index < GLuint(count); ++index) {
    GLint block = -1;
    glGetActiveUniformsiv(program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
    GLint size = 0;
    GLenum type = 0;
    GLsizei length = 0;
    glGetActiveUniform(program, index, GLsizei(nameBuffer.size()), &length, &size, &type, nameBuffer.data());
    const UniformShape shape = uniformShape(type);
    if (block != -1 || shape.kind == 0) continue;
    std::string base(nameBuffer.data(), std::size_t(length));
    if (const auto bracket = base.find('['); bracket != std::string::npos) base.resize(bracket);
    for (GLint element = 0; element < size; ++element) {
      UniformValue v;
      v.name = size > 1 ? base + "[" + std::to_string(element) + "]" : base;
      v.type = type;
      const GLint location = glGetUniformLocation(program, v.name.c_str());
      if (location < 0) continue;
      const auto words = std::size_t(shape.words);
      if (shape.kind == 'f') {
        v.floats.resize(words);
        glGetUniformfv(program, location, v.floats.data());
      } else if (shape.kind == 'i') {
        v.ints.resize(words);
        glGetUniformiv(program, location, v.ints.data());
      } else {
        v.uints.resize(words);
        glGetUniformuiv(program, location, v.uints.data());
      }
      values.push_back(std::move(v));
    }
  }
  return values;
}

}  // namespace ps::bench
