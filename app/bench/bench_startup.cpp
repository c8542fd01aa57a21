#include "bench/bench_startup.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench/process_timing.h"
#include "bench/reload_stats.h"
#include "bench/scratch_dir.h"
#include "cli/data_paths.h"
#include "cli/exit_codes.h"
#include "shader/shader_cache.h"

namespace ps::bench {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMe = "ProgrammableShading bench startup: ";

// One comparison: the program's command and the floor it is held to.
struct Pair {
  std::string name;
  double target;  // the most ours may take, as a multiple of the floor
  ProcessSpec ours, floor;
  std::vector<ProcessTime> oursTimes, floorTimes;
};

fs::path exeDir() { return fs::read_symlink("/proc/self/exe").parent_path(); }

// A sibling binary in the build tree (bench/NAME) or beside this one.
Result<fs::path> sibling(const std::string& name) {
  for (const fs::path& p : {exeDir() / "bench" / name, exeDir() / name})
    if (fs::is_regular_file(p)) return p;
  return fail("cannot find " + name + " in " + (exeDir() / "bench").string() + " or " + exeDir().string());
}

// True once the frame log has a full-size scene frame:
// "<frame> <ui_ms> <scene_drawn> <scene_frames> <divisor> <last_full_ms> <textures_loading>";
// withTextures: one drawn with every image it samples, not a placeholder (a
// build whose log has no last column read its images before any frame).
bool firstFullFrame(const fs::path& log, bool withTextures) {
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    double frame = 0, uiMs = 0, frames = 0, lastFull = 0;
    int drawn = 0, divisor = 0, loading = 0;
    if (!(fields >> frame >> uiMs >> drawn >> frames >> divisor) || drawn != 1 || divisor != 1) continue;
    if (!withTextures || !(fields >> lastFull >> loading) || loading == 0) return true;
  }
  return false;
}

Result<std::vector<Pair>> pairs(const fs::path& scratch, const std::string& program) {
  auto bench = sibling("ProgrammableShadingBench");
  auto floor = sibling("ps_startup_floor");
  auto windowFloor = sibling("ps_window_floor");
  const auto dirs = cli::defaultDataDirs();
  auto vert = cli::resolveDataPath("shaders/default.vert", dirs);
  auto frag = cli::resolveDataPath("shaders/phong.frag", dirs);
  for (const std::string* e : {bench ? nullptr : &bench.error(), floor ? nullptr : &floor.error(),
                               windowFloor ? nullptr : &windowFloor.error(),
                               vert ? nullptr : &vert.error(), frag ? nullptr : &frag.error()})
    if (e != nullptr) return fail(*e);
  const std::string me = program.empty() ? (exeDir() / "ProgrammableShading").string() : program;
  const std::string err = (scratch / "stderr.txt").string();
  const auto spec = [&err](std::vector<std::string> argv) {
    ProcessSpec s;
    s.argv = std::move(argv);
    s.stderrFile = err;
    return s;
  };
  const auto pair = [](std::string name, double target, ProcessSpec ours, ProcessSpec floor) {
    Pair p;
    p.name = std::move(name);
    p.target = target;
    p.ours = std::move(ours);
    p.floor = std::move(floor);
    return p;
  };
  std::vector<Pair> out;
  out.push_back(pair("--help", 2.0, spec({me, "--help"}), spec({bench->string(), "--help"})));
  out.push_back(pair("render 64x64", 1.3,
                     spec({me, "render", "--size", "64x64", "--samples", "0", "--out", (scratch / "ours.png").string()}),
                     spec({floor->string(), vert->string(), frag->string(), (scratch / "floor.png").string()})));
  const char* display = std::getenv("DISPLAY");
  if (display != nullptr && *display != '\0') {
    const fs::path log = scratch / "frames.txt";
    // Without multisampling, as the floor draws: the same scene work.
    // The floor's target: RGBA16F, no multisampling (the full viewport at
    // --samples 0, whatever the renderer would choose).
    ProcessSpec window = spec({me, "--samples", "0", "--viewport-quality", "full", "--window-size", "640x480",
                               "--frame-log", log.string()});
    // Its own config folder: the user's layout and scale stay out of it, and
    // nothing is written back into theirs.
    window.extraEnv = {"XDG_CONFIG_HOME=" + (scratch / "config").string()};
    window.doneWhen = [log] { return firstFullFrame(log, false); };
    const ProcessSpec windowFloorSpec =
        spec({windowFloor->string(), vert->string(), frag->string(), (scratch / "window.png").string()});
    out.push_back(pair("window first frame", 1.3, window, windowFloorSpec));
    // The same start, until the scene is drawn with its normal map rather
    // than the placeholder: what streaming the images costs the picture.
    // The floor samples no image, so this holds the window to more work.
    window.doneWhen = [log] { return firstFullFrame(log, true); };
    out.push_back(pair("window frame with textures", 1.3, window, windowFloorSpec));
  }
  return out;
}

