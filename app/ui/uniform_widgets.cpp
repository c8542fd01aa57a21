#include "ui/uniform_widgets.h"

#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "ui/item_record.h"

namespace ps::ui {

namespace {

using live::ScalarKind;
using live::WidgetKind;

template <class T>
std::vector<T> slice(const std::vector<double>& v, int first, int count) {
  std::vector<T> out(std::size_t(count), T{});
  for (int i = 0; i < count && std::size_t(first + i) < v.size(); ++i) out[std::size_t(i)] = T(v[std::size_t(first + i)]);
  return out;
}

template <class T>
void store(std::vector<double>& v, int first, const std::vector<T>& values) {
  if (v.size() < std::size_t(first) + values.size()) v.resize(std::size_t(first) + values.size(), 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) v[std::size_t(first) + i] = double(values[i]);
}

bool floats(const live::UniformEntry& e, const char* label, std::vector<double>& v, int first) {
  const int n = e.components;
  auto f = slice<float>(v, first, n);
  bool changed = false;
  const auto& a = e.annotation;
  if (e.widget == WidgetKind::Color && (n == 3 || n == 4)) {
    changed = n == 3 ? item::ColorEdit3(label, f.data(), ImGuiColorEditFlags_Float)
                     : item::ColorEdit4(label, f.data(), ImGuiColorEditFlags_Float);
  } else if ((e.widget == WidgetKind::Slider || e.widget == WidgetKind::LogSlider) && a.range && n <= 4) {
    const ImGuiSliderFlags flags = e.widget == WidgetKind::LogSlider ? ImGuiSliderFlags_Logarithmic : 0;
    const float lo = float(a.range->first), hi = float(a.range->second);
    changed = item::SliderScalarN(label, ImGuiDataType_Float, f.data(), n, &lo, &hi, "%.3f", flags);
  } else {
    // A matrix shows one column per line (GL stores them column by column).
    const bool matrix = e.typeName.rfind("mat", 0) == 0;
    const int perRow = !matrix ? std::min(n, 4) : n == 4 ? 2 : n == 9 ? 3 : 4;
    const float speed = a.step ? float(*a.step) : 0.01f;
    for (int row = 0; row * perRow < n; ++row) {
      const std::string rowLabel = row == 0 ? std::string(label) : "##row" + std::to_string(row) + label;
      changed |= item::DragScalarN(rowLabel.c_str(), ImGuiDataType_Float, f.data() + row * perRow,
                                    std::min(perRow, n - row * perRow), speed, nullptr, nullptr, "%.3f");
    }
  }
  if (changed) store(v, first, f);
  return changed;
}

bool integers(const live::UniformEntry& e, const char* label, std::vector<double>& v, int first) {
  const int n = e.components;
  auto values = slice<int>(v, first, n);
  bool changed = false;
  if (e.annotation.range && n <= 4) {
    int lo = int(e.annotation.range->first), hi = int(e.annotation.range->second);
    changed = item::SliderScalarN(label, ImGuiDataType_S32, values.data(), n, &lo, &hi);
  } else {
    const float speed = e.annotation.step ? float(*e.annotation.step) : 0.2f;
    int lo = e.kind == ScalarKind::Uint ? 0 : INT32_MIN / 2;
    changed = item::DragScalarN(label, ImGuiDataType_S32, values.data(), n, speed, &lo, nullptr);
  }
  if (changed) store(v, first, values);
  return changed;
}

bool booleans(const live::UniformEntry& e, const char* label, std::vector<double>& v, int first) {
  bool changed = false;
  for (int i = 0; i < e.components; ++i) {
    bool b = std::size_t(first + i) < v.size() && v[std::size_t(first + i)] != 0.0;
    if (i > 0) ImGui::SameLine();
    const std::string id = e.components == 1 ? std::string(label) : "##" + std::to_string(i) + label;
    if (item::Checkbox(id.c_str(), &b)) {
      store(v, first + i, std::vector<int>{b ? 1 : 0});
      changed = true;
    }
  }
  if (e.components > 1) {
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
  }
  return changed;
}

}  // namespace

bool drawUniformWidget(const live::UniformEntry& entry, std::vector<double>& values, int element) {
  const int first = element * entry.components;
  std::string label = entry.label;
  if (entry.isArray) label += "[" + std::to_string(element) + "]";
  label += "##" + entry.name + std::to_string(element);
  switch (entry.kind) {
    case ScalarKind::Float: return floats(entry, label.c_str(), values, first);
    case ScalarKind::Int:
    case ScalarKind::Uint: return integers(entry, label.c_str(), values, first);
    case ScalarKind::Bool: return booleans(entry, label.c_str(), values, first);
  }
  return false;
}

}  // namespace ps::ui
