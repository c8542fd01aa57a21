#include "uniforms/uniform_table.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <utility>

#include "render/scene_params.h"

namespace ps::live {

namespace {

// The shortest decimal that reads back as the same float, as a double.
double shortestFloat(float f) {
  char buffer[32];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(f));
    if (std::strtof(buffer, nullptr) == f) break;
  }
  return std::strtod(buffer, nullptr);
}

std::vector<double> values(const glm::vec3& v) {
  return {shortestFloat(v.x), shortestFloat(v.y), shortestFloat(v.z)};
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Where a contract uniform goes, and its place in the group.
struct Placement {
  const char* group;
  int rank;
};

const std::map<std::string, Placement, std::less<>>& contractPlacement() {
  static const std::map<std::string, Placement, std::less<>> m = {
      {"materialAmbient", {kGroupMaterial, 0}},  {"materialDiffuse", {kGroupMaterial, 1}},
      {"materialSpecular", {kGroupMaterial, 2}}, {"shininess", {kGroupMaterial, 3}},
      {"lightPosition", {kGroupLight, 0}},       {"lightAmbient", {kGroupLight, 1}},
      {"lightDiffuse", {kGroupLight, 2}},        {"lightSpecular", {kGroupLight, 3}},
      {"heightAmplitude", {kGroupHeightField, 0}}, {"heightFrequency", {kGroupHeightField, 1}},
      {"time", {kGroupTime, 0}},                 {"frame", {kGroupTime, 1}},
      {"modelMatrix", {kGroupApp, 0}},           {"viewMatrix", {kGroupApp, 1}},
      {"projectionMatrix", {kGroupApp, 2}},      {"modelViewMatrix", {kGroupApp, 3}},
      {"normalMatrix", {kGroupApp, 4}},          {"mvp", {kGroupApp, 5}},
      {"cameraPosition", {kGroupApp, 6}},        {"resolution", {kGroupApp, 7}},
      {"mouse", {kGroupApp, 8}},                 {"normalMap", {kGroupApp, 9}},
      {"lightProbe", {kGroupApp, 10}},
  };
  return m;
}

WidgetKind widgetFor(const UniformEntry& e) {
  const auto& a = e.annotation;
  if (a.hidden) return WidgetKind::Hidden;
  if (e.appFed) return WidgetKind::ReadOnly;
  if (isSampler(e.type) || e.typeName.starts_with("sampler") || e.typeName.starts_with("isampler") ||
      e.typeName.starts_with("usampler")) {
    return WidgetKind::Sampler;
  }
  if (e.kind == ScalarKind::Bool) return WidgetKind::Checkbox;
  const bool colourType = e.typeName == "vec3" || e.typeName == "vec4";
  if (colourType) {
    const std::string n = lower(e.name);
    const bool named = n.find("colour") != std::string::npos || n.find("color") != std::string::npos ||
                       n.find("ambient") != std::string::npos || n.find("diffuse") != std::string::npos ||
                       n.find("specular") != std::string::npos;
    if (a.color || named) return WidgetKind::Color;
  }
  if (a.drag || !a.range || (e.type != 0 && isMatrix(e.type))) return WidgetKind::Drag;
  return a.log ? WidgetKind::LogSlider : WidgetKind::Slider;
}

// A value as the entry's kind stores it.
double normalise(double v, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return v;
    case ScalarKind::Bool: return v != 0.0 ? 1.0 : 0.0;
    case ScalarKind::Int: return std::round(v);
    case ScalarKind::Uint: return std::max(0.0, std::round(v));
  }
  return v;
}

// `given` spread over an entry's components and elements: all of them as
// they are, one element's (for each element), or one number (every
// component; a matrix's diagonal). Empty when the count fits none of these.
std::vector<double> spread(const std::vector<double>& given, const UniformEntry& e) {
  const std::size_t c = std::size_t(e.components);
  const std::size_t total = c * std::size_t(e.arraySize);
  if (c == 0 || given.empty()) return {};
  std::vector<double> element;
  if (given.size() == total) {
    std::vector<double> out;
    for (double v : given) out.push_back(normalise(v, e.kind));
    return out;
  }
  if (given.size() == c) {
    element = given;
  } else if (given.size() == 1) {
    const int columns = e.type != 0 ? matrixColumns(e.type) : 0;
    if (columns > 0) {
      const int rows = matrixRows(e.type);
      element.assign(c, 0.0);
      for (int i = 0; i < std::min(columns, rows); ++i) element[std::size_t(i * rows + i)] = given[0];
    } else {
      element.assign(c, given[0]);
    }
  } else {
    return {};
  }
  std::vector<double> out;
  for (int i = 0; i < e.arraySize; ++i) {
    for (double v : element) out.push_back(normalise(v, e.kind));
  }
  return out;
}

