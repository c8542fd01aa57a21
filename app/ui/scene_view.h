#pragma once
// The window's scene image: drawn again only when live::SceneRedraw says so
// (live/scene_redraw.h), into a full-size target or, while a slow scene is
// dragged, a smaller preview target that the Viewport scales up. A slow
// scene's new picture is drawn band by band into a second full-size target
// while the first stays on screen, and the two change places when the last
// band is in. The export and screenshot paths render their own frames and
// never read these.
#include <cstdint>
#include <optional>
#include <vector>

#include "live/scene_redraw.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace ps::ui {

enum class RedrawPolicy {
  OnChange,  // the default: only when an input of the scene changed, a slow picture in bands
  Always,    // every UI frame, full size, as before; for measuring the difference
  Whole,     // as OnChange, each picture in one frame (no bands), as before; for measuring them
};

class SceneView {
 public:
  explicit SceneView(RedrawPolicy policy = RedrawPolicy::OnChange) : policy_(policy) {}

  // What this frame should do, given the scene's inputs now.
  live::ScenePlan plan(const live::SceneInputs& inputs, bool dragging) const;
  // Draws as planned (plan.draw must be true); in.frame and in.mouse are
  // for the full size, and scaled here for a preview. Returns false, with
  // the reason on stderr, when a target cannot be made.
  bool draw(const render::FrameInputs& in, const render::UniformHook& userUniforms, const live::SceneInputs& inputs,
            const live::ScenePlan& plan);

  // The texture of the last image drawn (0 before any).
  unsigned textureId() const;
  // 1 when the image on screen is full size; else the preview's divisor.
  int shownDivisor() const { return redraw_.shownDivisor(); }
  std::uint64_t framesDrawn() const { return redraw_.framesDrawn(); }
  std::optional<double> lastFullMs() const { return redraw_.lastFullMs(); }
  // The full frame's time when the latest draw() was timed (it finished
  // the GPU's work), nullopt otherwise: what the watchdog judges.
  std::optional<double> timedJustNow() const { return timedJustNow_; }
  // With timedJustNow, for a scene of several objects: each object's share
  // of that time, in draw order (the GPU's work finished after each), so the
  // watchdog can tell which one is slow. Empty otherwise.
  const std::vector<double>& objectsJustNow() const { return objectsJustNow_; }
  // A picture is being drawn in bands: the frame loop keeps frames coming
  // until it is on screen.
  bool midway() const { return redraw_.midway(); }

 private:
  bool ensureTarget(std::optional<render::RenderTarget>& target, int width, int height, int samples,
                    render::TargetColour colour);

  RedrawPolicy policy_;
  live::SceneRedraw redraw_;
  std::optional<double> timedJustNow_;
  std::vector<double> objectsJustNow_;
  std::optional<render::RenderTarget> full_;
  std::optional<render::RenderTarget> preview_;
  std::optional<render::RenderTarget> banded_;  // the picture being drawn in bands
  std::vector<int> edges_;                      // its bands' edges, rows from the bottom
  live::BandCosts bandCosts_;                   // what its bands cost so far
  live::BandCosts lastBands_;                   // the last banded picture's, for the next one's edges
  bool showingPreview_ = false;
};

}  // namespace ps::ui
