#include "uniforms/uniform_entry.h"

#include <cctype>

namespace ps::live {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool isColourName(std::string_view name) {
  const std::string n = lower(name);
  for (const char* word : {"colour", "color", "ambient", "diffuse", "specular"}) {
    if (n.find(word) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

const char* widgetKindName(WidgetKind kind) {
  switch (kind) {
    case WidgetKind::Color: return "color";
    case WidgetKind::Slider: return "slider";
    case WidgetKind::LogSlider: return "log slider";
    case WidgetKind::Drag: return "drag";
    case WidgetKind::Checkbox: return "checkbox";
    case WidgetKind::ReadOnly: return "read-only";
    case WidgetKind::Sampler: return "sampler";
    case WidgetKind::Texture: return "texture";
    case WidgetKind::Hidden: return "hidden";
  }
  return "?";
}

bool isTextureSlot(const UniformEntry& e) { return !e.appFed && !e.isArray && e.typeName == "sampler2D"; }

WidgetKind widgetFor(const UniformEntry& e) {
  const auto& a = e.annotation;
  if (a.hidden) return WidgetKind::Hidden;
  if (e.appFed) return WidgetKind::ReadOnly;
  if (isTextureSlot(e)) return WidgetKind::Texture;
  if (isSampler(e.type) || e.typeName.starts_with("sampler") || e.typeName.starts_with("isampler") ||
      e.typeName.starts_with("usampler")) {
    return WidgetKind::Sampler;
  }
  if (e.kind == ScalarKind::Bool) return WidgetKind::Checkbox;
  const bool colourType = e.typeName == "vec3" || e.typeName == "vec4";
  if (colourType && (a.color || isColourName(e.name))) return WidgetKind::Color;
  if (a.drag || !a.range || (e.type != 0 && isMatrix(e.type))) return WidgetKind::Drag;
  return a.log ? WidgetKind::LogSlider : WidgetKind::Slider;
}

std::string describeType(const UniformEntry& e) {
  return e.isArray ? e.typeName + "[" + std::to_string(e.arraySize) + "]" : e.typeName;
}

}  // namespace ps::live