void computeDefault(UniformEntry& e, const AppDefaults& app, const std::vector<int>& textureUnits) {
  if (!e.annotation.defaultValue.empty()) {
    auto v = spread(e.annotation.defaultValue, e);
    if (!v.empty()) {
      e.defaultValue = std::move(v);
      e.defaultSource = DefaultSource::Annotation;
      return;
    }
  }
  if (auto it = app.find(e.name); it != app.end() && it->second.size() == std::size_t(e.components)) {
    e.defaultValue = spread(it->second, e);
    e.defaultSource = DefaultSource::App;
    return;
  }
  const std::size_t total = std::size_t(e.components) * std::size_t(e.arraySize);
  if (!textureUnits.empty() && textureUnits.size() * std::size_t(e.components) == total) {
    e.defaultValue.assign(textureUnits.begin(), textureUnits.end());
    e.defaultSource = DefaultSource::Program;
    return;
  }
  e.defaultSource = DefaultSource::Zero;
  e.defaultValue = e.type != 0 && isMatrix(e.type) ? spread({1.0}, e) : std::vector<double>(total, 0.0);
  // "Zero" means the nearest value the slider can show: a @range(1, 16)
  // starts at 1, not below its own range.
  if (e.annotation.range) {
    for (double& v : e.defaultValue) v = std::clamp(v, e.annotation.range->first, e.annotation.range->second);
  }
}

