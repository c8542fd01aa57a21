#include "ui/viewport_quality.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace ps::ui {

bool isSoftwareRenderer(std::string_view glRenderer) {
  std::string lower(glRenderer);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  constexpr std::array<std::string_view, 5> kSoftware = {"llvmpipe", "softpipe", "swiftshader", "software rasterizer",
                                                         "swrast"};
  return std::any_of(kSoftware.begin(), kSoftware.end(),
                     [&](std::string_view name) { return lower.find(name) != std::string::npos; });
}

ViewportQuality initialViewportQuality(cli::ViewportQualityChoice choice, std::string_view glRenderer,
                                       int fullSamples) {
  ViewportQuality q;
  q.fullSamples = fullSamples;
  switch (choice) {
    case cli::ViewportQualityChoice::Full: q.fast = false; break;
    case cli::ViewportQualityChoice::Fast: q.fast = true; break;
    case cli::ViewportQualityChoice::Auto: q.fast = isSoftwareRenderer(glRenderer); break;
  }
  return q;
}

std::string describeViewportQuality(bool fast, int fullSamples) {
  if (fast) return "fast (RGBA8, no multisampling)";
  return fullSamples > 1 ? "full (RGBA16F, " + std::to_string(fullSamples) + "x multisampling)"
                         : "full (RGBA16F, no multisampling)";
}

}  // namespace ps::ui
