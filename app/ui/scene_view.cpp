#include "ui/scene_view.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <numeric>
#include <utility>

#include "render/window_frame.h"

namespace ps::ui {

live::ScenePlan SceneView::plan(const live::SceneInputs& inputs, bool dragging) const {
  if (policy_ == RedrawPolicy::Always) return {true, 1};
  live::ScenePlan plan = redraw_.plan(inputs, dragging);
  if (policy_ == RedrawPolicy::Whole) plan.band = 0, plan.bands = 1;
  return plan;
}

bool SceneView::ensureTarget(std::optional<render::RenderTarget>& target, int width, int height, int samples,
                             render::TargetColour colour) {
  const int wanted = samples > 1 ? samples : 0;
  if (target && target->width() == width && target->height() == height && target->samples() == wanted &&
      target->colour() == colour)
    return true;
  auto created = render::RenderTarget::create(width, height, samples, colour);
  if (!created) {
    std::cerr << "ProgrammableShading: " << created.error() << "\n";
    return false;
  }
  target = std::move(*created);
  return true;
}

bool SceneView::draw(const render::FrameInputs& in, const render::UniformHook& userUniforms,
                     const live::SceneInputs& inputs, const live::ScenePlan& asked) {
  const int divisor = std::max(1, asked.divisor);
  const bool preview = divisor > 1;
  const int width = std::max(1, inputs.width / divisor), height = std::max(1, inputs.height / divisor);
  live::ScenePlan plan = asked;
  if (preview || plan.bands > height) plan.band = 0, plan.bands = 1;  // a band is at least a row
  const bool banded = plan.bands > 1;
  auto& target = preview ? preview_ : banded ? banded_ : full_;
  const auto colour = inputs.floatColour ? render::TargetColour::Float16 : render::TargetColour::Unorm8;
  if (!ensureTarget(target, width, height, preview ? 0 : inputs.samples, colour)) return false;
  render::FrameInputs frame = in;
  // The contract's mouse is in target pixels: a smaller target, smaller numbers.
  if (preview) frame.mouse = in.mouse / float(divisor);
  // Finishing the GPU's work is the one honest timer on a software renderer
  // (a timer query there measures submission). Always-redraw keeps the old
  // loop exactly, finish included: none. Every band is timed: their sum is
  // the frame's time.
  const bool timed = !preview && policy_ != RedrawPolicy::Always && redraw_.shouldTimeFullFrame(inputs);
  const auto start = std::chrono::steady_clock::now();
  objectsJustNow_.clear();
  auto lastObject = start;
  if (timed && !frame.more.empty()) {
    frame.afterObject = [this, &lastObject](std::size_t) {
      render::finishGpuWork();
      const auto now = std::chrono::steady_clock::now();
      objectsJustNow_.push_back(std::chrono::duration<double, std::milli>(now - lastObject).count());
      lastObject = now;
    };
  }
  if (banded) {
    // The bands' edges are set at the first, by where the last banded
    // picture's time went, and kept for the rest.
    if (plan.band == 0) {
      edges_ = live::balancedBandEdges(lastBands_, plan.bands, height);
      bandCosts_ = {};
    }
    const auto b = std::size_t(plan.band);
    render::drawFrameRows(frame, *target, userUniforms, {edges_[b], edges_[b + 1]});
  } else {
    render::drawFrame(frame, *target, userUniforms);
  }
  timedJustNow_.reset();
  const bool whole = !banded || plan.band + 1 == plan.bands;
  if (timed) {
    render::finishGpuWork();
    timedJustNow_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!banded) {
      redraw_.fullFrameTook(*timedJustNow_);
    } else {
      bandCosts_.ms.push_back(*timedJustNow_);
      if (whole) {
        redraw_.bandsTook(inputs, std::accumulate(bandCosts_.ms.begin(), bandCosts_.ms.end(), 0.0));
        for (const int e : edges_) bandCosts_.edges.push_back(double(e) / height);
        lastBands_ = std::move(bandCosts_);
      }
    }
  }
  redraw_.drawn(inputs, plan);
  if (banded && whole) std::swap(full_, banded_);  // the finished picture goes on screen
  if (whole) showingPreview_ = preview;
  return true;
}

unsigned SceneView::textureId() const {
  const auto& shown = showingPreview_ ? preview_ : full_;
  return shown ? shown->colorTexture().id() : 0;
}

}  // namespace ps::ui
