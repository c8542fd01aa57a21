#include "live/scene_redraw.h"

namespace ps::live {

bool operator==(const SceneInputs& a, const SceneInputs& b) {
  const CameraPose &p = a.camera, &q = b.camera;
  const bool samePose = p.target == q.target && p.distance == q.distance && p.yaw == q.yaw && p.pitch == q.pitch;
  return samePose && a.mesh == b.mesh && a.uniformsRevision == b.uniformsRevision &&
         a.programRevision == b.programRevision && a.texturesRevision == b.texturesRevision &&
         a.meshRevision == b.meshRevision && a.width == b.width &&
         a.height == b.height && a.samples == b.samples && a.floatColour == b.floatColour && a.mouse == b.mouse && a.time == b.time &&
         a.animated == b.animated;
}

ScenePlan SceneRedraw::plan(const SceneInputs& now, bool dragging) const {
  if (!last_) return {true, 1};
  const bool changed = now.animated || !(now == *last_);
  if (dragging) {
    if (!changed) return {false, shownDivisor_};
    return {true, lastFullMs_ ? previewDivisor(*lastFullMs_) : 1};
  }
  // The drag has ended: a preview on screen is refined even if nothing else changed.
  return {changed || shownDivisor_ != 1, 1};
}

void SceneRedraw::drawn(const SceneInputs& now, int divisor) {
  last_ = now;
  shownDivisor_ = divisor;
  ++framesDrawn_;
  if (divisor == 1) ++fullFramesSinceTimed_;
}

bool SceneRedraw::shouldTimeFullFrame(const SceneInputs& now) const {
  return !now.animated || !lastFullMs_ || fullFramesSinceTimed_ >= kTimeEveryAnimated;
}

void SceneRedraw::fullFrameTook(double ms) {
  lastFullMs_ = ms;
  fullFramesSinceTimed_ = 0;
}

int previewDivisor(double fullMs, double budgetMs) {
  int divisor = 1;
  while (divisor < SceneRedraw::kMaxDivisor && fullMs / double(divisor * divisor) > budgetMs) divisor *= 2;
  return divisor;
}

}  // namespace ps::live
