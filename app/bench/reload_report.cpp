#include "bench/reload_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace ps::bench {

namespace {

using Json = nlohmann::ordered_json;

Json toJson(const Stats& s) {
  auto round3 = [](double x) { return std::round(x * 1000.0) / 1000.0; };
  return {{"min", round3(s.min)}, {"p50", round3(s.p50)}, {"p90", round3(s.p90)},
          {"p99", round3(s.p99)}, {"max", round3(s.max)}, {"mean", round3(s.mean)}};
}

struct Metric {
  const char* key;
  double Sample::*field;
};
constexpr Metric kMetrics[] = {{"latency_ms", &Sample::latency},
                               {"compile_link_ms", &Sample::compileLink},
                               {"overhead_ms", &Sample::overhead},
                               {"overhead_watcher_ms", &Sample::watcher},
                               {"overhead_reload_rest_ms", &Sample::reloadRest},
                               {"overhead_first_frame_ms", &Sample::frame},
                               {"next_frame_ms", &Sample::nextFrame},
                               {"save_to_frame_ms", &Sample::saveToFrame},
                               {"ours_ms", &Sample::ours},
                               {"ours_after_save_ms", &Sample::oursAfterSave},
                               {"build_thread_ms", &Sample::worker},
                               {"cache_wait_ms", &Sample::cacheWait},
                               {"render_thread_stall_ms", &Sample::stall}};

// A style's results, or all styles' together.
struct Row {
  std::string key, label;
  const std::vector<Sample>& samples;
  int saves, timeouts, failed, extra;
};

Json summary(const Row& r) {
  Json j = {{"style", r.key},         {"label", r.label},           {"saves", r.saves},
            {"measured", r.samples.size()}, {"timeouts", r.timeouts}, {"failed_builds", r.failed},
            {"extra_rebuilds", r.extra}};
  for (const auto& m : kMetrics) j[m.key] = toJson(statsOf(r.samples, m.field));
  return j;
}

std::string cell(const Stats& s) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f / %.1f", s.p50, s.p99);
  return text;
}

std::string tableRow(const Row& r) {
  std::ostringstream row;
  row << "| " << r.label << " | " << r.saves << " | " << r.timeouts << " | " << r.failed << " / " << r.extra << " | ";
  for (double Sample::*field : {&Sample::latency, &Sample::compileLink, &Sample::ours, &Sample::oursAfterSave,
                                &Sample::watcher, &Sample::worker, &Sample::cacheWait, &Sample::frame, &Sample::stall,
                                &Sample::nextFrame,
                                &Sample::saveToFrame})
    row << cell(statsOf(r.samples, field)) << " |" << (field == &Sample::saveToFrame ? "\n" : " ");
  return row.str();
}

std::string describeLoad(const std::vector<double>& load) {
  if (load.size() != 3) return "unknown";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return text;
}

std::string tableHead(const RunDescription& run) {
  std::ostringstream head;
  head << "reload latency: " << run.saves << " saves per style, frame " << run.width << "x" << run.height << " with "
       << run.samples << "x MSAA, plane of " << run.planeQuads << "x" << run.planeQuads << " quads\n";
  head << "watcher: " << run.watcherDescription << ", debounce " << run.debounce.count() << " ms\n";
  head << "driver's shader cache: " << run.shaderCache << "\n";
  head << "build thread: "
       << (run.buildThread ? "on (compile+link and a warm-up draw on a second context; the render thread then builds "
                             "the same text, from the cache)"
                           : "off (the render thread compiles)")
       << "\n";
  head << "GL renderer: " << run.glRenderer << " (OpenGL " << run.glVersion << ", " << run.glPlatform << ")\n";
  head << "CPU: " << std::thread::hardware_concurrency() << " threads, load average " << describeLoad(run.loadBefore)
       << " before, " << describeLoad(run.loadAfter) << " after\n";
  head << "all times in ms, p50 / p99 (nearest rank). 'ours' is the file's first raw event -> a linked program,\n"
          "less the driver's compile+link: 'watcher' (first event -> the poll that rebuilt) plus reading and\n"
          "expanding the files; 'ours after save' starts at the save's last raw event (its close or rename)\n"
          "instead. 'first frame' is drawing + glFinish of the frame after (the driver's work: llvmpipe compiles\n"
          "there), 'next frame' the frame after that, with no new program; 'save -> frame' starts when the save\n"
          "starts (so it includes the writer's own time and, when polling, the wait for the next poll).\n"
          "'build thread' is the driver's compile+link and warm-up there, and 'cache wait' its fixed wait for the\n"
          "driver's cache writes after them (a software renderer's), which 'watcher' and 'ours' leave out; 'stall' is\n"
          "the render thread's own time for the save: the poll that took the program in, and the first frame\n\n";
  head << "| save style | saves | timeouts | failed / extra builds | latency | compile+link | ours | ours after save | "
          "watcher | build thread | cache wait | first frame | stall | next frame | save -> frame |\n";
  head << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  return head.str();
}

