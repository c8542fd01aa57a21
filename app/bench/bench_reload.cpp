#include "bench/bench_reload.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/exit_codes.h"
#include "cli/data_paths.h"
#include "watch/atomic_write.h"
#include "watch/file_watcher.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "watch/text_file.h"
#include "platform/egl_context.h"
#include "render/camera.h"
#include "render/render_target.h"
#include "render/scene_params.h"
#include "render/scene_renderer.h"
#include "render/window_frame.h"

namespace ps::bench {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// The watcher's debounce: the quiet after a file's last raw event before it
// is read. Every millisecond of it is in the overhead, because latency starts
// at the first raw event. It only has to coalesce the events of one save that
// arrive after the file is complete again (close, rename, create), which come
// microseconds apart; the watcher's other rules already keep half-written
// files out whatever the debounce (100 ms while a writer holds the file open,
// 50 ms of grace for a missing or empty file, a re-check of inotify after each
// read, the burst escalation). 2 ms coalesces all four styles into one
// rebuild per save here (the run reports any split save as "extra"), while
// the app's default of 8 ms costs 6 ms more on every save.
constexpr std::chrono::milliseconds kDebounce{2};
// Between saves: longer than the watcher's 250 ms burst window, so each save
// is measured as a person's save (seconds apart) and not as part of a burst,
// which the watcher deliberately waits longer for. Rebuilds in this gap are
// counted as split saves.
constexpr auto kBetweenSaves = 300ms;
// The pause between the three pieces of the "pieces" style.
constexpr auto kPieceGap = 2ms;
// A save whose frame has not come by then is reported as a timeout.
constexpr auto kSaveTimeout = 3s;
// Multisampling and tessellation as the window draws (its defaults).
const int kSamples = cli::WindowOptions{}.samples;
const int kPlaneQuads = cli::WindowOptions{}.planeQuads;
constexpr double kTargetOverheadP99Ms = 5.0;

enum class SaveStyle { InPlace, Rename, Pieces, Recreate };
constexpr SaveStyle kStyles[] = {SaveStyle::InPlace, SaveStyle::Rename, SaveStyle::Pieces, SaveStyle::Recreate};

const char* styleKey(SaveStyle s) {
  switch (s) {
    case SaveStyle::InPlace: return "in_place";
    case SaveStyle::Rename: return "rename";
    case SaveStyle::Pieces: return "pieces";
    case SaveStyle::Recreate: return "recreate";
  }
  return "?";
}

const char* styleLabel(SaveStyle s) {
  switch (s) {
    case SaveStyle::InPlace: return "in place (truncate, write, close)";
    case SaveStyle::Rename: return "temp file + rename";
    case SaveStyle::Pieces: return "truncate + 3 writes 2 ms apart";
    case SaveStyle::Recreate: return "delete + recreate";
  }
  return "?";
}

std::string errnoText(const fs::path& path, const char* what) {
  return std::string(what) + " " + path.string() + ": " + std::strerror(errno);
}

Status writeAll(int fd, std::string_view data, const fs::path& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errnoText(path, "cannot write"));
    }
    data.remove_prefix(std::size_t(n));
  }
  return {};
}

Status closeFd(int fd, const fs::path& path) {
  if (::close(fd) != 0) return fail(errnoText(path, "cannot close"));
  return {};
}

// Writes `text` into an open descriptor in `pieces` parts, `gap` apart.
Status writeAndClose(int fd, const fs::path& path, std::string_view text, int pieces, std::chrono::milliseconds gap) {
  const std::size_t step = (text.size() + pieces - 1) / pieces;
  for (int i = 0; i < pieces && !text.empty(); ++i) {
    if (i > 0) std::this_thread::sleep_for(gap);
    const std::string_view part = text.substr(0, std::min(step, text.size()));
    if (auto written = writeAll(fd, part, path); !written) {
      ::close(fd);
      return written;
    }
    text.remove_prefix(part.size());
  }
  return closeFd(fd, path);
}

Status save(SaveStyle style, const fs::path& path, const std::string& text) {
  switch (style) {
    case SaveStyle::InPlace:
    case SaveStyle::Pieces: {
      const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
      if (fd < 0) return fail(errnoText(path, "cannot open"));
      return style == SaveStyle::InPlace ? writeAndClose(fd, path, text, 1, 0ms)
                                         : writeAndClose(fd, path, text, 3, kPieceGap);
    }
    case SaveStyle::Rename:
      // What the app's own editor does: temp file beside it, fsync, rename.
      return live::writeFileAtomically(path, text);
    case SaveStyle::Recreate: {
      if (::unlink(path.c_str()) != 0) return fail(errnoText(path, "cannot delete"));
      const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd < 0) return fail(errnoText(path, "cannot create"));
      return writeAndClose(fd, path, text, 1, 0ms);
    }
  }
  return fail("unknown save style");
}

