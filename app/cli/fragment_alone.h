#pragma once
// `ProgrammableShading shader.frag`: a fragment shader given alone is drawn
// on a full-screen quad with a built-in vertex shader, as Shadertoy,
// glslViewer and KodeLife do.
#include <string>

namespace ps::cli {

// Found through the data paths like the other shipped shaders.
inline constexpr const char* kQuadVertexShader = "shaders/quad.vert";

// Whether the one shader on a command line is a fragment shader: by its
// extension (.frag, .fs, .fsh yes; .vert, .vs, .vsh no), else by its text,
// which is a vertex shader's only if it mentions gl_Position. A file that
// cannot be read (or is no regular file) is taken as a vertex shader, as
// before, so the error that follows names it in its usual place.
bool isFragmentShaderFile(const std::string& path);

}  // namespace ps::cli
