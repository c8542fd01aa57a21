#include "uniforms/uniform_values.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ps::live {

namespace {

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

bool fits(const UniformEntry& e, double v) {
  const bool whole = std::isfinite(v) && v == std::round(v);
  if (e.widget == WidgetKind::Sampler) return whole && v >= 0;
  switch (e.kind) {
    case ScalarKind::Int: return whole;
    case ScalarKind::Uint: return whole && v >= 0;
    case ScalarKind::Bool: return v == 0.0 || v == 1.0;
    case ScalarKind::Float: break;
  }
  return std::isfinite(v);
}

}  // namespace

double normalise(double v, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return v;
    case ScalarKind::Bool: return v != 0.0 ? 1.0 : 0.0;
    case ScalarKind::Int: return std::round(v);
    case ScalarKind::Uint: return std::max(0.0, std::round(v));
  }
  return v;
}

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

Status checkValues(const UniformEntry& e, std::string_view fullName, bool element, const std::vector<double>& given) {
  const std::string name(fullName);
  const std::size_t c = std::size_t(e.components);
  const std::size_t expected = element ? c : c * std::size_t(e.arraySize);
  if (given.size() != expected) {
    std::string message = name + " takes " + std::to_string(expected) + " value" + (expected == 1 ? "" : "s");
    if (!element && e.isArray) message += " (" + std::to_string(e.arraySize) + " x " + e.typeName + ")";
    message += ", got " + std::to_string(given.size());
    if (!element && e.isArray && given.size() == c) message += "; to set one element write " + e.name + "[i]";
    return fail(message);
  }
  for (double v : given) {
    if (fits(e, v)) continue;
    return fail(name + " (" + e.typeName + ") takes " +
                (e.widget == WidgetKind::Sampler ? "a texture unit >= 0" : kindWords(e.kind)) + ", got " + number(v));
  }
  return {};
}

}  // namespace ps::live
