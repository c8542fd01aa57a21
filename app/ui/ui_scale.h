#pragma once
// View > UI scale: either the monitor's content scale (what the desktop says
// a "100%" window should be magnified by), or a fixed factor the user picked.
// The choice is kept as JSON ({"scale": "monitor"} or {"scale": 1.5}) in
// ui_scale.json of the config folder. No ImGui here; ui/imgui_layer.cpp
// applies the factor to the style and the fonts.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/result.h"

namespace ps::ui {

struct UiScaleChoice {
  bool matchMonitor = true;
  float factor = 1.0f;  // when not matching the monitor
  bool operator==(const UiScaleChoice&) const = default;
};

inline constexpr float kMinUiScale = 0.5f;
inline constexpr float kMaxUiScale = 4.0f;

// 75% .. 200%, the menu's steps.
std::vector<float> uiScaleSteps();

// The factor the UI is drawn at, within kMinUiScale..kMaxUiScale.
float effectiveUiScale(const UiScaleChoice& choice, float contentScale);

// PS_CONTENT_SCALE's value as the monitor's content scale, for tests (Xvfb
// always reports 1) and for screens that report it wrong; nullopt when
// unset, and an error for a value that is no number in 0.5..4.
Result<std::optional<float>> forcedContentScale(const char* envValue);

UiScaleChoice uiScaleFromJson(const std::string& text, std::string* message);
std::string uiScaleToJson(const UiScaleChoice& choice);
// A missing file is the default (match the monitor) without a message.
UiScaleChoice loadUiScale(const std::filesystem::path& file, std::string* message);
Status saveUiScale(const std::filesystem::path& file, const UiScaleChoice& choice);

}  // namespace ps::ui