std::string typeWithArray(const std::string& typeName, int arraySize, bool isArray) {
  return isArray ? typeName + "[" + std::to_string(arraySize) + "]" : typeName;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

const char* kindWords(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return "numbers";
    case ScalarKind::Int: return "whole numbers";
    case ScalarKind::Uint: return "whole numbers >= 0";
    case ScalarKind::Bool: return "true/false (1/0)";
  }
  return "numbers";
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

AppDefaults appDefaultValues() {
  const render::SceneParams p = render::defaultSceneParams();
  return {
      {"materialAmbient", values(p.material.ambient)},
      {"materialDiffuse", values(p.material.diffuse)},
      {"materialSpecular", values(p.material.specular)},
      {"shininess", {shortestFloat(p.material.shininess)}},
      {"lightPosition", values(p.light.position)},
      {"lightAmbient", values(p.light.ambient)},
      {"lightDiffuse", values(p.light.diffuse)},
      {"lightSpecular", values(p.light.specular)},
      {"heightAmplitude", {shortestFloat(p.height.amplitude)}},
      {"heightFrequency", {shortestFloat(p.height.frequency)}},
  };
}

const std::vector<std::string>& appFedNames() {
  static const std::vector<std::string> names = {
      "modelMatrix",    "viewMatrix", "projectionMatrix", "modelViewMatrix", "normalMatrix", "mvp",
      "cameraPosition", "resolution", "mouse",            "frame",           "time",         "normalMap",
      "lightProbe"};
  return names;
}

bool isAppFed(std::string_view name) {
  const auto& names = appFedNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

const char* widgetKindName(WidgetKind kind) {
  switch (kind) {
    case WidgetKind::Color: return "color";
    case WidgetKind::Slider: return "slider";
    case WidgetKind::LogSlider: return "log slider";
    case WidgetKind::Drag: return "drag";
    case WidgetKind::Checkbox: return "checkbox";
    case WidgetKind::ReadOnly: return "read-only";
    case WidgetKind::Sampler: return "sampler";
    case WidgetKind::Hidden: return "hidden";
  }
  return "?";
}

std::string describeType(const UniformEntry& e) { return typeWithArray(e.typeName, e.arraySize, e.isArray); }

void UniformTable::update(const std::vector<ReflectedUniform>& reflected, const AnnotationScan& scan,
                          const AppDefaults& appDefaults) {
  std::map<std::string, UniformEntry, std::less<>> old;
  for (auto& e : entries_) {
    std::string name = e.name;
    old.emplace(std::move(name), std::move(e));
  }
  entries_.clear();

  // Order of first appearance, for uniforms the scan did not see.
  int next = int(scan.byName.size());
  std::map<std::string, int, std::less<>> order;

  auto build = [&](UniformEntry e, const std::vector<int>& textureUnits) {
    e.appFed = isAppFed(e.name);
    if (const auto* a = scan.find(e.name)) {
      e.annotation = *a;
      e.declared = true;
      order[e.name] = a->order;
    } else {
      order[e.name] = next++;
    }
    e.label = e.annotation.label.empty() ? e.name : e.annotation.label;
    if (!e.annotation.group.empty()) {
      e.group = e.annotation.group;
    } else if (auto it = contractPlacement().find(e.name); it != contractPlacement().end()) {
      e.group = it->second.group;
    } else {
      e.group = e.appFed ? kGroupApp : kGroupOther;
    }
    e.widget = widgetFor(e);
    computeDefault(e, appDefaults, textureUnits);

    // The value: carried over from this entry's last version, or from one
    // remembered since it went away.
    const std::vector<double>* previous = nullptr;
    const std::vector<double>* previousDefault = nullptr;
    std::string previousType;
    int previousSize = 0;
    bool previousActive = false;
    if (auto it = old.find(e.name); it != old.end()) {
      previous = &it->second.value;
      previousDefault = &it->second.defaultValue;
      previousType = it->second.typeName;
      previousSize = it->second.arraySize;
      previousActive = it->second.active;
    } else if (auto r = remembered_.find(e.name); r != remembered_.end()) {
      previous = &r->second.value;
      previousDefault = &r->second.defaultValue;
      previousType = r->second.typeName;
      previousSize = r->second.arraySize;
      previousActive = r->second.active;
    }
    e.value = e.defaultValue;
    if (previous && previousType != e.typeName) {
      e.note = "type changed from " + previousType + " to " + e.typeName + ": reset to default";
    } else if (previous && *previous != *previousDefault && e.components > 0) {
      // Changed by the user: keep it, element by element as far as both have them.
      const std::size_t n = std::min(previous->size(), e.value.size());
      std::copy(previous->begin(), previous->begin() + std::ptrdiff_t(n), e.value.begin());
      if (previousSize != e.arraySize && previousActive && e.active) {
        e.note = "array size changed from " + std::to_string(previousSize) + " to " + std::to_string(e.arraySize) +
                 (e.arraySize > previousSize ? ": the new elements start at their default" : "");
      }
    }
    remembered_.erase(e.name);
    entries_.push_back(std::move(e));
  };

  std::set<std::string, std::less<>> activeNames;
  for (const auto& r : reflected) {
    if (!isKnownType(r.type)) continue;
    UniformEntry e;
    e.name = r.name;
    e.type = r.type;
    e.typeName = typeName(r.type);
    e.arraySize = r.arraySize;
    e.isArray = r.isArray;
    e.components = componentCount(r.type);
    e.kind = scalarKind(r.type);
    e.active = true;
    activeNames.insert(r.name);
    build(std::move(e), r.textureUnits);
  }

  // Declared but not in the program. A struct or block declared as `light`
  // is active when a member is ("light.position", "lights[0].colour").
  auto usedByProgram = [&](const std::string& name) {
    if (activeNames.count(name)) return true;
    for (const auto& r : reflected) {
      if (r.name.size() > name.size() && r.name.starts_with(name) &&
          (r.name[name.size()] == '.' || r.name[name.size()] == '[')) {
        return true;
      }
    }
    return false;
  };
  for (const auto& [name, a] : scan.byName) {
    if (usedByProgram(name)) continue;
    UniformEntry e;
    e.name = name;
    const auto type = typeFromName(a.declaredType);
    e.type = type ? *type : 0;
    e.typeName = type ? typeName(*type) : a.declaredType;  // mat3x3 is listed as mat3, as the driver has it
    e.arraySize = std::max(a.arraySize, 1);
    e.isArray = a.arraySize != 1;
    e.components = componentsOfTypeName(a.declaredType);
    e.kind = type ? scalarKind(*type) : ScalarKind::Float;
    e.active = false;
    e.inactiveReason = "declared in " + a.file + ":" + std::to_string(a.line) +
                       " but not used by the compiled program, so the driver removed it";
    build(std::move(e), {});
  }

  // What went away is remembered, in case it comes back.
  for (auto& [name, e] : old) {
    if (find(name)) continue;
    remembered_[name] = Remembered{e.typeName, e.arraySize, std::move(e.value), std::move(e.defaultValue), e.active};
  }

  // Display order.
  std::map<std::string, int, std::less<>> customGroupOrder;
  {
    std::vector<const UniformEntry*> byOrder;
    for (const auto& e : entries_) byOrder.push_back(&e);
    std::sort(byOrder.begin(), byOrder.end(),
              [&](const UniformEntry* a, const UniformEntry* b) { return order[a->name] < order[b->name]; });
    for (const auto* e : byOrder) {
      if (e->group != kGroupMaterial && e->group != kGroupLight && e->group != kGroupHeightField &&
          e->group != kGroupTime && e->group != kGroupOther && e->group != kGroupApp) {
        customGroupOrder.emplace(e->group, int(customGroupOrder.size()));
      }
    }
  }
  auto groupRank = [&](const std::string& g) {
    if (g == kGroupMaterial) return 0;
    if (g == kGroupLight) return 1;
    if (g == kGroupHeightField) return 2;
    if (g == kGroupTime) return 3;
    if (g == kGroupOther) return 1000000;
    if (g == kGroupApp) return 1000001;
    return 4 + customGroupOrder[g];
  };
  auto nameRank = [](const UniformEntry& e) {
    auto it = contractPlacement().find(e.name);
    return it == contractPlacement().end() ? 1000 : it->second.rank;
  };
  std::stable_sort(entries_.begin(), entries_.end(), [&](const UniformEntry& a, const UniformEntry& b) {
    const int ga = groupRank(a.group), gb = groupRank(b.group);
    if (ga != gb) return ga < gb;
    const int ra = nameRank(a), rb = nameRank(b);
    if (ra != rb) return ra < rb;
    return order[a.name] < order[b.name];
  });
  ++revision_;
}

std::vector<std::string> UniformTable::groups() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) {
    if (out.empty() || out.back() != e.group) out.push_back(e.group);
  }
  return out;
}

