// When the window draws its scene (live/scene_redraw.h): only when an input
// changed, smaller while a slow scene is dragged, full size again after.
#include "live/scene_redraw.h"
#include "ui/status_bar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

using ps::live::previewDivisor;
using ps::live::SceneInputs;
using ps::live::SceneRedraw;

namespace {

SceneInputs base() {
  SceneInputs in;
  in.width = 800;
  in.height = 600;
  in.samples = 4;
  return in;
}

// A redraw state that has drawn `in` at full size.
SceneRedraw drawnOnce(const SceneInputs& in) {
  SceneRedraw r;
  r.drawn(in, 1);
  return r;
}

TEST(SceneRedraw, TheFirstFrameDraws) {
  SceneRedraw r;
  EXPECT_TRUE(r.plan(base(), false).draw);
  EXPECT_EQ(r.plan(base(), false).divisor, 1);
}

TEST(SceneRedraw, NothingChangedDrawsNothing) {
  const SceneRedraw r = drawnOnce(base());
  EXPECT_FALSE(r.plan(base(), false).draw);
  EXPECT_FALSE(r.plan(base(), true).draw);  // a drag that moved nothing
}

TEST(SceneRedraw, EachInputWhenChangedAsksForARedraw) {
  const std::vector<std::pair<std::string, std::function<void(SceneInputs&)>>> changes = {
      {"camera yaw", [](SceneInputs& in) { in.camera.yaw += 0.1f; }},
      {"camera pitch", [](SceneInputs& in) { in.camera.pitch += 0.1f; }},
      {"camera distance", [](SceneInputs& in) { in.camera.distance *= 1.1f; }},
      {"camera target", [](SceneInputs& in) { in.camera.target.x += 0.1f; }},
      {"mesh", [](SceneInputs& in) { in.mesh = ps::MeshKind::Teapot; }},
      {"uniform values", [](SceneInputs& in) { ++in.uniformsRevision; }},
      {"program rebuilt or dropped", [](SceneInputs& in) { ++in.programRevision; }},
      {"textures reloaded", [](SceneInputs& in) { ++in.texturesRevision; }},
      {"OBJ mesh reloaded", [](SceneInputs& in) { ++in.meshRevision; }},
      {"viewport width", [](SceneInputs& in) { in.width += 1; }},
      {"viewport height", [](SceneInputs& in) { in.height -= 1; }},
      {"MSAA samples", [](SceneInputs& in) { in.samples = 8; }},
      {"shader mouse", [](SceneInputs& in) { in.mouse.x = 12.0f; }},
      {"time (scrubbed)", [](SceneInputs& in) { in.time = 1.5f; }},
      {"time starts playing", [](SceneInputs& in) { in.animated = true; }},
  };
  for (const auto& [what, change] : changes) {
    const SceneRedraw r = drawnOnce(base());
    SceneInputs now = base();
    change(now);
    EXPECT_TRUE(r.plan(now, false).draw) << what;
    EXPECT_TRUE(r.plan(now, true).draw) << what << ", while dragging";
  }
}

TEST(SceneRedraw, AnAnimatedSceneDrawsEveryFrame) {
  SceneInputs in = base();
  in.animated = true;
  SceneRedraw r = drawnOnce(in);
  EXPECT_TRUE(r.plan(in, false).draw);
  r.drawn(in, 1);
  EXPECT_TRUE(r.plan(in, false).draw);
}

TEST(SceneRedraw, AFastSceneIsDraggedAtFullSize) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(12.0);
  SceneInputs moved = base();
  moved.camera.yaw = 1.0f;
  EXPECT_EQ(r.plan(moved, true).divisor, 1);
}

TEST(SceneRedraw, ASlowSceneIsDraggedSmallerAndRefinedWhenTheDragEnds) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(300.0);
  SceneInputs moved = base();
  moved.camera.yaw = 1.0f;
  const auto during = r.plan(moved, true);
  EXPECT_TRUE(during.draw);
  EXPECT_EQ(during.divisor, 4);  // 300 ms / 16 is under 30 ms, 300 / 4 is not
  r.drawn(moved, during.divisor);
  EXPECT_EQ(r.shownDivisor(), 4);
  EXPECT_FALSE(r.plan(moved, true).draw) << "the drag paused: the preview stays";
  const auto after = r.plan(moved, false);
  EXPECT_TRUE(after.draw) << "the drag ended with nothing else changed: refine";
  EXPECT_EQ(after.divisor, 1);
  r.drawn(moved, after.divisor);
  EXPECT_EQ(r.shownDivisor(), 1);
  EXPECT_FALSE(r.plan(moved, false).draw);
}

TEST(SceneRedraw, WithoutAMeasurementADragDrawsFullSize) {
  const SceneRedraw r = drawnOnce(base());
  SceneInputs moved = base();
  moved.camera.yaw = 1.0f;
  EXPECT_EQ(r.plan(moved, true).divisor, 1);
}

TEST(SceneRedraw, CountsTheFramesItDrew) {
  SceneRedraw r;
  r.drawn(base(), 1);
  r.drawn(base(), 2);
  EXPECT_EQ(r.framesDrawn(), 2u);
}

