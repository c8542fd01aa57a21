#pragma once
// Course shaders as users bring them (#version 110 or 120, written for
// fixed-function OpenGL) read state that a core-profile context does not
// keep: gl_ModelViewMatrix, gl_NormalMatrix, gl_LightSource[0],
// gl_FrontMaterial, and attributes other than the one aliased to generic
// attribute 0. The program asks for a compatibility-profile context first,
// where that state is fed (render/fixed_function.h); where the driver gives
// only a core one, Mesa compiles such shaders all the same, and the
// matrices read as the identity, so the picture is wrong without a word.
// There each use is a warning at its file, line and column, naming what
// the shader contract gives instead (shaders/README.md); the builder asks
// for these only on such a context. gl_FragColor and
// the gl_TexCoord varyings need no state and work as written: they are not
// warned about.
#include <vector>

#include "shader/diagnostics.h"
#include "shader/shader_source.h"

namespace ps::live {

// The warnings for one expanded stage, in text order; one per line and
// built-in. Comments are skipped.
std::vector<Diagnostic> legacyBuiltinWarnings(const ExpandedSource& source);

}  // namespace ps::live
