#include "shader/legacy_builtins.h"

#include <cctype>
#include <set>
#include <string>
#include <string_view>
#include <utility>

namespace ps::live {

namespace {

// A fixed-function built-in, matched by name or by prefix (the matrices'
// Inverse and Transpose forms, the eight texture coordinate sets), and what
// the contract offers in its place.
struct LegacyName {
  std::string_view name;
  bool prefix;
  std::string_view instead;
};

constexpr LegacyName kLegacy[] = {
    {"gl_ModelViewProjectionMatrix", true, "mvp"},
    {"gl_ModelViewMatrix", true, "modelViewMatrix"},
    {"gl_ProjectionMatrix", true, "projectionMatrix"},
    {"gl_NormalMatrix", false, "normalMatrix"},
    {"gl_TextureMatrix", true, "nothing: transform uv yourself"},
    {"gl_Vertex", false, "the attribute position (location 0)"},
    {"gl_Normal", false, "the attribute normal (location 1)"},
    {"gl_MultiTexCoord", true, "the attribute uv (location 2)"},
    {"gl_Color", false, "a uniform of your own"},
    {"gl_SecondaryColor", false, "a uniform of your own"},
    {"gl_LightSource", false, "lightPosition (world space), lightAmbient, lightDiffuse and lightSpecular"},
    {"gl_LightModel", false, "lightAmbient"},
    {"gl_FrontLightModelProduct", false, "materialAmbient * lightAmbient"},
    {"gl_FrontLightProduct", false, "the products of the material* and light* uniforms"},
    {"gl_FrontMaterial", false, "materialAmbient, materialDiffuse, materialSpecular and shininess"},
    {"gl_BackMaterial", false, "materialAmbient, materialDiffuse, materialSpecular and shininess"},
};

const LegacyName* lookUp(std::string_view word) {
  for (const LegacyName& l : kLegacy)
    if (l.prefix ? word.starts_with(l.name) : word == l.name) return &l;
  return nullptr;
}

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The expanded text's lines, each with its 1-based number there.
std::vector<std::string_view> splitLines(const std::string& text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    lines.emplace_back(text.data() + start, stop - start);
    start = stop + 1;
  }
  return lines;
}

}  // namespace

std::vector<Diagnostic> legacyBuiltinWarnings(const ExpandedSource& source) {
  std::string text;
  for (const std::string& s : source.strings) text += s;
  const std::vector<std::string_view> lines = splitLines(text);
  std::vector<Diagnostic> out;
  bool inBlockComment = false;
  for (std::size_t l = 0; l < lines.size() && l < source.lines.size(); ++l) {
    const SourceLine& from = source.lines[l];
    const std::string_view line = lines[l];
    std::set<std::string_view> said;  // one warning per built-in and line
    for (std::size_t i = 0; i < line.size();) {
      if (inBlockComment) {
        const std::size_t end = line.find("*/", i);
        if (end == std::string_view::npos) break;
        inBlockComment = false;
        i = end + 2;
        continue;
      }
      if (line.compare(i, 2, "//") == 0) break;
      if (line.compare(i, 2, "/*") == 0) {
        inBlockComment = true;
        i += 2;
        continue;
      }
      if (!identifierChar(line[i]) || (i > 0 && identifierChar(line[i - 1]))) {
        ++i;
        continue;
      }
      std::size_t end = i;
      while (end < line.size() && identifierChar(line[end])) ++end;
      const std::string_view word = line.substr(i, end - i);
      const LegacyName* legacy = from.line > 0 ? lookUp(word) : nullptr;
      if (legacy != nullptr && said.insert(legacy->name).second && from.string < source.stringFiles.size()) {
        out.push_back({Severity::Warning, source.stringFiles[from.string], from.line, int(i) + 1,
                       std::string(word) +
                           " is fixed-function OpenGL state, which this core-profile context does not keep: "
                           "it reads as the identity or zero here. The shader contract gives " +
                           std::string(legacy->instead) + " (shaders/README.md)"});
      }
      i = end;
    }
  }
  return out;
}

}  // namespace ps::live
