// When the window draws its scene (live/scene_redraw.h): only when an input
// changed, smaller while a slow scene is dragged, full size again after.
#include "live/scene_redraw.h"
#include "ui/status_bar.h"

#include <gtest/gtest.h>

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
