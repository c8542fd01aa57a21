#include "uniforms/uniform_annotations.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "shader/shader_source.h"
#include "uniforms/annotation_comment.h"
#include "uniforms/glsl_declarations.h"

namespace ps::live {

using glsl::LineRef;
using glsl::warning;

namespace {

bool sameHints(const UniformAnnotation& a, const UniformAnnotation& b) {
  return a.range == b.range && a.defaultValue == b.defaultValue && a.step == b.step && a.log == b.log &&
         a.color == b.color && a.drag == b.drag && a.hidden == b.hidden && a.group == b.group && a.label == b.label &&
         a.texture == b.texture && a.filter == b.filter && a.wrap == b.wrap && a.srgb == b.srgb;
}

void copyHints(UniformAnnotation& to, const UniformAnnotation& from) {
  to.range = from.range;
  to.defaultValue = from.defaultValue;
  to.step = from.step;
  to.log = from.log;
  to.color = from.color;
  to.drag = from.drag;
  to.hidden = from.hidden;
  to.group = from.group;
  to.label = from.label;
  to.texture = from.texture;
  to.filter = from.filter;
  to.wrap = from.wrap;
  to.srgb = from.srgb;
}

// The texture annotations belong to a user's sampler2D only: the app feeds
// normalMap and lightProbe, and other types have no image to bind.
void checkTextureHints(UniformAnnotation& u, const std::string& name, const LineRef& ref, int column,
                       std::vector<Diagnostic>& warnings) {
  if (u.texture.empty() && !u.filter && !u.wrap && !u.srgb) return;
  std::string why;
  if (u.declaredType != "sampler2D") why = "@texture, @filter, @wrap and @srgb need a sampler2D; " + name + " is " + u.declaredType;
  else if (name == "normalMap" || name == "lightProbe") why = name + "'s image is the app's (the Textures section)";
  if (why.empty()) return;
  warnings.push_back(warning(ref.file, ref.line, column, why + "; ignored"));
  u.texture.clear();
  u.filter.reset();
  u.wrap.reset();
  u.srgb = false;
}

std::string where(const UniformAnnotation& a) { return a.file + ":" + std::to_string(a.line); }

// Adds one declaration (with its hints) to the scan.
void addUniform(AnnotationScan& scan, const std::string& name, UniformAnnotation u) {
  auto it = scan.byName.find(name);
  if (it == scan.byName.end()) {
    u.order = int(scan.byName.size());
    scan.byName.emplace(name, std::move(u));
    return;
  }
  UniformAnnotation& first = it->second;
  if (!u.annotated()) return;
  if (!first.annotated()) {
    copyHints(first, u);
  } else if (!sameHints(first, u)) {
    scan.warnings.push_back(warning(u.file, u.line, 0,
                                    name + " is annotated differently in " + where(first) +
                                        "; the annotations there count"));
  }
}

AnnotationScan scanUnit(const std::vector<LineRef>& lines) {
  AnnotationScan scan;
  const auto clean = glsl::stripComments(lines);
  const auto declarations = glsl::findDeclarations(glsl::tokenize(clean));

  std::map<std::size_t, glsl::LineAnnotations> parsed;  // by line index, parsed once
  for (const auto& d : declarations) {
    const LineRef& ref = lines[d.line];
    auto p = parsed.find(d.line);
    if (p == parsed.end()) {
      const auto& line = clean[d.line];
      p = parsed.emplace(d.line, glsl::parseComment(line.comment, line.commentColumn, ref, scan.warnings)).first;
    }
    UniformAnnotation u = p->second.hints;
    u.file = ref.file;
    u.line = ref.line;
    u.declaredType = d.type;
    u.arraySize = d.arraySize;

    const int components = componentsOfTypeName(d.type);
    if (!u.defaultValue.empty() && components > 0) {
      const int n = int(u.defaultValue.size());
      const bool fits = n == 1 || n == components || (d.arraySize > 1 && n == components * d.arraySize);
      if (!fits) {
        std::string takes = "1 or " + std::to_string(components);
        if (d.arraySize > 1) takes += " or " + std::to_string(components * d.arraySize);
        scan.warnings.push_back(warning(ref.file, ref.line, p->second.defaultColumn,
                                        "@default for " + d.type + " " + d.name + " takes " + takes +
                                            " values, got " + std::to_string(n) + "; ignored"));
        u.defaultValue.clear();
      }
    }
    if (u.color && d.type != "vec3" && d.type != "vec4") {
      scan.warnings.push_back(warning(ref.file, ref.line, p->second.colorColumn,
                                      "@color needs a vec3 or vec4; " + d.name + " is " + d.type + "; ignored"));
      u.color = false;
    }
    checkTextureHints(u, d.name, ref, p->second.textureColumn, scan.warnings);
    addUniform(scan, d.name, std::move(u));
  }

  for (std::size_t l = 0; l < clean.size(); ++l) {
    if (parsed.count(l) || clean[l].comment.empty()) continue;
    std::vector<Diagnostic> ignored;
    const auto a = glsl::parseComment(clean[l].comment, clean[l].commentColumn, lines[l], ignored);
    if (!a.anyKnown) continue;
    scan.warnings.push_back(warning(lines[l].file, lines[l].line, a.firstKnownColumn,
                                    "@" + a.firstKnownName +
                                        " belongs on the line that declares a uniform, and this line declares "
                                        "none; ignored"));
  }
  return scan;
}

}  // namespace

bool UniformAnnotation::annotated() const {
  return range || !defaultValue.empty() || step || log || color || drag || hidden || !group.empty() || !label.empty() ||
         !texture.empty() || filter || wrap || srgb;
}

TextureSampling UniformAnnotation::sampling() const {
  TextureSampling s;
  if (filter) s.filter = *filter;
  if (wrap) s.wrap = *wrap;
  s.srgb = srgb;
  return s;
}

const UniformAnnotation* AnnotationScan::find(const std::string& name) const {
  auto it = byName.find(name);
  return it == byName.end() ? nullptr : &it->second;
}

const std::vector<std::string>& knownAnnotations() {
  static const std::vector<std::string> names = {"range", "default", "step",    "log",    "color",
                                                 "drag",  "hidden",  "group",   "label",  "texture",
                                                 "filter", "wrap",   "srgb"};
  return names;
}

int componentsOfTypeName(std::string_view type) {
  if (type == "float" || type == "int" || type == "uint" || type == "bool" || type == "double") return 1;
  if (type.starts_with("sampler") || type.starts_with("isampler") || type.starts_with("usampler")) return 1;
  auto digit = [](char c) { return c >= '2' && c <= '4' ? c - '0' : 0; };
  for (std::string_view prefix : {"vec", "ivec", "uvec", "bvec", "dvec"}) {
    if (type.size() == prefix.size() + 1 && type.starts_with(prefix)) return digit(type.back());
  }
  for (std::string_view prefix : {"mat", "dmat"}) {
    if (!type.starts_with(prefix)) continue;
    const auto rest = type.substr(prefix.size());
    if (rest.size() == 1) return digit(rest[0]) * digit(rest[0]);
    if (rest.size() == 3 && rest[1] == 'x') return digit(rest[0]) * digit(rest[2]);
  }
  return 0;
}

std::optional<double> parseNumber(std::string_view text) {
  text = glsl::trim(text);
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  double v = 0.0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

AnnotationScan scanAnnotations(const std::vector<std::pair<std::string, std::string>>& files) {
  AnnotationScan scan;
  for (const auto& [file, text] : files) mergeScans(scan, scanUnit(glsl::splitLines(file, text)));
  return scan;
}

AnnotationScan scanExpandedSource(const ExpandedSource& e) {
  std::string joined;
  for (const auto& s : e.strings) joined += s;
  auto lines = glsl::splitLines("", joined);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < e.lines.size() && e.lines[i].string < e.stringFiles.size()) {
      lines[i].file = e.stringFiles[e.lines[i].string];
      lines[i].line = e.lines[i].line;
    } else if (!e.stringFiles.empty()) {
      lines[i].file = e.stringFiles.front();
    }
  }
  return scanUnit(lines);
}