// A directory of our own under the system's temp directory, removed at the end.
class TempDir {
 public:
  static Result<TempDir> create() {
    std::string pattern = (fs::temp_directory_path() / "ps-bench-reload-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) return fail(errnoText(pattern, "cannot create the directory"));
    TempDir dir;
    dir.path_ = pattern;
    return dir;
  }
  TempDir(TempDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  TempDir() = default;
  fs::path path_;
};

// The watcher's wake callback, turned into something the loop can sleep on.
class WakeSignal {
 public:
  void notify() {
    {
      const std::lock_guard lock(mutex_);
      ++count_;
    }
    cv_.notify_all();
  }
  std::uint64_t count() {
    const std::lock_guard lock(mutex_);
    return count_;
  }
  // Returns when a wake newer than `seen` came, or at `until`.
  void waitPast(std::uint64_t seen, Clock::time_point until) {
    std::unique_lock lock(mutex_);
    cv_.wait_until(lock, until, [&] { return count_ != seen; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
};

// New content for each save: a comment naming the run, style and save (so
// that no two saves, even across runs, give the driver's shader cache a hit)
// and a different colour factor (so that the program really differs).
std::string variant(const std::string& base, std::uint32_t run, SaveStyle style, int save) {
  std::string text = base;
  const std::string stamp = "// bench reload: run " + std::to_string(run) + ", " + styleKey(style) + ", save " +
                            std::to_string(save) + "\n";
  const auto firstLineEnd = text.find('\n');
  text.insert(firstLineEnd == std::string::npos ? text.size() : firstLineEnd + 1, stamp);
  const std::string line = "fragColor = vec4(ambient + diffuse + specular, 1.0);";
  if (const auto at = text.find(line); at != std::string::npos) {
    char factor[16];
    std::snprintf(factor, sizeof factor, "%.3f", 0.5 + 0.5 * double((save * 37 + int(style) * 11) % 1000) / 1000.0);
    text.replace(at, line.size(), "fragColor = vec4((ambient + diffuse + specular) * " + std::string(factor) + ", 1.0);");
  }
  return text;
}

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

struct Sample {
  double latency = 0;      // ReloadRecord::latencyMs
  double compileLink = 0;  // ReloadRecord::compileLinkMs
  double overhead = 0;     // latency - compileLink, which is the sum of the three below
  double watcher = 0;      // first raw event -> the poll() that rebuilt: debounce, read, wake-up
  double reloadRest = 0;   // that poll() less compile+link: reading and expanding the files
  double frame = 0;        // drawFrame + glFinish of the first frame after the rebuild
  double nextFrame = 0;    // the same for the frame after it (no new program)
  double saveToFrame = 0;  // the save call's start -> frame finished (includes a poll's wait)
};

struct StyleResult {
  SaveStyle style;
  std::vector<Sample> samples;
  int timeouts = 0;
  int failedBuilds = 0;   // a rebuild that did not build: the watcher read a half-written file
  int extraRebuilds = 0;  // more than one rebuild for one save
  std::string firstFailure;
};

struct Stats {
  double min = 0, p50 = 0, p90 = 0, p99 = 0, max = 0, mean = 0;
};

// Nearest-rank percentiles: p99 of 100 samples is the 99th smallest.
Stats stats(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) {
    const auto k = std::size_t(std::ceil(p / 100.0 * double(v.size())));
    return v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  s.min = v.front();
  s.max = v.back();
  s.p50 = rank(50);
  s.p90 = rank(90);
  s.p99 = rank(99);
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  return s;
}

template <class Field>
Stats statsOf(const std::vector<Sample>& samples, Field field) {
  std::vector<double> v;
  v.reserve(samples.size());
  for (const auto& s : samples) v.push_back(s.*field);
  return stats(std::move(v));
}

nlohmann::ordered_json toJson(const Stats& s) {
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
                               {"save_to_frame_ms", &Sample::saveToFrame}};

nlohmann::ordered_json summary(const std::string& key, const std::string& label, const std::vector<Sample>& samples,
                       int saves, int timeouts, int failed, int extra) {
  nlohmann::ordered_json j = {{"style", key},        {"label", label},           {"saves", saves},
                      {"measured", samples.size()}, {"timeouts", timeouts}, {"failed_builds", failed},
                      {"extra_rebuilds", extra}};
  for (const auto& m : kMetrics) j[m.key] = toJson(statsOf(samples, m.field));
  return j;
}

std::string cell(const Stats& s) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f / %.1f", s.p50, s.p99);
  return text;
}

std::string tableRow(const std::string& label, const std::vector<Sample>& samples, int saves, int timeouts,
                     int failed, int extra) {
  std::ostringstream row;
  row << "| " << label << " | " << saves << " | " << timeouts << " | " << failed << " / " << extra << " | "
      << cell(statsOf(samples, &Sample::latency)) << " | " << cell(statsOf(samples, &Sample::compileLink)) << " | "
      << cell(statsOf(samples, &Sample::overhead)) << " | " << cell(statsOf(samples, &Sample::watcher)) << " | "
      << cell(statsOf(samples, &Sample::frame)) << " | " << cell(statsOf(samples, &Sample::nextFrame)) << " | "
      << cell(statsOf(samples, &Sample::saveToFrame)) << " |\n";
  return row.str();
}

// Everything one run needs, built once.
struct Bench {
  live::SceneSession& scene;
  live::LiveReloader& reloader;
  WakeSignal& wake;
  const render::RenderTarget& target;
  render::OrbitCamera camera;
  render::SceneParams params = render::defaultSceneParams();

  double drawAndFinish() {
    const auto start = Clock::now();
    render::drawFrame({scene.shaders().program(), scene.mesh(live::MeshKind::Plane), camera, params, scene.textures()},
                      target);
    render::finishGpuWork();
    return ms(Clock::now() - start);
  }

  // Polls until the program is rebuilt and its frame is out, or `until`.
  // Returns the sample of that rebuild, nothing on timeout.
  std::optional<Sample> awaitRebuild(Clock::time_point until, Clock::time_point saveStart) {
    for (;;) {
      const std::uint64_t seen = wake.count();
      const auto pollStart = Clock::now();
      const live::ReloadStep step = reloader.poll();
      if (step.shadersRebuilt) {
        const auto pollEnd = Clock::now();
        Sample s;
        s.frame = drawAndFinish();
        const auto presented = Clock::now();
        scene.shaders().markPresented(presented);
        const live::ReloadRecord& record = scene.shaders().history().back();
        s.latency = record.latencyMs.value_or(0.0);
        s.compileLink = record.compileLinkMs;
        s.overhead = s.latency - s.compileLink;
        s.watcher = s.latency - ms(presented - pollStart);
        s.reloadRest = ms(pollEnd - pollStart) - s.compileLink;
        s.saveToFrame = ms(presented - saveStart);
        s.nextFrame = drawAndFinish();
        return s;
      }
      const auto now = Clock::now();
      if (now >= until) return std::nullopt;
      wake.waitPast(seen, until);
    }
  }

  std::string lastBuildProblem() const {
    const auto& outcome = scene.shaders().lastOutcome();
    std::string report = outcome.report();
    if (const auto nl = report.find('\n'); nl != std::string::npos) report.resize(nl);
    return report.empty() ? "the build failed" : report;
  }
};

// The 1-, 5- and 15-minute load averages: frames on llvmpipe share the CPU
// cores with whatever else runs, so a figure means little without them.
std::vector<double> loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::vector<double> out(3, 0.0);
  for (double& v : out) in >> v;
  return in ? out : std::vector<double>{};
}

std::string describeLoad(const std::vector<double>& load) {
  if (load.size() != 3) return "unknown";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return text;
}

std::string jsonPathProblem(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return "cannot write " + path + ": " + std::strerror(errno);
  return {};
}

// The shipped scene's four files, found as the program finds them.
Result<live::SceneFiles> shippedSceneFiles() {
  const cli::SceneFiles names;
  const auto dirs = cli::defaultDataDirs();
  live::SceneFiles files;
  std::string problems;
  for (auto [name, out] : {std::pair{&names.vertex, &files.vertex}, std::pair{&names.fragment, &files.fragment},
                           std::pair{&names.lightProbe, &files.lightProbe}, std::pair{&names.normalMap, &files.normalMap}}) {
    auto found = cli::resolveDataPath(*name, dirs);
    if (found) {
      *out = *found;
    } else {
      problems += (problems.empty() ? "" : "\n") + found.error();
    }
  }
  if (!problems.empty()) return fail(problems);
  return files;
}

}  // namespace

int runBenchReload(const cli::BenchReloadOptions& options, const live::ImageLoader& loadImage) {
  const char* const me = "ProgrammableShading bench reload: ";
  auto shipped = shippedSceneFiles();
  if (!shipped) {
    std::cerr << me << shipped.error() << "\n";
    return cli::kExitInput;
  }
  auto context = platform::EglContext::create();
  if (!context) {
    std::cerr << me << context.error() << "\n";
    return cli::kExitEnvironment;
  }
  auto dir = TempDir::create();
  if (!dir) {
    std::cerr << me << dir.error() << "\n";
    return cli::kExitInput;
  }
  live::SceneFiles files = *shipped;
  files.vertex = dir->path() / shipped->vertex.filename();
  files.fragment = dir->path() / shipped->fragment.filename();
  for (const auto& [from, to] : {std::pair{shipped->vertex, files.vertex}, std::pair{shipped->fragment, files.fragment}}) {
    std::error_code ec;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) {
      std::cerr << me << "cannot copy " << from.string() << " to " << to.string() << ": " << ec.message() << "\n";
      return cli::kExitInput;
    }
  }
  auto baseText = live::readTextFile(files.fragment);
  if (!baseText) {
    std::cerr << me << baseText.error() << "\n";
    return cli::kExitInput;
  }

  auto scene = live::SceneSession::load({files, kPlaneQuads}, loadImage);
  if (!scene) {
    std::cerr << me << scene.error() << "\n";
    return cli::kExitInput;
  }
  if (!scene->shaders().history().back().ok) {
    std::cerr << me << "the shipped shaders do not build:\n" << scene->shaders().lastOutcome().report();
    return cli::kExitInput;
  }
  auto target = render::RenderTarget::create(options.size.width, options.size.height, kSamples);
  if (!target) {
    std::cerr << me << target.error() << "\n";
    return cli::kExitInput;
  }

  // The signal outlives the watcher, whose thread calls it.
  WakeSignal wake;
  live::WatcherOptions watcherOptions;
  watcherOptions.debounce = kDebounce;
  if (options.pollMs) watcherOptions.pollInterval = std::chrono::milliseconds(*options.pollMs);
  watcherOptions.wake = [&wake] { wake.notify(); };
  live::FileWatcher watcher(std::move(watcherOptions));
  live::LiveReloader reloader(*scene, watcher);

  Bench bench{*scene, reloader, wake, *target, render::OrbitCamera{}, render::defaultSceneParams()};
  // The first frames JIT the program and fill caches; they are not measured.
  for (int i = 0; i < 3; ++i) bench.drawAndFinish();

  const std::vector<double> loadBefore = loadAverage();
  const auto saveTimeout = kSaveTimeout + 2 * std::chrono::milliseconds(options.pollMs.value_or(0));
  const std::uint32_t run = std::random_device{}();
  std::vector<StyleResult> results;
  std::cerr << "bench reload: " << options.saves << " saves x 4 styles, at least "
            << int(std::lround(4.0 * options.saves * (ms(kBetweenSaves) + 20.0) / 1000.0)) << " s\n";
  for (SaveStyle style : kStyles) {
    StyleResult result{style, {}, 0, 0, 0, {}};
    for (int i = 0; i < options.saves; ++i) {
      const std::string text = variant(*baseText, run, style, i);
      const auto saveStart = Clock::now();
      if (auto saved = save(style, files.fragment, text); !saved) {
        std::cerr << me << saved.error() << "\n";
        return cli::kExitInput;
      }
      auto sample = bench.awaitRebuild(saveStart + saveTimeout, saveStart);
      if (!sample) {
        ++result.timeouts;
        if (result.firstFailure.empty())
          result.firstFailure = "save " + std::to_string(i) + ": no rebuild within " +
                                std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(saveTimeout).count()) +
                                " ms";
      } else {
        if (!scene->shaders().history().back().ok) {
          ++result.failedBuilds;
          if (result.firstFailure.empty())
            result.firstFailure = "save " + std::to_string(i) + ": " + bench.lastBuildProblem();
        }
        result.samples.push_back(*sample);
      }
      // The gap before the next save; a rebuild in it means the save was split.
      const auto gapEnd = Clock::now() + kBetweenSaves;
      while (bench.awaitRebuild(gapEnd, gapEnd)) {
        ++result.extraRebuilds;
        if (result.firstFailure.empty())
          result.firstFailure = "save " + std::to_string(i) + ": rebuilt twice (" +
                                (scene->shaders().history().back().ok ? std::string("built")
                                                                      : bench.lastBuildProblem()) +
                                ")";
      }
    }
    results.push_back(std::move(result));
  }