double wallOf(const ProcessTime& t) { return t.wallMs; }
double cpuOf(const ProcessTime& t) { return t.cpuMs; }

std::vector<double> field(const std::vector<ProcessTime>& times, double (*f)(const ProcessTime&)) {
  std::vector<double> out;
  for (const auto& t : times) out.push_back(f(t));
  return out;
}

nlohmann::json report(const std::vector<Pair>& measured) {
  nlohmann::json out = nlohmann::json::array();
  std::printf("| pair | runs | ours: wall p50 (min) | ours: CPU p50 | floor: wall p50 (min) | floor: CPU p50 | "
              "ratio of p50s | p50 of per-run ratios | target | |\n| --- | ---: | ---: | ---: | ---: | ---: | ---: "
              "| ---: | ---: | --- |\n");
  for (const Pair& p : measured) {
    const Stats ours = stats(field(p.oursTimes, wallOf)), floor = stats(field(p.floorTimes, wallOf));
    const Stats oursCpu = stats(field(p.oursTimes, cpuOf)), floorCpu = stats(field(p.floorTimes, cpuOf));
    std::vector<double> ratios;
    for (std::size_t i = 0; i < p.oursTimes.size(); ++i) ratios.push_back(p.oursTimes[i].wallMs / p.floorTimes[i].wallMs);
    const double ratio = ours.p50 / floor.p50, perRun = stats(ratios).p50;
    const bool met = perRun <= p.target;
    std::printf("| %s | %zu | %.0f ms (%.0f) | %.0f ms | %.0f ms (%.0f) | %.0f ms | %.2fx | %.2fx | %.1fx | %s |\n",
                p.name.c_str(), p.oursTimes.size(), ours.p50, ours.min, oursCpu.p50, floor.p50, floor.min,
                floorCpu.p50, ratio, perRun, p.target, met ? "met" : "MISSED");
    out.push_back({{"pair", p.name}, {"runs", p.oursTimes.size()}, {"ours_wall_ms_p50", ours.p50},
                   {"ours_wall_ms_min", ours.min}, {"ours_cpu_ms_p50", oursCpu.p50}, {"floor_wall_ms_p50", floor.p50},
                   {"floor_wall_ms_min", floor.min}, {"floor_cpu_ms_p50", floorCpu.p50}, {"ratio_of_p50", ratio},
                   {"p50_of_ratios", perRun}, {"target", p.target}, {"met", met}});
  }
  return out;
}

}  // namespace

int runBenchStartup(const cli::BenchStartupOptions& options) {
  // The runs inherit it: every start compiles its shaders, as the floor's do.
  live::turnShaderCacheOff();
  auto scratch = ScratchDir::create();
  if (!scratch) {
    std::cerr << kMe << scratch.error() << "\n";
    return cli::kExitInput;
  }
  auto measured = pairs(scratch->path(), options.program);
  if (!measured) {
    std::cerr << kMe << measured.error() << "\n";
    return cli::kExitInput;
  }
  for (int run = 0; run < options.runs; ++run)
    for (Pair& p : *measured) {
      // Alternate which goes first, so neither always meets a warmer cache.
      for (int k = 0; k < 2; ++k) {
        const bool oursNow = (run + k) % 2 == 0;
        auto t = timeProcess(oursNow ? p.ours : p.floor);
        if (!t) {
          std::cerr << kMe << t.error() << "\n";
          return cli::kExitEnvironment;
        }
        fs::remove(scratch->path() / "frames.txt");
        (oursNow ? p.oursTimes : p.floorTimes).push_back(*t);
      }
    }
  std::printf("bench startup: %d runs of %s, each command started as a whole process (wall: spawn to exit, or to "
              "the first full scene frame in the frame log; CPU: user + system)\n\n",
              options.runs, measured->front().ours.argv[0].c_str());
  const nlohmann::json json = report(*measured);
  std::printf("\n%s\n", json.dump(2).c_str());
  if (!options.json.empty()) std::ofstream(options.json) << json.dump(2) << "\n";
  return cli::kExitOk;
}

}  // namespace ps::bench
