#pragma once
// The TTF fonts the IDE draws with come from Debian's font packages, which
// setup.sh installs: Roboto Medium for the UI (fonts-roboto-unhinted) and
// Cousine for code (fonts-croscore). None is kept in the repository.
//
// A font is looked for where its package installs it, then through
// fontconfig by family and style (another distribution, or a font the user
// installed by hand). fontconfig always answers with its nearest match, so
// an answer of another family counts as not found: the caller then falls
// back to ImGui's built-in font and says so, rather than drawing the UI in
// whatever sans fontconfig liked best.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ps::ui {

struct FontRequest {
  std::string family;  // as fontconfig names it: "Roboto"
  std::string style;   // "Medium"; empty: the family's regular face
  // Where Debian's package puts the file, tried first.
  std::vector<std::filesystem::path> packagePaths;
  // The package that ships it, for the message when it is missing.
  std::string package;
};

FontRequest uiFontRequest();
FontRequest codeFontRequest();

inline constexpr float kUiFontSize = 15.0f;  // pixels at a scale of 1
inline constexpr float kCodeFontSize = 15.0f;

// The first of the request's package paths that is a regular file.
std::optional<std::filesystem::path> findPackagedFont(const FontRequest& request);

// The file fontconfig gives for the request's family and style, if it is of
// that family (and style, when one is asked for).
std::optional<std::filesystem::path> findFontconfigFont(const FontRequest& request);

// The package's file, else fontconfig's.
std::optional<std::filesystem::path> findFont(const FontRequest& request);

// What the Log says when findFont found nothing: the font, the package that
// brings it, and what is drawn instead.
std::string missingFontMessage(const FontRequest& request);

}  // namespace ps::ui