AnnotationScan scanFiles(const std::vector<std::filesystem::path>& files,
                         const std::function<Result<std::string>(const std::filesystem::path&)>& read) {
  AnnotationScan scan;
  for (const auto& file : files) {
    auto text = read(file);
    if (!text) {
      scan.warnings.push_back(warning(file.string(), 0, 0, "annotations not read: " + text.error()));
      continue;
    }
    mergeScans(scan, scanUnit(glsl::splitLines(file.string(), *text)));
  }
  return scan;
}

void mergeScans(AnnotationScan& a, const AnnotationScan& b) {
  std::vector<std::pair<std::string, UniformAnnotation>> ordered(b.byName.begin(), b.byName.end());
  std::sort(ordered.begin(), ordered.end(), [](const auto& x, const auto& y) { return x.second.order < y.second.order; });
  for (auto& [name, u] : ordered) addUniform(a, name, u);
  // Both stages may include the same file: its warnings count once.
  for (const auto& w : b.warnings) {
    const bool seen = std::any_of(a.warnings.begin(), a.warnings.end(), [&](const Diagnostic& x) {
      return x.file == w.file && x.line == w.line && x.column == w.column && x.message == w.message;
    });
    if (!seen) a.warnings.push_back(w);
  }
}

}  // namespace ps::live
