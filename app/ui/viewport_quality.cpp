#include "ui/viewport_quality.h"

#include "gl/loader.h"

namespace ps::ui {

ViewportQuality initialViewportQuality(cli::ViewportQualityChoice choice, std::string_view glRenderer,
                                       int fullSamples) {
  ViewportQuality q;
  q.fullSamples = fullSamples;
  switch (choice) {
    case cli::ViewportQualityChoice::Full: q.fast = false; break;
    case cli::ViewportQualityChoice::Fast: q.fast = true; break;
    case cli::ViewportQualityChoice::Auto: q.fast = gl::isSoftwareRenderer(glRenderer); break;
  }
  return q;
}

std::string describeViewportQuality(bool fast, int fullSamples) {
  if (fast) return "fast (RGBA8, no multisampling)";
  return fullSamples > 1 ? "full (RGBA16F, " + std::to_string(fullSamples) + "x multisampling)"
                         : "full (RGBA16F, no multisampling)";
}

}  // namespace ps::ui
