#include "ui/font_files.h"

#include <fontconfig/fontconfig.h>

#include <memory>
#include <system_error>

namespace ps::ui {

FontRequest uiFontRequest() {
  return {"Roboto", "Medium", {"/usr/share/fonts/truetype/roboto/unhinted/RobotoTTF/Roboto-Medium.ttf"},
          "fonts-roboto-unhinted"};
}

FontRequest codeFontRequest() {
  return {"Cousine", "", {"/usr/share/fonts/truetype/croscore/Cousine-Regular.ttf"}, "fonts-croscore"};
}

std::optional<std::filesystem::path> findPackagedFont(const FontRequest& request) {
  for (const auto& candidate : request.packagePaths) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return std::nullopt;
}

namespace {

struct FcConfigFree {
  void operator()(FcConfig* c) const { FcConfigDestroy(c); }
};
struct FcPatternFree {
  void operator()(FcPattern* p) const { FcPatternDestroy(p); }
};
using ConfigPtr = std::unique_ptr<FcConfig, FcConfigFree>;
using PatternPtr = std::unique_ptr<FcPattern, FcPatternFree>;

std::string patternString(FcPattern* p, const char* object) {
  FcChar8* value = nullptr;
  if (FcPatternGetString(p, object, 0, &value) != FcResultMatch || value == nullptr) return {};
  return reinterpret_cast<const char*>(value);
}

}  // namespace

std::optional<std::filesystem::path> findFontconfigFont(const FontRequest& request) {
  // A configuration of our own, not fontconfig's process-wide default: it is
  // freed here, and nothing else in the process shares its state.
  const ConfigPtr config(FcInitLoadConfigAndFonts());
  if (!config) return std::nullopt;
  const PatternPtr pattern(FcPatternCreate());
  if (!pattern) return std::nullopt;
  FcPatternAddString(pattern.get(), FC_FAMILY, reinterpret_cast<const FcChar8*>(request.family.c_str()));
  if (!request.style.empty())
    FcPatternAddString(pattern.get(), FC_STYLE, reinterpret_cast<const FcChar8*>(request.style.c_str()));
  FcConfigSubstitute(config.get(), pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  const PatternPtr match(FcFontMatch(config.get(), pattern.get(), &result));
  if (!match || result != FcResultMatch) return std::nullopt;
  if (patternString(match.get(), FC_FAMILY) != request.family) return std::nullopt;
  if (!request.style.empty() && patternString(match.get(), FC_STYLE) != request.style) return std::nullopt;
  const std::string file = patternString(match.get(), FC_FILE);
  std::error_code ec;
  if (file.empty() || !std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  return std::filesystem::path(file);
}

std::optional<std::filesystem::path> findFont(const FontRequest& request) {
  if (auto packaged = findPackagedFont(request)) return packaged;
  return findFontconfigFont(request);
}

std::string missingFontMessage(const FontRequest& request) {
  const std::string name = request.family + (request.style.empty() ? "" : " " + request.style);
  return "font " + name + " not found (install Debian's " + request.package +
         ", or the font for fontconfig); using ImGui's built-in font, which looks coarse when scaled";
}

}  // namespace ps::ui
