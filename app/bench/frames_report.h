#pragma once
// `bench frames`'s results: the table it prints and the JSON other tools
// read, whose shape issue 15 fixes:
//   {"gl": {"renderer": ..., "version": ...},
//    "scenes": [{"name", "width", "height", "samples", "ours_ms", "floor_ms", "ratio"}],
//    "ide": {"ours_ms", "scene_only_ms", "ratio"}}
// ("ide" is null where the IDE was not drawn), and one key more:
// "ide_viewports", what "ide" was measured on (the window, the Viewport's
// picture and its quality: the renderer's default) and the other quality,
// where that was measured too, each with the same three figures; and
// "objects_one_by_one", what the watchdog's timing of a scene's objects one
// by one costs a frame (null where it was not measured).
#include <optional>
#include <string>
#include <vector>

namespace ps::bench {

struct SceneResult {
  std::string name;
  int width = 0, height = 0, samples = 0;
  int frames = 0;  // timed frames of each renderer
  // Medians by the run's clock, of the wall to glFinish and of the
  // process's CPU time (frame_timer.h).
  double oursMs = 0, floorMs = 0, oursWallMs = 0, floorWallMs = 0, oursCpuMs = 0, floorCpuMs = 0;
  // The largest difference of any channel between the two resolved images:
  // 0 when the floor drew what ours drew.
  double maxDifference = 0;
};

// The whole IDE offscreen against the scene alone (ide_bench/ide_frames.h).
struct IdeResult {
  std::string viewport;  // ui::describeViewportQuality: "fast (RGBA8, no multisampling)"
  int width = 0, height = 0;            // the window
  int sceneWidth = 0, sceneHeight = 0;  // the Viewport's picture
  int frames = 0;                       // timed frames of each
  // Medians of the wall to glFinish, and of the process's CPU time.
  double oursMs = 0, sceneOnlyMs = 0, oursCpuMs = 0, sceneOnlyCpuMs = 0;
  // Where the IDE's time goes. The panels alone: the same IDE's frame when
  // the scene is not redrawn (its picture kept, as after a hover or a
  // keystroke in the editor). Submit: the wall until the frame's last GL call
  // returned, before glFinish (bench::FrameTime::submitMs).
  double panelsOnlyMs = 0, oursSubmitMs = 0, sceneOnlySubmitMs = 0, panelsOnlySubmitMs = 0;
  // By GL_TIME_ELAPSED, on a GPU only (gpuTimes): the GPU's span of each.
  bool gpuTimes = false;
  double oursGpuMs = 0, sceneOnlyGpuMs = 0, panelsOnlyGpuMs = 0;
  // ImGui's draw data in a frame of the panels alone.
  int panelsDrawLists = 0, panelsDrawCommands = 0, panelsVertices = 0, panelsIndices = 0;
};

// A scene of three objects drawn as an untimed frame is, and as a frame the
// watchdog times object by object (the GPU's work finished after each,
// render::FrameInputs::afterObject): what those syncs cost.
struct ObjectsResult {
  std::string name;  // the scene of one object the three are copies of
  int frames = 0;    // timed frames of each
  // Medians by the run's clock and of the wall to glFinish.
  double togetherMs = 0, oneByOneMs = 0, togetherWallMs = 0, oneByOneWallMs = 0;
};

struct FramesRun {
  std::string renderer, version, vendor, platform;
  std::string clock;  // clockName()
  bool gpuClock = false;
  std::vector<double> loadBefore, loadAfter;
  std::vector<SceneResult> scenes;
  std::vector<IdeResult> ide;  // empty: not measured; first: the renderer's default viewport
  std::string ideNote;         // why there is no IDE figure
  std::optional<ObjectsResult> objects;  // not measured with --scene
};

std::string framesTable(const FramesRun& run);
std::string framesJson(const FramesRun& run);

}  // namespace ps::bench
