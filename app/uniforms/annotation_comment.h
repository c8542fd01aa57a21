#pragma once
// The @annotations in one line's `//` comment, read into a uniform's hints
// (shaders/README.md, "Annotations"). Every problem is a warning with the
// file, line and column of its '@', and what can still be read counts.
// Part of the annotation scanner (uniform_annotations.h); no GL.
#include <string>
#include <vector>

#include "shader/diagnostics.h"
#include "uniforms/glsl_declarations.h"
#include "uniforms/uniform_annotations.h"

namespace ps::live::glsl {

struct LineAnnotations {
  UniformAnnotation hints;
  // Columns of @default, @color, for the checks that need the declaration.
  int defaultColumn = 0;
  int colorColumn = 0;
  int textureColumn = 0;  // of the first of @texture, @filter, @wrap, @srgb
  bool anyKnown = false;  // a known annotation name appeared, valid or not
  int firstKnownColumn = 0;
  std::string firstKnownName;
};

Diagnostic warning(const std::string& file, int line, int column, std::string message);

// `comment` is the text after `//`, which starts at 1-based column
// commentColumn of the line `ref`.
LineAnnotations parseComment(const std::string& comment, int commentColumn, const LineRef& ref,
                             std::vector<Diagnostic>& warnings);

}  // namespace ps::live::glsl
