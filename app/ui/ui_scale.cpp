#include "ui/ui_scale.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::ui {

std::vector<float> uiScaleSteps() { return {0.75f, 1.0f, 1.25f, 1.5f, 1.75f, 2.0f}; }

namespace {
bool inRange(float f) { return std::isfinite(f) && f >= kMinUiScale && f <= kMaxUiScale; }
}  // namespace

float effectiveUiScale(const UiScaleChoice& choice, float contentScale) {
  const float f = choice.matchMonitor ? contentScale : choice.factor;
  return std::isfinite(f) ? std::clamp(f, kMinUiScale, kMaxUiScale) : 1.0f;
}

Result<std::optional<float>> forcedContentScale(const char* envValue) {
  if (envValue == nullptr || *envValue == '\0') return std::optional<float>{};
  float f = 0.0f;
  const char* end = envValue + std::strlen(envValue);
  const auto [ptr, ec] = std::from_chars(envValue, end, f);
  if (ec != std::errc() || ptr != end || !inRange(f))
    return fail(std::string("PS_CONTENT_SCALE=") + envValue + " is not a scale from 0.5 to 4; using the monitor's");
  return std::optional<float>{f};
}

UiScaleChoice uiScaleFromJson(const std::string& text, std::string* message) {
  const auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (json.is_object() && json.contains("scale")) {
    const auto& s = json["scale"];
    if (s.is_string() && s.get<std::string>() == "monitor") return {};
    if (s.is_number() && inRange(s.get<float>())) return {false, s.get<float>()};
  }
  if (message) *message = "does not hold a UI scale ({\"scale\": \"monitor\"} or a number from 0.5 to 4); matching the monitor";
  return {};
}

std::string uiScaleToJson(const UiScaleChoice& choice) {
  const nlohmann::json json = choice.matchMonitor ? nlohmann::json{{"scale", "monitor"}}
                                                  : nlohmann::json{{"scale", choice.factor}};
  return json.dump() + "\n";
}

UiScaleChoice loadUiScale(const std::filesystem::path& file, std::string* message) {
  if (message) message->clear();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {};
  auto text = live::readTextFile(file);
  if (!text) {
    if (message) *message = "cannot read " + file.string() + ": " + text.error();
    return {};
  }
  std::string why;
  const UiScaleChoice choice = uiScaleFromJson(*text, &why);
  if (!why.empty() && message) *message = file.string() + " " + why;
  return choice;
}

Status saveUiScale(const std::filesystem::path& file, const UiScaleChoice& choice) {
  return live::writeFileAtomically(file, uiScaleToJson(choice));
}

}  // namespace ps::ui
