#include "ui/scene_view.h"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "render/window_frame.h"

namespace ps::ui {

live::ScenePlan SceneView::plan(const live::SceneInputs& inputs, bool dragging) const {
  if (policy_ == RedrawPolicy::Always) return {true, 1};
  return redraw_.plan(inputs, dragging);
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
                     const live::SceneInputs& inputs, const live::ScenePlan& plan) {
  const int divisor = std::max(1, plan.divisor);
  const bool preview = divisor > 1;
  auto& target = preview ? preview_ : full_;
  const int width = std::max(1, inputs.width / divisor), height = std::max(1, inputs.height / divisor);
  const auto colour = inputs.floatColour ? render::TargetColour::Float16 : render::TargetColour::Unorm8;
  if (!ensureTarget(target, width, height, preview ? 0 : inputs.samples, colour)) return false;
  render::FrameInputs frame = in;
  // The contract's mouse is in target pixels: a smaller target, smaller numbers.
  if (preview) frame.mouse = in.mouse / float(divisor);
  // Finishing the GPU's work is the one honest timer on a software renderer
  // (a timer query there measures submission). Always-redraw keeps the old
  // loop exactly, finish included: none.
  const bool timed = !preview && policy_ == RedrawPolicy::OnChange && redraw_.shouldTimeFullFrame(inputs);
  const auto start = std::chrono::steady_clock::now();
  render::drawFrame(frame, *target, userUniforms);
  timedJustNow_.reset();
  if (timed) {
    render::finishGpuWork();
    timedJustNow_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    redraw_.fullFrameTook(*timedJustNow_);
  }
  redraw_.drawn(inputs, divisor);
  showingPreview_ = preview;
  return true;
}

unsigned SceneView::textureId() const {
  const auto& shown = showingPreview_ ? preview_ : full_;
  return shown ? shown->colorTexture().id() : 0;
}

}  // namespace ps::ui
