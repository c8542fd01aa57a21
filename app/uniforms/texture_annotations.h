#pragma once
// The annotations of a sampler2D's texture slot: @texture("file"),
// @filter(nearest|linear|mipmap), @wrap(repeat|clamp|mirror) and @srgb.
// Part of the annotation scanner (annotation_comment.h); no GL.
#include <string>
#include <string_view>

#include "uniforms/uniform_annotations.h"

namespace ps::live::glsl {

bool isTextureAnnotation(std::string_view name);

// Applies one of them, as written (hasArgs: it had parentheses, args what
// was between them), to h. Returns the warning's text when it is malformed
// (h unchanged then), empty when it applied.
std::string applyTextureAnnotation(std::string_view name, bool hasArgs, std::string_view args, UniformAnnotation& h);

// The file name in @texture's parentheses: one string in double quotes,
// without the quotes; the warning's text otherwise (in *problem).
std::string quotedFileName(std::string_view args, std::string* problem);

}  // namespace ps::live::glsl
