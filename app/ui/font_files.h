#pragma once
// The TTF fonts the IDE draws with, from Dear ImGui's misc/fonts: Roboto
// Medium for the UI, Cousine for code. Installed into the data folder's
// fonts/; in a build they are found in the source tree's vendored copy.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ps::ui {

inline constexpr const char* kUiFontFile = "Roboto-Medium.ttf";
inline constexpr const char* kCodeFontFile = "Cousine-Regular.ttf";
inline constexpr float kUiFontSize = 15.0f;    // pixels at a scale of 1
inline constexpr float kCodeFontSize = 15.0f;

// The first of dir/fonts/name and dir/third_party/imgui/misc/fonts/name,
// over dataDirs in order, that is a regular file.
std::optional<std::filesystem::path> findFont(const std::string& name,
                                              const std::vector<std::filesystem::path>& dataDirs);

}  // namespace ps::ui
