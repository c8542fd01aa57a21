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
  if (run.ide) {
    out << "\nIDE: " << fixed(run.ide->oursMs, 3) << " ms with every panel, " << fixed(run.ide->sceneOnlyMs, 3)
        << " ms the scene alone, ratio " << fixed(run.ide->oursMs / run.ide->sceneOnlyMs, 3) << "\n";
  } else {
    out << "\nIDE overhead: not measured (" << run.ideNote << ")\n";
  }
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
  if (run.ide) {
    j["ide"] = {{"ours_ms", run.ide->oursMs},
                {"scene_only_ms", run.ide->sceneOnlyMs},
                {"ratio", run.ide->oursMs / run.ide->sceneOnlyMs}};
  } else {
    j["ide"] = nullptr;
  }
  return j.dump(1) + "\n";
}

}  // namespace ps::bench
