#pragma once
// `bench frames`'s results: the table it prints and the JSON other tools
// read, whose shape issue 15 fixes:
//   {"gl": {"renderer": ..., "version": ...},
//    "scenes": [{"name", "width", "height", "samples", "ours_ms", "floor_ms", "ratio"}],
//    "ide": {"ours_ms", "scene_only_ms", "ratio"}}
// ("ide" is null where the IDE was not drawn).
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

struct IdeResult {
  double oursMs = 0, sceneOnlyMs = 0;
};

struct FramesRun {
  std::string renderer, version, vendor, platform;
  std::string clock;  // clockName()
  bool gpuClock = false;
  std::vector<double> loadBefore, loadAfter;
  std::vector<SceneResult> scenes;
  std::optional<IdeResult> ide;
  std::string ideNote;  // why there is no IDE figure
};

std::string framesTable(const FramesRun& run);
std::string framesJson(const FramesRun& run);

}  // namespace ps::bench
