#include "bench/frames_report.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

namespace ps::bench {

namespace {

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string loads(const std::vector<double>& l) {
  std::string s;
  for (double v : l) s += (s.empty() ? "" : " ") + fixed(v, 2);
  return s.empty() ? "unknown" : s;
}

}  // namespace

std::string framesTable(const FramesRun& run) {
  std::ostringstream out;
  out << "GL: " << run.renderer << " (" << run.version << ", " << run.vendor << ", " << run.platform << ")\n"
      << "clock: " << run.clock << "; load average " << loads(run.loadBefore) << " before, " << loads(run.loadAfter)
      << " after\n\n";
  out << "| scene | frames | ours ms | floor ms | ratio |";
  if (run.gpuClock) out << " ours wall ms | floor wall ms | wall ratio |";
  out << " ours CPU ms | floor CPU ms | CPU ratio | max difference |\n| --- | ---: | ---: | ---: | ---: |";
  if (run.gpuClock) out << " ---: | ---: | ---: |";
  out << " ---: | ---: | ---: | ---: |\n";
  for (const SceneResult& s : run.scenes) {
    out << "| " << s.name << " | " << s.frames << " | " << fixed(s.oursMs, 3) << " | " << fixed(s.floorMs, 3) << " | "
        << fixed(s.oursMs / s.floorMs, 3) << " |";
    if (run.gpuClock)
      out << " " << fixed(s.oursWallMs, 3) << " | " << fixed(s.floorWallMs, 3) << " | "
          << fixed(s.oursWallMs / s.floorWallMs, 3) << " |";
    out << " " << fixed(s.oursCpuMs, 3) << " | " << fixed(s.floorCpuMs, 3) << " | "
        << fixed(s.oursCpuMs / s.floorCpuMs, 3) << " | " << fixed(s.maxDifference, 4) << " |\n";
  }
  if (const auto& o = run.objects)
    out << "\nThree objects of " << o->name << ", the watchdog's timing one by one against none (" << o->frames
        << " frames each): " << fixed(o->oneByOneMs, 3) << " against " << fixed(o->togetherMs, 3) << " ms, ratio "
        << fixed(o->oneByOneMs / o->togetherMs, 3) << " (wall " << fixed(o->oneByOneWallMs, 3) << " against "
        << fixed(o->togetherWallMs, 3) << " ms, ratio " << fixed(o->oneByOneWallMs / o->togetherWallMs, 3) << ")\n";
  if (run.ide.empty()) {
    out << "\nIDE overhead: not measured (" << run.ideNote << ")\n";
    return out.str();
  }
  const bool gpu = run.ide.front().gpuTimes;
  out << "\nThe IDE (every panel, " << run.ide.front().width << "x" << run.ide.front().height
      << ") against the scene alone, wall to glFinish; the first row is this renderer's default viewport. "
      << "Panels alone: the IDE's frame when the scene is not redrawn. Submit: the wall until the frame's last "
      << "call returned, before glFinish" << (gpu ? "; GPU: GL_TIME_ELAPSED" : "") << ":\n\n"
      << "| viewport | scene picture | frames | IDE ms | scene alone ms | ratio | panels alone ms | IDE submit ms "
      << "| scene alone submit ms | panels alone submit ms |"
      << (gpu ? " IDE GPU ms | scene alone GPU ms | panels alone GPU ms |" : "") << " IDE CPU ms | scene alone CPU ms |\n"
      << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
      << (gpu ? " ---: | ---: | ---: |" : "") << " ---: | ---: |\n";
  for (const IdeResult& i : run.ide) {
    out << "| " << i.viewport << " | " << i.sceneWidth << "x" << i.sceneHeight << " | " << i.frames << " | "
        << fixed(i.oursMs, 3) << " | " << fixed(i.sceneOnlyMs, 3) << " | " << fixed(i.oursMs / i.sceneOnlyMs, 3)
        << " | " << fixed(i.panelsOnlyMs, 3) << " | " << fixed(i.oursSubmitMs, 3) << " | "
        << fixed(i.sceneOnlySubmitMs, 3) << " | " << fixed(i.panelsOnlySubmitMs, 3) << " |";
    if (gpu)
      out << " " << fixed(i.oursGpuMs, 3) << " | " << fixed(i.sceneOnlyGpuMs, 3) << " | " << fixed(i.panelsOnlyGpuMs, 3)
          << " |";
    out << " " << fixed(i.oursCpuMs, 3) << " | " << fixed(i.sceneOnlyCpuMs, 3) << " |\n";
  }
  for (const IdeResult& i : run.ide)
    out << "\nImGui drew the panels (" << i.viewport << ") in " << i.panelsDrawLists << " lists, "
        << i.panelsDrawCommands << " draw calls, " << i.panelsVertices << " vertices, " << i.panelsIndices
        << " indices.";
  out << "\n";
  return out.str();
}

std::string framesJson(const FramesRun& run) {
  nlohmann::ordered_json j;
  j["gl"] = {{"renderer", run.renderer}, {"version", run.version}};
  j["scenes"] = nlohmann::ordered_json::array();
  for (const SceneResult& s : run.scenes) {
    j["scenes"].push_back({{"name", s.name},
                           {"width", s.width},
                           {"height", s.height},
                           {"samples", s.samples},
                           {"ours_ms", s.oursMs},
                           {"floor_ms", s.floorMs},
                           {"ratio", s.oursMs / s.floorMs}});
  }
  // "ide" has the three keys; what they were measured on, and the
  // other viewport quality, are in "ide_viewports".
  if (run.ide.empty()) {
    j["ide"] = nullptr;
  } else {
    const IdeResult& i = run.ide.front();
    j["ide"] = {{"ours_ms", i.oursMs}, {"scene_only_ms", i.sceneOnlyMs}, {"ratio", i.oursMs / i.sceneOnlyMs}};
  }
  const auto ideJson = [](const IdeResult& i) {
    nlohmann::ordered_json v{{"viewport", i.viewport},
                             {"width", i.width},
                             {"height", i.height},
                             {"scene_width", i.sceneWidth},
                             {"scene_height", i.sceneHeight},
                             {"frames", i.frames},
                             {"ours_ms", i.oursMs},
                             {"scene_only_ms", i.sceneOnlyMs},
                             {"ratio", i.oursMs / i.sceneOnlyMs},
                             {"ours_cpu_ms", i.oursCpuMs},
                             {"scene_only_cpu_ms", i.sceneOnlyCpuMs},
                             {"panels_only_ms", i.panelsOnlyMs},
                             {"ours_submit_ms", i.oursSubmitMs},
                             {"scene_only_submit_ms", i.sceneOnlySubmitMs},
                             {"panels_only_submit_ms", i.panelsOnlySubmitMs},
                             {"panels_draw_lists", i.panelsDrawLists},
                             {"panels_draw_commands", i.panelsDrawCommands},
                             {"panels_vertices", i.panelsVertices},
                             {"panels_indices", i.panelsIndices}};
    if (i.gpuTimes) {
      v["ours_gpu_ms"] = i.oursGpuMs;
      v["scene_only_gpu_ms"] = i.sceneOnlyGpuMs;
      v["panels_only_gpu_ms"] = i.panelsOnlyGpuMs;
    }
    return v;
  };
  j["ide_viewports"] = nlohmann::ordered_json::array();
  for (const IdeResult& i : run.ide) j["ide_viewports"].push_back(ideJson(i));
  j["objects_one_by_one"] = nullptr;
  if (const auto& o = run.objects)
    j["objects_one_by_one"] = {{"name", o->name},
                               {"frames", o->frames},
                               {"together_ms", o->togetherMs},
                               {"one_by_one_ms", o->oneByOneMs},
                               {"ratio", o->oneByOneMs / o->togetherMs},
                               {"together_wall_ms", o->togetherWallMs},
                               {"one_by_one_wall_ms", o->oneByOneWallMs},
                               {"wall_ratio", o->oneByOneWallMs / o->togetherWallMs}};
  return j.dump(1) + "\n";
}

}  // namespace ps::bench
