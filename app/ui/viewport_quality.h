#pragma once
// What the Viewport draws into: full (the export's multisampling, RGBA16F)
// or fast (RGBA8, no multisampling).
//
// Why a choice, and why it depends on the renderer: on a software renderer
// the format is what a frame costs. On llvmpipe the same draw in RGBA16F
// with 4x MSAA takes 2 to 6 times as long as without (bench/README.md), and
// a viewport that takes a second a frame is not live. A GPU pays little for
// either, so it starts full. Exports and screenshots draw full whatever the
// Viewport shows: the picture a file holds does not depend on this choice.
#include <string>
#include <string_view>

#include "cli/options.h"

namespace ps::ui {

struct ViewportQuality {
  bool fast = false;
  int fullSamples = 4;  // --samples: what full (and every export) uses

  int samples() const { return fast ? 0 : fullSamples; }
  bool floatColour() const { return !fast; }
};

// Auto is fast on a software renderer (gl::isSoftwareRenderer), full on a GPU.
ViewportQuality initialViewportQuality(cli::ViewportQualityChoice choice, std::string_view glRenderer,
                                       int fullSamples);

// "fast (RGBA8, no multisampling)", "full (RGBA16F, 4x multisampling)".
std::string describeViewportQuality(bool fast, int fullSamples);

}  // namespace ps::ui