const UniformEntry* UniformTable::find(std::string_view name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

UniformEntry* UniformTable::findMutable(std::string_view name) {
  return const_cast<UniformEntry*>(std::as_const(*this).find(name));
}

Status UniformTable::set(std::string_view fullName, const std::vector<double>& given) {
  // "name[i]": one element.
  std::string_view name = fullName;
  std::optional<int> element;
  if (const auto open = fullName.find('['); open != std::string_view::npos && fullName.ends_with("]")) {
    name = fullName.substr(0, open);
    const auto digits = fullName.substr(open + 1, fullName.size() - open - 2);
    int index = -1;
    auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec != std::errc() || p != digits.data() + digits.size() || index < 0) {
      return fail(std::string(fullName) + ": the index must be a whole number >= 0");
    }
    element = index;
  }
  UniformEntry* e = findMutable(name);
  if (!e) {
    std::string message = "no uniform named '" + std::string(name) + "' in this shader";
    const UniformEntry* best = nullptr;
    std::size_t bestDistance = 0;
    for (const auto& candidate : entries_) {
      const std::size_t d = editDistance(name, candidate.name);
      if (!best || d < bestDistance) {
        best = &candidate;
        bestDistance = d;
      }
    }
    if (best && bestDistance <= std::max<std::size_t>(2, name.size() / 4)) {
      message += "; did you mean '" + best->name + "'?";
    }
    return fail(message);
  }
  if (e->appFed) {
    return fail(e->name + " is set by the app every frame and cannot be set here");
  }
  if (e->components == 0) {
    return fail(e->name + " is a " + e->typeName + ", which has no values to set here");
  }
  if (element && !e->isArray) return fail(e->name + " is a " + e->typeName + ", not an array");
  if (element && *element >= e->arraySize) {
    return fail(std::string(fullName) + " is out of range: " + e->name + " has " + std::to_string(e->arraySize) +
                " elements (0.." + std::to_string(e->arraySize - 1) + ")");
  }
  const std::size_t c = std::size_t(e->components);
  const std::size_t expected = element ? c : c * std::size_t(e->arraySize);
  if (given.size() != expected) {
    std::string message = std::string(fullName) + " takes " + std::to_string(expected) + " value" +
                          (expected == 1 ? "" : "s");
    if (!element && e->isArray) {
      message += " (" + std::to_string(e->arraySize) + " x " + e->typeName + ")";
    }
    message += ", got " + std::to_string(given.size());
    if (!element && e->isArray && given.size() == c) {
      message += "; to set one element write " + e->name + "[i]";
    }
    return fail(message);
  }
  for (double v : given) {
    const bool whole = std::isfinite(v) && v == std::round(v);
    bool fits = std::isfinite(v);
    if (e->kind == ScalarKind::Int) fits = whole;
    if (e->kind == ScalarKind::Uint) fits = whole && v >= 0;
    if (e->kind == ScalarKind::Bool) fits = v == 0.0 || v == 1.0;
    if (e->widget == WidgetKind::Sampler) fits = whole && v >= 0;
    if (!fits) {
      return fail(std::string(fullName) + " (" + e->typeName + ") takes " +
                  (e->widget == WidgetKind::Sampler ? "a texture unit >= 0" : kindWords(e->kind)) + ", got " +
                  number(v));
    }
  }
  const std::size_t offset = element ? std::size_t(*element) * c : 0;
  std::copy(given.begin(), given.end(), e->value.begin() + std::ptrdiff_t(offset));
  e->note.clear();
  ++revision_;
  return {};
}

