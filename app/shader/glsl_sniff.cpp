#include "shader/glsl_sniff.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace ps::live {

namespace {

// Words a GLSL translation unit (or an included file) may open with.
constexpr std::array<std::string_view, 44> kOpeningWords = {
    "precision", "uniform", "in", "out", "inout", "layout", "void", "struct", "const", "attribute", "varying",
    "flat", "smooth", "noperspective", "centroid", "invariant", "highp", "mediump", "lowp", "buffer", "shared",
    "float", "double", "int", "uint", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3",
    "uvec4", "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4", "sampler2D", "samplerCube", "subroutine"};

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

}  // namespace

bool looksLikeGlsl(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (text.substr(i, 2) == "//") {
      const auto end = text.find('\n', i);
      i = end == std::string_view::npos ? text.size() : end + 1;
    } else if (text.substr(i, 2) == "/*") {
      const auto end = text.find("*/", i + 2);
      if (end == std::string_view::npos) return true;  // a comment to the end: nothing else
      i = end + 2;
    } else {
      break;
    }
  }
  if (i == text.size()) return true;
  if (text[i] == '#') {
    // A directive GLSL knows; "#!/bin/sh" or "# a heading" is not one.
    std::size_t d = i + 1;
    while (d < text.size() && (text[d] == ' ' || text[d] == '\t')) ++d;
    std::size_t e = d;
    while (e < text.size() && isWordChar(text[e])) ++e;
    const std::string_view directive = text.substr(d, e - d);
    for (std::string_view known : {"version", "include", "define", "undef", "if", "ifdef", "ifndef", "else", "elif",
                                   "endif", "extension", "pragma", "line", "error"})
      if (directive == known) return true;
    return false;
  }
  std::size_t end = i;
  while (end < text.size() && isWordChar(text[end])) ++end;
  const std::string_view word = text.substr(i, end - i);
  if (word.empty()) return false;
  // mat2x3, dmat4, sampler2DArray, image2D and the rest of the type families.
  for (std::string_view family : {"mat", "dmat", "dvec", "sampler", "isampler", "usampler", "image", "iimage", "uimage"})
    if (word.rfind(family, 0) == 0 && word.size() > family.size()) return true;
  return std::find(kOpeningWords.begin(), kOpeningWords.end(), word) != kOpeningWords.end();
}

}  // namespace ps::live
