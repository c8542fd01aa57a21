#pragma once
// Every active uniform of a linked program with the value it holds now, as
// plain data. `bench frames` takes it after our renderer has drawn a frame,
// so that its raw-GL floor sets exactly the values ours set (the contract's
// matrices, the uniform table's defaults, the sampler units) without any of
// our code between it and GL.
#include <string>
#include <vector>

#include "gl/gl.h"

namespace ps::bench {

struct UniformValue {
  std::string name;  // an array's elements are one each: "weights[2]"
  GLenum type = 0;   // GL_FLOAT_MAT4, GL_SAMPLER_2D, ...
  // The value's words, as glGetUniform{f,i,ui}v returns them for the type:
  // floats for float types, ints for int, bool and sampler types, uints
  // for unsigned ones (reinterpreted, 4 bytes each).
  std::vector<float> floats;
  std::vector<GLint> ints;
  std::vector<GLuint> uints;
};

// Uniforms in blocks and built-ins (no location) are left out.
std::vector<UniformValue> snapshotUniforms(GLuint program);

// The number of words a uniform of this GL type holds, and which of the
// three kinds they are: 'f', 'i' or 'u'; 0 for a type this does not know.
struct UniformShape {
  char kind = 0;
  int words = 0;
};
UniformShape uniformShape(GLenum type);

}  // namespace ps::bench