Status UniformTable::resetToDefault(std::string_view name) {
  UniformEntry* e = findMutable(name);
  if (!e) return fail("no uniform named '" + std::string(name) + "' in this shader");
  e->value = e->defaultValue;
  e->note.clear();
  ++revision_;
  return {};
}

void UniformTable::resetAllToDefaults() {
  for (auto& e : entries_) {
    e.value = e.defaultValue;
    e.note.clear();
  }
  ++revision_;
}

void UniformTable::apply(const gl::Program& program) const {
#ifndef NDEBUG
  GLint current = 0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &current);
  assert(GLuint(current) == program.id() && "UniformTable::apply needs the program bound with use()");
#endif
  for (const auto& e : entries_) {
    if (!e.active || e.appFed || !isKnownType(e.type)) continue;
    const std::size_t c = std::size_t(e.components);
    if (e.value.size() != c * std::size_t(e.arraySize)) continue;
    for (int i = 0; i < e.arraySize; ++i) {
      const GLint location =
          e.isArray ? program.uniformLocation(e.name + "[" + std::to_string(i) + "]") : program.uniformLocation(e.name);
      if (location < 0) continue;
      const double* v = e.value.data() + std::size_t(i) * c;
      if (isMatrix(e.type)) {
        float f[16];
        for (std::size_t k = 0; k < c; ++k) f[k] = float(v[k]);
        switch (e.type) {
          case GL_FLOAT_MAT2: glUniformMatrix2fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT3: glUniformMatrix3fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT4: glUniformMatrix4fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT2x3: glUniformMatrix2x3fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT2x4: glUniformMatrix2x4fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT3x2: glUniformMatrix3x2fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT3x4: glUniformMatrix3x4fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT4x2: glUniformMatrix4x2fv(location, 1, GL_FALSE, f); break;
          case GL_FLOAT_MAT4x3: glUniformMatrix4x3fv(location, 1, GL_FALSE, f); break;
          default: break;
        }
        continue;
      }
      switch (e.kind) {
        case ScalarKind::Float: {
          float f[4];
          for (std::size_t k = 0; k < c; ++k) f[k] = float(v[k]);
          if (c == 1) glUniform1fv(location, 1, f);
          if (c == 2) glUniform2fv(location, 1, f);
          if (c == 3) glUniform3fv(location, 1, f);
          if (c == 4) glUniform4fv(location, 1, f);
          break;
        }
        case ScalarKind::Int:
        case ScalarKind::Bool: {  // bools and samplers are set with the integer forms
          GLint n[4];
          for (std::size_t k = 0; k < c; ++k) n[k] = GLint(v[k]);
          if (c == 1) glUniform1iv(location, 1, n);
          if (c == 2) glUniform2iv(location, 1, n);
          if (c == 3) glUniform3iv(location, 1, n);
          if (c == 4) glUniform4iv(location, 1, n);
          break;
        }
        case ScalarKind::Uint: {
          GLuint n[4];
          for (std::size_t k = 0; k < c; ++k) n[k] = GLuint(v[k]);
          if (c == 1) glUniform1uiv(location, 1, n);
          if (c == 2) glUniform2uiv(location, 1, n);
          if (c == 3) glUniform3uiv(location, 1, n);
          if (c == 4) glUniform4uiv(location, 1, n);
          break;
        }
      }
    }
  }
}

}  // namespace ps::live
