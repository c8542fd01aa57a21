#pragma once
// gl_FragCoord across the tiles of a large still. A still too large for one
// render target is drawn in tiles (render/still_render.h), and the driver's
// gl_FragCoord counts from the tile's own corner; a shader that divides it
// by `resolution`, as every fragment shader alone does, would draw each
// tile as if it were the whole image. So the fragment stage is compiled
// with gl_FragCoord redefined as the driver's plus the tile's corner in the
// whole image, a uniform the app sets (0 when the image is one tile, and in
// the window):
//
//   #define gl_FragCoord (gl_FragCoord + vec4(ps_tileOrigin, 0.0, 0.0))
//   uniform vec2 ps_tileOrigin;
//   #line N 0
//
// GLSL reserves macro names that start with "GL_" or hold "__", not
// "gl_"; a macro does not expand inside its own definition. The lines go in
// after the root's #version and #extension lines (an #extension must come
// before any declaration), and the #line directive after them gives the
// next line its old number, so diagnostics keep their lines. A shader that
// never mentions gl_FragCoord, or that redeclares it (a layout qualifier),
// is left as it is.
#include <string>
#include <vector>

#include "render/shader_contract.h"
#include "shader/shader_source.h"

namespace ps::live {

// The source strings to compile for a fragment stage: e.strings, changed as
// above when the shader reads gl_FragCoord.
std::vector<std::string> withTileOrigin(const ExpandedSource& e);

}  // namespace ps::live