TEST(SceneRedraw, AStillFrameIsAlwaysTimedAnAnimatedOneNowAndThen) {
  SceneRedraw r;
  EXPECT_TRUE(r.shouldTimeFullFrame(base()));
  SceneInputs animated = base();
  animated.animated = true;
  EXPECT_TRUE(r.shouldTimeFullFrame(animated)) << "no measurement yet";
  r.fullFrameTook(50.0);
  r.drawn(animated, 1);
  EXPECT_FALSE(r.shouldTimeFullFrame(animated));
  EXPECT_TRUE(r.shouldTimeFullFrame(base()));
  for (int i = 1; i < SceneRedraw::kTimeEveryAnimated; ++i) r.drawn(animated, 1);
  EXPECT_TRUE(r.shouldTimeFullFrame(animated));
}

// A very slow scene's new picture comes in bands, one a UI frame, and goes
// on screen (last_, shownDivisor) only with the last.
TEST(SceneRedraw, AVerySlowSceneIsDrawnInBandsAndShownWithTheLast) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(120.0);  // 120 / 40 ms: three bands
  SceneInputs saved = base();
  ++saved.programRevision;
  for (int band = 0; band < 3; ++band) {
    const auto plan = r.plan(saved, false);
    ASSERT_TRUE(plan.draw) << band;
    EXPECT_EQ(plan.divisor, 1);
    EXPECT_EQ(plan.band, band);
    EXPECT_EQ(plan.bands, 3);
    r.drawn(saved, plan);
    EXPECT_EQ(r.midway(), band < 2) << band;
  }
  EXPECT_FALSE(r.plan(saved, false).draw) << "the picture is on screen";
  EXPECT_EQ(r.framesDrawn(), 4u);
}

// Bands started again at every change would never show a picture while the
// inputs keep changing (images streaming in): the next picture is whole.
TEST(SceneRedraw, AChangeMidwayDrawsTheNextPictureWhole) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(120.0);
  SceneInputs first = base();
  ++first.uniformsRevision;
  r.drawn(first, r.plan(first, false));
  ASSERT_TRUE(r.midway());
  SceneInputs second = first;
  ++second.uniformsRevision;
  const auto plan = r.plan(second, false);
  EXPECT_TRUE(plan.draw);
  EXPECT_EQ(plan.band, 0);
  EXPECT_EQ(plan.bands, 1);
  r.drawn(second, plan);
  EXPECT_FALSE(r.midway());
  EXPECT_FALSE(r.plan(second, false).draw) << "the second picture is on screen";
  SceneInputs third = second;
  ++third.uniformsRevision;
  EXPECT_EQ(r.plan(third, false).bands, 3) << "after a quiet picture, bands again";
}

TEST(SceneRedraw, GoingBackToThePictureOnScreenDropsTheBands) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(120.0);
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  r.drawn(changed, r.plan(changed, false));
  EXPECT_FALSE(r.plan(base(), false).draw) << "what is on screen is what is wanted again";
}

TEST(SceneRedraw, AFasterOrAnimatedSceneIsDrawnWhole) {
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  for (const double ms : {15.0, 60.0, SceneRedraw::kBandAboveMs}) {
    SceneRedraw r = drawnOnce(base());
    r.fullFrameTook(ms);
    EXPECT_EQ(r.plan(changed, false).bands, 1) << ms << " ms";
  }
  SceneInputs animated = base();
  animated.animated = true;
  SceneRedraw slow = drawnOnce(animated);
  slow.fullFrameTook(300.0);
  EXPECT_EQ(slow.plan(animated, false).bands, 1) << "every frame of an animation is a new picture";

  SceneInputs counting = base();
  counting.countsFrames = true;
  SceneRedraw paused = drawnOnce(counting);
  paused.fullFrameTook(300.0);
  ++counting.uniformsRevision;
  EXPECT_EQ(paused.plan(counting, false).bands, 1) << "each band would see another `frame`";
}

TEST(SceneRedraw, TheSessionsFirstFrameStartsNoBands) {
  SceneRedraw r;
  r.fullFrameTook(300.0);  // timed before drawn(), as SceneView does: the start's compile is in it
  r.drawn(base(), 1);
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  EXPECT_EQ(r.plan(changed, false).bands, 1);
  r.fullFrameTook(300.0);
  r.drawn(changed, 1);
  ++changed.uniformsRevision;
  EXPECT_EQ(r.plan(changed, false).bands, 8) << "a later frame's 300 ms is the scene's";
}

TEST(SceneRedraw, AVerySlowSceneHasAtMostKMaxBands) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(1000.0);
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  EXPECT_EQ(r.plan(changed, false).bands, SceneRedraw::kMaxBands);
}

