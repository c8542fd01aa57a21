#include "uniforms/uniform_table.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <charconv>
#include <optional>
#include <span>
#include <utility>

#include "render/scene_textures.h"
#include "uniforms/name_suggestion.h"
#include "uniforms/uniform_values.h"

namespace ps::live {

namespace {

using Order = std::map<std::string, int, std::less<>>;

// What an entry had before this update, from its last version or from the
// memory of one that went away.
struct Previous {
  const std::vector<double>* value = nullptr;
  const std::vector<double>* defaultValue = nullptr;
  std::string typeName;
  int arraySize = 0;
  bool active = false;
};

// The value: the default, unless the user had changed the previous one and
// the type is the same, in which case their numbers stay (element by
// element as far as both have them).
void carryOver(UniformEntry& e, const std::optional<Previous>& previous) {
  e.value = e.defaultValue;
  if (!previous) return;
  if (previous->typeName != e.typeName) {
    e.note = "type changed from " + previous->typeName + " to " + e.typeName + ": reset to default";
    return;
  }
  if (*previous->value == *previous->defaultValue || e.components == 0) return;
  const std::size_t n = std::min(previous->value->size(), e.value.size());
  std::copy(previous->value->begin(), previous->value->begin() + std::ptrdiff_t(n), e.value.begin());
  if (previous->arraySize != e.arraySize && previous->active && e.active) {
    e.note = "array size changed from " + std::to_string(previous->arraySize) + " to " +
             std::to_string(e.arraySize) +
             (e.arraySize > previous->arraySize ? ": the new elements start at their default" : "");
  }
}

UniformEntry activeEntry(const ReflectedUniform& r) {
  UniformEntry e;
  e.name = r.name;
  e.type = r.type;
  e.typeName = typeName(r.type);
  e.arraySize = r.arraySize;
  e.isArray = r.isArray;
  e.components = componentCount(r.type);
  e.kind = scalarKind(r.type);
  e.active = true;
  return e;
}

UniformEntry inactiveEntry(const std::string& name, const UniformAnnotation& a) {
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
  return e;
}

// A struct or block declared as `light` is used when a member is
// ("light.position", "lights[0].colour").
bool usedByProgram(const std::string& name, const std::vector<ReflectedUniform>& reflected) {
  for (const auto& r : reflected) {
    if (r.name == name) return true;
    if (r.name.size() > name.size() && r.name.starts_with(name) &&
        (r.name[name.size()] == '.' || r.name[name.size()] == '[')) {
      return true;
    }
  }
  return false;
}

// One element's numbers (at most a mat4's 16) as GL takes them.
template <class T>
std::span<const T> converted(const double* v, std::size_t count, std::array<T, 16>& out) {
  assert(count <= out.size());
  for (std::size_t k = 0; k < count; ++k) out[k] = T(v[k]);
  return {out.data(), count};
}

void sortForDisplay(std::vector<UniformEntry>& entries, const Order& order) {
  auto orderOf = [&](const UniformEntry& e) { return order.find(e.name)->second; };
  std::vector<const UniformEntry*> bySource;
  for (const auto& e : entries) bySource.push_back(&e);
  std::sort(bySource.begin(), bySource.end(),
            [&](const UniformEntry* a, const UniformEntry* b) { return orderOf(*a) < orderOf(*b); });
  // The user's own @group names, in the order they first appear: the ones
  // that rank as unknown without them.
  const int unknown = groupRank(kGroupOther, {});
  std::vector<std::string> customGroups;
  for (const auto* e : bySource) {
    if (e->group == kGroupOther || groupRank(e->group, {}) != unknown) continue;
    if (std::find(customGroups.begin(), customGroups.end(), e->group) == customGroups.end())
      customGroups.push_back(e->group);
  }
  std::stable_sort(entries.begin(), entries.end(), [&](const UniformEntry& a, const UniformEntry& b) {
    const int ga = groupRank(a.group, customGroups), gb = groupRank(b.group, customGroups);
    if (ga != gb) return ga < gb;
    const int ra = contractRank(a.name), rb = contractRank(b.name);
    if (ra != rb) return ra < rb;
    return orderOf(a) < orderOf(b);
  });
}

// Each texture slot gets a unit of its own after the app's two, in display
// order; the value is the unit, so apply() points the sampler at it.
void assignTextureUnits(std::vector<UniformEntry>& entries) {
  int unit = render::kFirstUserTextureUnit;
  for (auto& e : entries) {
    if (!isTextureSlot(e) || !e.active) continue;
    e.defaultValue = {double(unit++)};
    e.value = e.defaultValue;
  }
}

}  // namespace

void UniformTable::update(const std::vector<ReflectedUniform>& reflected, const AnnotationScan& scan,
                          const AppDefaults& appDefaults) {
  std::map<std::string, UniformEntry, std::less<>> old;
  for (auto& e : entries_) {
    std::string name = e.name;
    old.emplace(std::move(name), std::move(e));
  }
  entries_.clear();

  // Source order; uniforms the scan did not see come after, as reflected.
  int next = int(scan.byName.size());
  Order order;
  auto add = [&](UniformEntry e, const std::vector<int>& textureUnits) {
    e.appFed = isAppFed(e.name);
    if (const auto* a = scan.find(e.name)) {
      e.annotation = *a;
      e.declared = true;
      order[e.name] = a->order;
    } else {
      order[e.name] = next++;
    }
    e.label = e.annotation.label.empty() ? e.name : e.annotation.label;
    e.group = e.annotation.group.empty() ? defaultGroup(e.name) : e.annotation.group;
    e.widget = widgetFor(e);
    computeDefault(e, appDefaults, textureUnits);
    std::optional<Previous> previous;
    if (auto it = old.find(e.name); it != old.end()) {
      const auto& p = it->second;
      previous = Previous{&p.value, &p.defaultValue, p.typeName, p.arraySize, p.active};
    } else if (auto r = remembered_.find(e.name); r != remembered_.end()) {
      const auto& p = r->second;
      previous = Previous{&p.value, &p.defaultValue, p.typeName, p.arraySize, p.active};
    }
    carryOver(e, previous);
    remembered_.erase(e.name);
    entries_.push_back(std::move(e));
  };

  for (const auto& r : reflected) {
    if (isKnownType(r.type)) add(activeEntry(r), r.textureUnits);
  }
  // Declared in the source but not in the program.
  for (const auto& [name, a] : scan.byName) {
    if (!usedByProgram(name, reflected)) add(inactiveEntry(name, a), {});
  }
  // What went away is remembered, in case it comes back.
  for (auto& [name, e] : old) {
    if (find(name)) continue;
    remembered_[name] = Remembered{e.typeName, e.arraySize, std::move(e.value), std::move(e.defaultValue), e.active};
  }
  sortForDisplay(entries_, order);
  assignTextureUnits(entries_);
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
    std::vector<std::string_view> candidates;
    for (const auto& c : entries_) candidates.push_back(c.name);
    const auto suggestion = closestName(name, candidates);
    return fail("no uniform named '" + std::string(name) + "' in this shader" +
                (suggestion ? "; did you mean '" + *suggestion + "'?" : std::string()));
  }
  if (e->appFed) return fail(e->name + " is set by the app every frame and cannot be set here");
  if (e->components == 0) return fail(e->name + " is a " + e->typeName + ", which has no values to set here");
  if (isTextureSlot(*e))
    return fail(e->name + " is a sampler2D: it takes an image file (--set " + e->name +
                "=FILE, or Open... in the Uniforms panel), not numbers");
  if (element && !e->isArray) return fail(e->name + " is a " + e->typeName + ", not an array");
  if (element && *element >= e->arraySize) {
    return fail(std::string(fullName) + " is out of range: " + e->name + " has " + std::to_string(e->arraySize) +
                " elements (0.." + std::to_string(e->arraySize - 1) + ")");
  }
  if (auto ok = checkValues(*e, fullName, element.has_value(), given); !ok) return ok;
  const std::size_t offset = element ? std::size_t(*element) * std::size_t(e->components) : 0;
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
  std::array<float, 16> floats;
  std::array<GLint, 16> ints;
  std::array<GLuint, 16> uints;
  for (const auto& e : entries_) {
    if (!e.active || e.appFed || !isKnownType(e.type)) continue;
    const std::size_t c = std::size_t(e.components);
    if (e.value.size() != c * std::size_t(e.arraySize)) continue;
    for (int i = 0; i < e.arraySize; ++i) {
      const GLint location =
          e.isArray ? program.uniformLocation(e.name + "[" + std::to_string(i) + "]") : program.uniformLocation(e.name);
      const double* v = e.value.data() + std::size_t(i) * c;
      if (isMatrix(e.type)) {
        program.setMatrices(location, matrixColumns(e.type), matrixRows(e.type), converted(v, c, floats));
      } else if (e.kind == ScalarKind::Float) {
        program.setFloats(location, int(c), converted(v, c, floats));
      } else if (e.kind == ScalarKind::Uint) {
        program.setUints(location, int(c), converted(v, c, uints));
      } else {  // ints, bools and samplers take the integer forms
        program.setInts(location, int(c), converted(v, c, ints));
      }
    }
  }
}

}  // namespace ps::live