  // The table.
  const std::vector<double> loadAfter = loadAverage();
  const auto& info = context->info();
  std::ostringstream table;
  table << "reload latency: " << options.saves << " saves per style, frame " << options.size.width << "x"
        << options.size.height << " with " << kSamples << "x MSAA, plane of " << kPlaneQuads
        << "x" << kPlaneQuads << " quads\n";
  table << "watcher: " << watcher.modeDescription() << ", debounce " << kDebounce.count() << " ms\n";
  table << "GL renderer: " << info.renderer << " (OpenGL " << info.version << ", " << context->platform() << ")\n";
  table << "CPU: " << std::thread::hardware_concurrency() << " threads, load average " << describeLoad(loadBefore)
        << " before, " << describeLoad(loadAfter) << " after\n";
  table << "all times in ms, p50 / p99 (nearest rank); overhead = latency - compile+link, of which 'watcher' is\n"
           "first file event -> the poll that rebuilt, and 'first frame' is drawing + glFinish of the frame after;\n"
           "'next frame' is the frame after that, with no new program; 'save -> frame' starts when the save\n"
           "starts (so it includes the writer's own time and, when polling, the wait for the next poll)\n\n";
  table << "| save style | saves | timeouts | failed / extra builds | latency | compile+link | overhead | "
           "watcher | first frame | next frame | save -> frame |\n";
  table << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<Sample> all;
  int timeouts = 0, failed = 0, extra = 0;
  for (const auto& r : results) {
    table << tableRow(styleLabel(r.style), r.samples, options.saves, r.timeouts, r.failedBuilds, r.extraRebuilds);
    all.insert(all.end(), r.samples.begin(), r.samples.end());
    timeouts += r.timeouts;
    failed += r.failedBuilds;
    extra += r.extraRebuilds;
  }
  table << tableRow("all", all, 4 * options.saves, timeouts, failed, extra);
  const Stats overheadAll = statsOf(all, &Sample::overhead);
  const bool met = !all.empty() && overheadAll.p99 <= kTargetOverheadP99Ms;
  char verdict[160];
  std::snprintf(verdict, sizeof verdict, "\ntarget overhead p99 <= %.0f ms: %s (%.1f ms)\n", kTargetOverheadP99Ms,
                met ? "met" : "missed", overheadAll.p99);
  table << verdict;
  for (const auto& r : results)
    if (!r.firstFailure.empty()) table << styleKey(r.style) << ": first problem: " << r.firstFailure << "\n";
  std::cout << table.str() << "\n";