// Each band draws the whole mesh: bands that cost over twice the whole
// frame are turned off for that mesh, and the next picture is drawn whole.
TEST(SceneRedraw, BandsThatDoNotPayAreTurnedOffForThatMesh) {
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  SceneRedraw paid = drawnOnce(base());
  paid.fullFrameTook(120.0);
  paid.bandsTook(changed, 150.0);  // 30 ms more than whole: they pay
  EXPECT_EQ(paid.plan(changed, false).bands, 4) << "planned from the 150 ms the bands took";

  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(120.0);
  r.bandsTook(changed, 300.0);
  SceneInputs again = changed;
  ++again.uniformsRevision;
  EXPECT_EQ(r.plan(again, false).bands, 1);
  SceneInputs teapot = again;
  teapot.mesh = ps::MeshKind::Teapot;
  EXPECT_EQ(r.plan(teapot, false).bands, SceneRedraw::kMaxBands) << "another mesh: 300 ms in bands again";
}

TEST(SceneRedraw, ADragMidwayShowsAPreviewAndThenBandsTheFullPicture) {
  SceneRedraw r = drawnOnce(base());
  r.fullFrameTook(300.0);
  SceneInputs changed = base();
  ++changed.uniformsRevision;
  r.drawn(changed, r.plan(changed, false));
  SceneInputs moved = changed;
  moved.camera.yaw = 1.0f;
  const auto during = r.plan(moved, true);
  EXPECT_EQ(during.divisor, 4);
  EXPECT_EQ(during.bands, 1);
  r.drawn(moved, during);
  EXPECT_FALSE(r.midway()) << "the preview is what is on screen now";
  const auto after = r.plan(moved, false);
  EXPECT_TRUE(after.draw);
  EXPECT_EQ(after.divisor, 1);
  EXPECT_EQ(after.band, 0);
  EXPECT_EQ(after.bands, 8);
}

TEST(BalancedBandEdges, WithoutALastPictureTheRowsAreShared) {
  EXPECT_EQ(ps::live::balancedBandEdges({}, 4, 100), (std::vector<int>{0, 25, 50, 75, 100}));
  EXPECT_EQ(ps::live::balancedBandEdges({{0.0, 0.5, 1.0}, {0.0, 0.0}}, 2, 10), (std::vector<int>{0, 5, 10}))
      << "a last picture that cost nothing says nothing";
  EXPECT_EQ(ps::live::balancedBandEdges({{0.0, 1.0}, {5.0, 5.0}}, 2, 10), (std::vector<int>{0, 5, 10}))
      << "edges and costs that do not match are ignored";
}

// The mesh fills the middle of the picture: that is where the time went,
// and where the bands get thin.
TEST(BalancedBandEdges, ThinBandsWhereTheCostWas) {
  const ps::live::BandCosts last{{0.0, 0.25, 0.5, 0.75, 1.0}, {2.0, 150.0, 150.0, 2.0}};
  const std::vector<int> edges = ps::live::balancedBandEdges(last, 4, 400);
  ASSERT_EQ(edges.size(), 5u);
  EXPECT_EQ(edges.front(), 0);
  EXPECT_EQ(edges.back(), 400);
  for (std::size_t k = 1; k < edges.size(); ++k) EXPECT_LT(edges[k - 1], edges[k]);
  // The cost by the same model: density per old band plus a tenth of the mean.
  const auto cost = [&](double from, double to) {
    double c = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      const double lo = std::max(from, last.edges[i]), hi = std::min(to, last.edges[i + 1]);
      if (hi > lo) c += (hi - lo) * (last.ms[i] / 0.25 + 0.1 * 304.0);
    }
    return c;
  };
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    EXPECT_NEAR(cost(edges[k] / 400.0, edges[k + 1] / 400.0), cost(0.0, 1.0) / 4, cost(0.0, 1.0) * 0.01) << k;
  EXPECT_LT(edges[2] - edges[1], edges[1] - edges[0]) << "a middle band is thinner than an outer one";
}

TEST(BalancedBandEdges, EveryBandKeepsARow) {
  const ps::live::BandCosts last{{0.0, 0.5, 1.0}, {0.0, 1000.0}};
  const std::vector<int> edges = ps::live::balancedBandEdges(last, 8, 8);
  EXPECT_EQ(edges, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
}

TEST(PreviewDivisor, FitsTheBudgetByPixelCount) {
  EXPECT_EQ(previewDivisor(10.0), 1);
  EXPECT_EQ(previewDivisor(30.0), 1);
  EXPECT_EQ(previewDivisor(60.0), 2);
  EXPECT_EQ(previewDivisor(120.0), 2);
  EXPECT_EQ(previewDivisor(121.0), 4);
  EXPECT_EQ(previewDivisor(480.0), 4);
  EXPECT_EQ(previewDivisor(481.0), 8);
  EXPECT_EQ(previewDivisor(100000.0), 8) << "no smaller than an eighth of each side";
}

TEST(PreviewNote, SaysWhenAPreviewShows) {
  EXPECT_EQ(ps::ui::previewNote(1), "");
  EXPECT_EQ(ps::ui::previewNote(2), "preview at 1/2 resolution while dragging");
  EXPECT_EQ(ps::ui::previewNote(8), "preview at 1/8 resolution while dragging");
}

}  // namespace
