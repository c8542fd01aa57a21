#pragma once
// What a linked program's uniforms are, asked of the driver
// (GL_ACTIVE_UNIFORMS, glGetActiveUniform): the uniforms that survived
// compilation, with their GL types, array sizes and locations. Run it after
// every successful link; uniforms the compiler optimised away are not here
// (UniformTable lists them from the source, see uniform_annotations.h).
//
//   for (const auto& u : reflectUniforms(program))
//     std::cout << u.name << ": " << typeName(u.type) << " x" << u.arraySize << "\n";
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gl/gl.h"
#include "gl/program.h"

namespace ps::live {

struct ReflectedUniform {
  // The base name: an array "lights[0]" is "lights". A struct member keeps
  // its full name ("light.position", "lights[1].position").
  std::string name;
  GLenum type = 0;    // GL_FLOAT_VEC3, GL_SAMPLER_2D, ...
  int arraySize = 1;  // elements the program keeps (the driver may trim unused trailing ones)
  bool isArray = false;  // declared as an array, even of one element
  GLint location = -1;   // of the first element
  // Samplers: the texture unit each element reads, as the program has it
  // now (glGetUniformiv; 0 after linking). Empty for other types.
  std::vector<int> textureUnits;
};

// Every active uniform of a linked program that glUniform* can set, in the
// driver's order; uniforms inside uniform blocks are left out. Needs a
// current context; the program need not be bound.
std::vector<ReflectedUniform> reflectUniforms(const gl::Program& program);

enum class ScalarKind { Float, Int, Uint, Bool };

// Helpers on a GL type enum. Matrices are float with columns x rows
// components (mat2x3: 2 columns of 3). A sampler is one Int component, its
// texture unit. An unknown enum has 0 components and name "unknown".
int componentCount(GLenum type);
int matrixColumns(GLenum type);  // 0 unless a matrix
int matrixRows(GLenum type);     // 0 unless a matrix
ScalarKind scalarKind(GLenum type);
bool isMatrix(GLenum type);
bool isSampler(GLenum type);
bool isKnownType(GLenum type);
// The GLSL spelling: "vec3", "mat2x3", "samplerCube".
const char* typeName(GLenum type);
// The inverse; nullopt for a name that is not one of these types (a struct).
std::optional<GLenum> typeFromName(std::string_view name);

}  // namespace ps::live
