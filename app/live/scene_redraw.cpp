#include "live/scene_redraw.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cmath>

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
  if (!last_ && !banding_) return {true, 1, 0, bandsFor(now)};
  const bool changed = now.animated || !last_ || !(now == *last_);
  if (dragging) {
    if (!changed) return {false, shownDivisor_};
    return {true, lastFullMs_ ? previewDivisor(*lastFullMs_) : 1};
  }
  // The picture being drawn in bands is still the one wanted: go on with it.
  if (banding_ && now == *banding_) return nextBand_;
  // The drag has ended: a preview on screen is refined even if nothing else changed.
  if (!changed && shownDivisor_ == 1) return {false, 1};
  // Another picture is wanted before the bands were done: it is drawn whole,
  // or a scene whose inputs change every few frames (images streaming in,
  // keys held) would start bands again and again and never show a picture.
  return {true, 1, 0, banding_ ? 1 : bandsFor(now)};
}

int SceneRedraw::bandsFor(const SceneInputs& now) const {
  if (now.animated || now.countsFrames || !lastFullMs_ || !bandsTrusted_ || *lastFullMs_ <= kBandAboveMs) return 1;
  if (bandsRefused_ == std::pair{now.mesh, now.meshRevision}) return 1;
  return std::min(kMaxBands, int(std::ceil(*lastFullMs_ / kBandBudgetMs)));
}

void SceneRedraw::drawn(const SceneInputs& now, const ScenePlan& plan) {
  ++framesDrawn_;
  if (plan.divisor == 1 && plan.band + 1 < plan.bands) {
    banding_ = now;
    nextBand_ = {true, 1, plan.band + 1, plan.bands};
    return;
  }
  banding_.reset();
  last_ = now;
  shownDivisor_ = plan.divisor;
  if (plan.divisor == 1) ++fullFramesSinceTimed_;
}

bool SceneRedraw::shouldTimeFullFrame(const SceneInputs& now) const {
  return !now.animated || !lastFullMs_ || fullFramesSinceTimed_ >= kTimeEveryAnimated;
}

void SceneRedraw::fullFrameTook(double ms) {
  lastFullMs_ = ms;
  bandsTrusted_ = framesDrawn_ > 0;  // timed before drawn() counts it
  fullFramesSinceTimed_ = 0;
}

void SceneRedraw::bandsTook(const SceneInputs& now, double ms) {
  fullFramesSinceTimed_ = 0;
  // What the plan was made from: the last full frame's time. The bands are
  // the new one: a heavier program since shows up here, and so does a
  // fixed cost that grew with the bands.
  if (lastFullMs_ && ms > kBandsAtMost * *lastFullMs_) bandsRefused_ = std::pair{now.mesh, now.meshRevision};
  lastFullMs_ = ms;
  bandsTrusted_ = true;
}

std::vector<int> balancedBandEdges(const BandCosts& last, int bands, int height) {
  assert(bands >= 1 && bands <= height);
  std::vector<int> edges(std::size_t(bands) + 1);
  for (int k = 0; k <= bands; ++k) edges[std::size_t(k)] = int(std::int64_t(k) * height / bands);
  const std::size_t n = last.ms.size();
  double total = 0.0;
  for (double ms : last.ms) total += std::max(ms, 0.0);
  if (n == 0 || last.edges.size() != n + 1 || !(total > 0.0)) return edges;
  // The cost per unit of height in each old band, with a tenth of the
  // mean added everywhere, so that a band of background is not made
  // endlessly tall by costing nothing last time.
  std::vector<double> density(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double span = last.edges[i + 1] - last.edges[i];
    if (!(span > 0.0)) return edges;
    density[i] = std::max(last.ms[i], 0.0) / span + 0.1 * total;
  }
  double all = 0.0;
  for (std::size_t i = 0; i < n; ++i) all += density[i] * (last.edges[i + 1] - last.edges[i]);
  // Walk the cumulative cost and cut where each band's share is reached.
  std::size_t i = 0;
  double below = 0.0;  // the cost under last.edges[i]
  for (int k = 1; k < bands; ++k) {
    const double want = all * k / bands;
    while (i + 1 < n && below + density[i] * (last.edges[i + 1] - last.edges[i]) < want) {
      below += density[i] * (last.edges[i + 1] - last.edges[i]);
      ++i;
    }
    const double at = last.edges[i] + (want - below) / density[i];
    edges[std::size_t(k)] = int(std::lround(std::clamp(at, 0.0, 1.0) * height));
  }
  // At least one row each, in order, the ends fixed.
  for (int k = 1; k < bands; ++k)
    edges[std::size_t(k)] = std::clamp(edges[std::size_t(k)], edges[std::size_t(k) - 1] + 1, height - (bands - k));
  return edges;
}

int previewDivisor(double fullMs, double budgetMs) {
  int divisor = 1;
  while (divisor < SceneRedraw::kMaxDivisor && fullMs / double(divisor * divisor) > budgetMs) divisor *= 2;
  return divisor;
}

}  // namespace ps::live