Json runJson(const RunDescription& run) {
  Json j;
  j["command"] = "bench reload";
  j["saves_per_style"] = run.saves;
  j["frame"] = {{"width", run.width}, {"height", run.height}, {"samples", run.samples},
                {"plane_quads", run.planeQuads}};
  j["watcher"] = {{"mode", run.inotify ? "inotify" : "polling"},
                  {"description", run.watcherDescription},
                  {"debounce_ms", run.debounce.count()},
                  {"poll_ms", run.pollMs ? Json(*run.pollMs) : Json(nullptr)}};
  j["gl"] = {{"renderer", run.glRenderer}, {"vendor", run.glVendor}, {"version", run.glVersion},
             {"platform", run.glPlatform}};
  j["between_saves_ms"] = run.betweenSavesMs;
  j["shader_cache"] = run.shaderCache;
  j["build_thread"] = run.buildThread;
  j["cpu_threads"] = std::thread::hardware_concurrency();
  j["load_average"] = {{"before", run.loadBefore}, {"after", run.loadAfter}};
  return j;
}

}  // namespace

std::vector<double> loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::vector<double> out(3, 0.0);
  for (double& v : out) in >> v;
  return in ? out : std::vector<double>{};
}

namespace {

// The compile figures' table, under the reload table.
std::string compileTable(const std::vector<CompileFigures>& compiles) {
  if (compiles.empty()) return {};
  std::ostringstream t;
  t << "\ncompile+link of each shipped pair and the frame that first uses it, cold (a text the driver's cache has\n"
       "not seen) and warm (the same text built again); 'later frame' is one with nothing new. ms, p50 / p99 of "
    << compiles.front().samples << "\n\n";
  t << "| shaders | cold: compile+link | cold: first frame | warm: compile+link | warm: first frame | later frame |\n";
  t << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& c : compiles)
    t << "| " << c.pair << " | " << cell(c.coldCompileLink) << " | " << cell(c.coldFirstFrame) << " | "
      << cell(c.warmCompileLink) << " | " << cell(c.warmFirstFrame) << " | " << cell(c.laterFrame) << " |\n";
  return t.str();
}

Json compileJson(const std::vector<CompileFigures>& compiles) {
  Json all = Json::array();
  for (const auto& c : compiles)
    all.push_back({{"pair", c.pair},
                   {"samples", c.samples},
                   {"cold_compile_link_ms", toJson(c.coldCompileLink)},
                   {"cold_first_frame_ms", toJson(c.coldFirstFrame)},
                   {"warm_compile_link_ms", toJson(c.warmCompileLink)},
                   {"warm_first_frame_ms", toJson(c.warmFirstFrame)},
                   {"later_frame_ms", toJson(c.laterFrame)}});
  return all;
}

}  // namespace

Report makeReport(const RunDescription& run, const std::vector<StyleResult>& results,
                  const std::vector<CompileFigures>& compiles) {
  std::vector<Sample> all;
  int timeouts = 0, failed = 0, extra = 0;
  std::vector<Row> rows;
  for (const auto& r : results) {
    rows.push_back({styleKey(r.style), styleLabel(r.style), r.samples, run.saves, r.timeouts, r.failedBuilds,
                    r.extraRebuilds});
    all.insert(all.end(), r.samples.begin(), r.samples.end());
    timeouts += r.timeouts;
    failed += r.failedBuilds;
    extra += r.extraRebuilds;
  }
  const Row allRow{"all", "all", all, run.saves * int(results.size()), timeouts, failed, extra};
  // Met only if every style meets it; the figure shown is the worst style's.
  bool met = !results.empty();
  double worst = 0, worstWithWait = 0;
  std::string worstStyle;
  for (const auto& r : results) {
    std::vector<Sample> withWait = r.samples;
    for (Sample& s : withWait) s.oursAfterSave += s.cacheWait;
    worstWithWait = std::max(worstWithWait, statsOf(withWait, &Sample::oursAfterSave).p99);
    const double p99 = statsOf(r.samples, &Sample::oursAfterSave).p99;
    met = met && !r.samples.empty() && p99 <= kTargetOursP99Ms;
    if (p99 >= worst) {
      worst = p99;
      worstStyle = styleKey(r.style);
    }
  }

  std::string table = tableHead(run);
  for (const auto& row : rows) table += tableRow(row);
  table += tableRow(allRow);
  char verdict[320];
  std::snprintf(verdict, sizeof verdict,
                "\ntarget: ours after save p99 <= %.0f ms in every style: %s (worst %.1f ms, %s); with the build "
                "thread's cache wait counted as ours: worst %.1f ms\n",
                kTargetOursP99Ms, met ? "met" : "missed", worst, worstStyle.c_str(), worstWithWait);
  table += verdict;
  for (const auto& r : results)
    if (!r.firstFailure.empty()) table += std::string(styleKey(r.style)) + ": first problem: " + r.firstFailure + "\n";
  table += compileTable(compiles);

  Json j = runJson(run);
  j["styles"] = Json::array();
  for (const auto& row : rows) j["styles"].push_back(summary(row));
  j["all"] = summary(allRow);
  j["compile"] = compileJson(compiles);
  j["target"] = {{"ours_after_save_p99_ms", kTargetOursP99Ms}, {"met", met}, {"worst_p99_ms", worst},
                 {"worst_style", worstStyle}, {"worst_p99_with_cache_wait_ms", worstWithWait}};
  return {table, j.dump(2) + "\n"};
}

}  // namespace ps::bench
