#include "uniforms/texture_annotations.h"

#include "uniforms/glsl_declarations.h"

namespace ps::live::glsl {

bool isTextureAnnotation(std::string_view name) {
  return name == "texture" || name == "filter" || name == "wrap" || name == "srgb";
}

std::string quotedFileName(std::string_view args, std::string* problem) {
  const std::string_view text = trim(args);
  const bool quoted = text.size() >= 2 && text.front() == '"' && text.back() == '"' &&
                      text.find('"', 1) == text.size() - 1;
  if (!quoted) {
    *problem = "@texture(" + std::string(args) + ") takes a file name in double quotes, e.g. @texture(\"wood.png\")";
    return {};
  }
  const std::string_view name = trim(text.substr(1, text.size() - 2));
  if (name.empty()) *problem = "@texture(\"\") names no file";
  return std::string(name);
}

std::string applyTextureAnnotation(std::string_view name, bool hasArgs, std::string_view args, UniformAnnotation& h) {
  const std::string at = "@" + std::string(name);
  if (name == "srgb") {
    h.srgb = true;
    return hasArgs ? at + " takes no arguments; (" + std::string(args) + ") ignored" : std::string();
  }
  if (!hasArgs) {
    if (name == "texture") return at + " needs a file name, e.g. @texture(\"wood.png\"); ignored";
    return at + (name == "filter" ? " needs one of nearest, linear, mipmap, e.g. @filter(nearest); ignored"
                                  : " needs one of repeat, clamp, mirror, e.g. @wrap(clamp); ignored");
  }
  if (name == "texture") {
    std::string problem;
    std::string file = quotedFileName(args, &problem);
    if (!problem.empty()) return problem + "; ignored";
    h.texture = std::move(file);
    return {};
  }
  const std::string_view value = trim(args);
  if (name == "filter") {
    const auto filter = textureFilterNamed(value);
    if (!filter) return at + "(" + std::string(args) + "): the filter is nearest, linear or mipmap; ignored";
    h.filter = filter;
    return {};
  }
  const auto wrap = textureWrapNamed(value);
  if (!wrap) return at + "(" + std::string(args) + "): the wrap mode is repeat, clamp or mirror; ignored";
  h.wrap = wrap;
  return {};
}

}  // namespace ps::live::glsl
