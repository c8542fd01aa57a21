#include "shader/tile_origin.h"

#include <algorithm>
#include <string_view>

namespace ps::live {

namespace {

// Lines that may (or must) precede the first declaration: blank ones, line
// comments, #version, #extension and #pragma.
bool isPreamble(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string_view::npos) return true;
  line.remove_prefix(first);
  if (line.starts_with("//")) return true;
  if (!line.starts_with("#")) return false;
  line.remove_prefix(1);
  line.remove_prefix(std::min(line.find_first_not_of(" \t"), line.size()));
  return line.starts_with("version") || line.starts_with("extension") || line.starts_with("pragma");
}

// `layout(origin_upper_left) in vec4 gl_FragCoord;`: the word before the
// name is its type.
bool redeclaresFragCoord(const std::vector<std::string>& strings) {
  constexpr std::string_view kName = "gl_FragCoord";
  for (const std::string& s : strings) {
    for (std::size_t at = s.find(kName); at != std::string::npos; at = s.find(kName, at + 1)) {
      std::size_t end = at;
      while (end > 0 && (s[end - 1] == ' ' || s[end - 1] == '\t' || s[end - 1] == '\n')) --end;
      if (end >= 4 && std::string_view(s).substr(end - 4, 4) == "vec4") return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> withTileOrigin(const ExpandedSource& e) {
  std::vector<std::string> strings = e.strings;
  bool reads = false;
  for (const std::string& s : strings) reads = reads || s.find("gl_FragCoord") != std::string::npos;
  if (!reads || strings.empty() || redeclaresFragCoord(strings)) return strings;

  std::string& root = strings.front();
  std::size_t at = 0;
  int line = 1;
  while (at < root.size()) {
    const std::size_t end = root.find('\n', at);
    const std::size_t next = end == std::string::npos ? root.size() : end + 1;
    if (!isPreamble(std::string_view(root).substr(at, next - at))) break;
    at = next;
    ++line;
  }
  const std::string precision = e.glslEs ? "highp " : "";
  std::string inserted = std::string("#define gl_FragCoord (gl_FragCoord + vec4(") + render::kTileOriginUniform +
                         ", 0.0, 0.0))\nuniform " + precision + "vec2 " + render::kTileOriginUniform + ";\n" +
                         lineDirective(line, 0, e.glslVersion, e.glslEs);
  if (at > 0 && root[at - 1] != '\n') inserted.insert(0, "\n");
  root.insert(at, inserted);
  return strings;
}

}  // namespace ps::live
