// GLSL's reserved words, types and built-in functions (GLSL 4.60 with the
// compatibility profile's older names, which the course's shaders use).
#include <algorithm>
#include <array>
#include <string_view>

#include "editor/glsl_tokens.h"

namespace ps::editor {

namespace {

using namespace std::string_view_literals;

// Sorted, for binary search (a test checks the order).
constexpr std::array kKeywords = {
    "attribute"sv, "break"sv, "buffer"sv, "case"sv, "centroid"sv, "coherent"sv, "const"sv, "continue"sv,
    "default"sv, "discard"sv, "do"sv, "else"sv, "false"sv, "flat"sv, "for"sv, "highp"sv, "if"sv, "in"sv,
    "inout"sv, "invariant"sv, "layout"sv, "lowp"sv, "mediump"sv, "noperspective"sv, "out"sv, "patch"sv,
    "precise"sv, "precision"sv, "readonly"sv, "restrict"sv, "return"sv, "sample"sv, "shared"sv, "smooth"sv,
    "struct"sv, "subroutine"sv, "switch"sv, "true"sv, "uniform"sv, "varying"sv, "volatile"sv, "while"sv,
    "writeonly"sv};

constexpr std::array kTypes = {
    "bool"sv, "bvec2"sv, "bvec3"sv, "bvec4"sv, "dmat2"sv, "dmat3"sv, "dmat4"sv, "double"sv, "dvec2"sv, "dvec3"sv,
    "dvec4"sv, "float"sv, "image2D"sv, "image3D"sv, "imageCube"sv, "int"sv, "isampler2D"sv, "isampler3D"sv,
    "ivec2"sv, "ivec3"sv, "ivec4"sv, "mat2"sv, "mat2x2"sv, "mat2x3"sv, "mat2x4"sv, "mat3"sv, "mat3x2"sv,
    "mat3x3"sv, "mat3x4"sv, "mat4"sv, "mat4x2"sv, "mat4x3"sv, "mat4x4"sv, "sampler1D"sv, "sampler1DShadow"sv,
    "sampler2D"sv, "sampler2DArray"sv, "sampler2DMS"sv, "sampler2DRect"sv, "sampler2DShadow"sv, "sampler3D"sv,
    "samplerBuffer"sv, "samplerCube"sv, "samplerCubeShadow"sv, "uint"sv, "usampler2D"sv, "usampler3D"sv,
    "uvec2"sv, "uvec3"sv, "uvec4"sv, "vec2"sv, "vec3"sv, "vec4"sv, "void"sv};

constexpr std::array kFunctions = {
    "abs"sv, "acos"sv, "acosh"sv, "all"sv, "any"sv, "asin"sv, "asinh"sv, "atan"sv, "atanh"sv, "barrier"sv,
    "bitCount"sv, "ceil"sv, "clamp"sv, "cos"sv, "cosh"sv, "cross"sv, "dFdx"sv, "dFdy"sv, "degrees"sv,
    "determinant"sv, "distance"sv, "dot"sv, "equal"sv, "exp"sv, "exp2"sv, "faceforward"sv, "findLSB"sv,
    "findMSB"sv, "floatBitsToInt"sv, "floatBitsToUint"sv, "floor"sv, "fma"sv, "fract"sv, "frexp"sv,
    "ftransform"sv, "fwidth"sv, "greaterThan"sv, "greaterThanEqual"sv, "imageLoad"sv, "imageStore"sv,
    "intBitsToFloat"sv, "inverse"sv, "inversesqrt"sv, "isinf"sv, "isnan"sv, "ldexp"sv, "length"sv, "lessThan"sv,
    "lessThanEqual"sv, "log"sv, "log2"sv, "matrixCompMult"sv, "max"sv, "min"sv, "mix"sv, "mod"sv, "modf"sv,
    "noise1"sv, "noise2"sv, "noise3"sv, "noise4"sv, "normalize"sv, "not"sv, "notEqual"sv, "outerProduct"sv,
    "packHalf2x16"sv, "packUnorm4x8"sv, "pow"sv, "radians"sv, "reflect"sv, "refract"sv, "round"sv,
    "roundEven"sv, "shadow2D"sv, "shadow2DProj"sv, "sign"sv, "sin"sv, "sinh"sv, "smoothstep"sv, "sqrt"sv,
    "step"sv, "tan"sv, "tanh"sv, "texelFetch"sv, "texelFetchOffset"sv, "texture"sv, "texture1D"sv,
    "texture2D"sv, "texture2DLod"sv, "texture2DProj"sv, "texture3D"sv, "textureCube"sv, "textureGather"sv,
    "textureGrad"sv, "textureLod"sv, "textureOffset"sv, "textureProj"sv, "textureSize"sv, "transpose"sv,
    "trunc"sv, "uintBitsToFloat"sv, "unpackHalf2x16"sv, "unpackUnorm4x8"sv};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& sorted, std::string_view word) {
  return std::binary_search(sorted.begin(), sorted.end(), word);
}

}  // namespace

TokenKind wordKind(std::string_view word) {
  if (word.starts_with("gl_")) return TokenKind::Variable;
  if (contains(kKeywords, word)) return TokenKind::Keyword;
  if (contains(kTypes, word)) return TokenKind::Type;
  if (contains(kFunctions, word)) return TokenKind::Function;
  return TokenKind::Plain;
}

bool glslWordListsAreSorted() {
  return std::is_sorted(kKeywords.begin(), kKeywords.end()) && std::is_sorted(kTypes.begin(), kTypes.end()) &&
         std::is_sorted(kFunctions.begin(), kFunctions.end());
}

}  // namespace ps::editor