  // The JSON.
  nlohmann::ordered_json j;
  j["command"] = "bench reload";
  j["saves_per_style"] = options.saves;
  j["frame"] = {{"width", options.size.width}, {"height", options.size.height}, {"samples", kSamples},
                {"plane_quads", kPlaneQuads}};
  j["watcher"] = {{"mode", watcher.mode() == live::WatchMode::Inotify ? "inotify" : "polling"},
                  {"description", watcher.modeDescription()},
                  {"debounce_ms", kDebounce.count()},
                  {"poll_ms", options.pollMs ? nlohmann::ordered_json(*options.pollMs) : nlohmann::ordered_json(nullptr)}};
  j["gl"] = {{"renderer", info.renderer}, {"vendor", info.vendor}, {"version", info.version},
             {"platform", context->platform()}};
  j["between_saves_ms"] = ms(kBetweenSaves);
  j["cpu_threads"] = std::thread::hardware_concurrency();
  j["load_average"] = {{"before", loadBefore}, {"after", loadAfter}};
  j["styles"] = nlohmann::ordered_json::array();
  for (const auto& r : results)
    j["styles"].push_back(summary(styleKey(r.style), styleLabel(r.style), r.samples, options.saves, r.timeouts,
                                  r.failedBuilds, r.extraRebuilds));
  j["all"] = summary("all", "all", all, 4 * options.saves, timeouts, failed, extra);
  j["target"] = {{"overhead_p99_ms", kTargetOverheadP99Ms}, {"met", met}};
  const std::string json = j.dump(2) + "\n";
  std::cout << json;
  if (!options.json.empty()) {
    if (auto problem = jsonPathProblem(options.json, json); !problem.empty()) {
      std::cerr << me << problem << "\n";
      return cli::kExitInput;
    }
  }
  for (const auto& r : results) {
    if (r.samples.empty()) {
      std::cerr << me << "the " << styleLabel(r.style) << " saves never reloaded: " << r.firstFailure << "\n";
      return cli::kExitEnvironment;
    }
  }
  if (timeouts + failed + extra > 0)
    std::cerr << me << timeouts << " timeouts, " << failed << " failed builds, " << extra << " extra rebuilds\n";
  return cli::kExitOk;
}

}  // namespace ps::bench
