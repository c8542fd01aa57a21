#include "scene/json_reader.h"

#include <cmath>
#include <cstdint>

#include "scene/scene_file.h"

namespace ps::scene {

namespace {

// Far past any scene's size, and small enough that every product of a
// transform stays a finite float.
constexpr double kMaxMagnitude = 1e6;

bool finiteNumber(const json& v) {
  return v.is_number() && std::isfinite(v.get<double>()) && std::abs(v.get<double>()) <= kMaxMagnitude;
}

}  // namespace

JsonReader::JsonReader(const json& object, std::string file, std::string at, std::string* problem)
    : object_(object), file_(std::move(file)), at_(std::move(at)), problem_(problem) {}

const json* JsonReader::find(const char* name) const {
  if (!ok()) return nullptr;
  const auto it = object_.find(name);
  return it == object_.end() ? nullptr : &*it;
}

std::string JsonReader::pathOf(std::string_view name) const {
  if (name.empty()) return at_.empty() ? std::string("the top object") : at_;
  return at_.empty() ? std::string(name) : at_ + "." + std::string(name);
}

void JsonReader::problem(std::string_view name, const std::string& what) {
  if (ok()) *problem_ = file_ + ": " + pathOf(name) + ": " + what;
}

void JsonReader::wrongType(std::string_view name, const json& value, const char* expected) {
  problem(name, std::string("expected ") + expected + ", got " + article(value));
}

void JsonReader::onlyFields(std::initializer_list<const char*> names) {
  for (const auto& [key, value] : object_.items()) {
    bool known = false;
    std::string list;
    for (const char* n : names) {
      known = known || key == n;
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (known) continue;
    const std::string shown = key.size() > 40 ? key.substr(0, 40) + "..." : key;
    problem("", "unknown field '" + shown + "' (the fields here are " + list + ")");
    return;
  }
}

void JsonReader::read(const char* name, std::string& out, bool required) {
  const json* v = find(name);
  if (v == nullptr) {
    if (required) problem(name, "is missing");
    return;
  }
  if (!v->is_string()) return wrongType(name, *v, "a string");
  const auto& s = v->get_ref<const std::string&>();
  if (s.size() > SceneLimits::kString)
    return problem(name, "is " + std::to_string(s.size()) + " bytes long; at most " +
                             std::to_string(SceneLimits::kString) + " are read");
  if (required && s.empty()) return problem(name, "is empty");
  out = s;
}

void JsonReader::read(const char* name, float& out) {
  const json* v = find(name);
  if (v == nullptr) return;
  if (!finiteNumber(*v)) return wrongType(name, *v, "a number within +-1e6");
  out = float(v->get<double>());
}

void JsonReader::read(const char* name, int& out, int lo, int hi) {
  const json* v = find(name);
  if (v == nullptr) return;
  const bool fits = v->is_number_integer() && v->get<std::int64_t>() >= lo && v->get<std::int64_t>() <= hi;
  if (!fits) {
    const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
    return wrongType(name, *v, range.c_str());
  }
  out = int(v->get<std::int64_t>());
}

void JsonReader::read(const char* name, bool& out) {
  const json* v = find(name);
  if (v == nullptr) return;
  if (!v->is_boolean()) return wrongType(name, *v, "true or false");
  out = v->get<bool>();
}

void JsonReader::read(const char* name, glm::vec3& out) {
  const json* v = find(name);
  if (v == nullptr) return;
  if (!v->is_array() || v->size() != 3 || !finiteNumber((*v)[0]) || !finiteNumber((*v)[1]) || !finiteNumber((*v)[2]))
    return wrongType(name, *v, "an array of 3 numbers within +-1e6");
  out = {float((*v)[0].get<double>()), float((*v)[1].get<double>()), float((*v)[2].get<double>())};
}

const json* JsonReader::object(const char* name) {
  const json* v = find(name);
  if (v != nullptr && !v->is_object()) {
    wrongType(name, *v, "an object");
    return nullptr;
  }
  return v;
}

std::string JsonReader::article(const json& value) {
  if (value.is_number_integer()) return "a whole number";
  if (value.is_number()) return "a number";
  if (value.is_null()) return "null";
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  const std::string type = value.type_name();
  return (type == "array" || type == "object" ? "an " : "a ") + type;
}

}  // namespace ps::scene
