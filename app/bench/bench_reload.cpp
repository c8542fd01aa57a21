#include "bench/bench_reload.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <utility>

#include "bench/compile_measure.h"
#include "bench/reload_measure.h"
#include "bench/reload_report.h"
#include "bench/scratch_dir.h"
#include "cli/data_paths.h"
#include "cli/exit_codes.h"
#include "gl/loader.h"
#include "platform/egl_context.h"
#include "render/warm_up.h"
#include "shader/build_worker.h"
#include "watch/file_watcher.h"
#include "watch/text_file.h"

namespace ps::bench {

namespace {

namespace fs = std::filesystem;

constexpr const char* kMe = "ProgrammableShading bench reload: ";

// The watcher as the window has it: its default debounce, which a save's
// close or rename cuts to 1 ms (watch/watched_file.h).
const std::chrono::milliseconds kDebounce = live::WatcherOptions{}.debounce;
// Multisampling and tessellation as the window draws (its defaults).
const int kSamples = cli::WindowOptions{}.samples;
const int kPlaneQuads = cli::WindowOptions{}.planeQuads;
// Cold and warm builds of each shipped pair; each cold one costs a full
// compile (some 150 ms on llvmpipe).
constexpr int kCompileSamples = 5;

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

// The shipped scene with its two shaders copied into `dir`, where the saves
// can change them.
Result<live::SceneFiles> copyShaders(const live::SceneFiles& shipped, const fs::path& dir) {
  live::SceneFiles files = shipped;
  files.vertex = dir / shipped.vertex.filename();
  files.fragment = dir / shipped.fragment.filename();
  for (const auto& [from, to] : {std::pair{shipped.vertex, files.vertex}, std::pair{shipped.fragment, files.fragment}}) {
    std::error_code ec;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
    if (ec) return fail("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
  }
  return files;
}

// Mesa's cache (and NVIDIA's, which has its own variable) in `dir`: what
// the report says of it.
std::string useFreshShaderCache(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir / "nvidia-cache", ec);
  setenv("MESA_SHADER_CACHE_DISABLE", "false", 1);
  setenv("MESA_SHADER_CACHE_DIR", (dir / "mesa-cache").c_str(), 1);
  setenv("__GL_SHADER_DISK_CACHE", "1", 1);
  setenv("__GL_SHADER_DISK_CACHE_PATH", (dir / "nvidia-cache").c_str(), 1);
  return "on, empty at the start (" + dir.string() + ")";
}

std::string writeProblem(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) return "cannot write " + path + ": " + std::strerror(errno);
  return {};
}

RunDescription describeRun(const cli::BenchReloadOptions& options, const live::FileWatcher& watcher,
                           const platform::EglContext& context, const std::string& shaderCache) {
  RunDescription run;
  run.saves = options.saves;
  run.width = options.size.width;
  run.height = options.size.height;
  run.samples = kSamples;
  run.planeQuads = kPlaneQuads;
  run.inotify = watcher.mode() == live::WatchMode::Inotify;
  run.watcherDescription = watcher.modeDescription();
  run.debounce = kDebounce;
  run.pollMs = options.pollMs;
  run.glRenderer = context.info().renderer;
  run.glVendor = context.info().vendor;
  run.glVersion = context.info().version;
  // Which profile the context has: course shaders need the compatibility one.
  run.glPlatform = context.platform() + (gl::hasFixedFunctionState() ? ", compatibility profile" : ", core profile");
  run.betweenSavesMs = ms(kBetweenSaves);
  run.shaderCache = shaderCache;
  return run;
}

// The build thread, on a second context of the bench's; its wake-up is the
// watcher's, so that a save's poll loop sees the build come back.
Result<std::unique_ptr<live::BuildWorker>> startWorker(const platform::EglContext& context, WakeSignal& wake) {
  auto shared = context.createShared();
  if (!shared) return Error{shared.error()};
  return live::BuildWorker::start(std::move(*shared), [&wake] { wake.notify(); },
                                  live::BuildWorker::cacheWriteGraceFor(context.info().renderer));
}

// Measures every save style, then reports. The scene is loaded and builds.
struct ReloadRun {
  const platform::EglContext& context;
  live::SceneFiles shipped;
  std::string shaderCache;
  fs::path scratch;
  live::ImageLoader loadImage;
  live::DriverLogMemory* driverLogs;
};

int measureAndReport(const cli::BenchReloadOptions& options, live::SceneSession& scene, const std::string& baseText,
                     const render::RenderTarget& target, const ReloadRun& setup) {
  const auto& [context, shipped, shaderCache, scratch, loadImage, driverLogs] = setup;
  // The signal outlives the watcher, whose thread calls it.
  WakeSignal wake;
  live::WatcherOptions watcherOptions;
  watcherOptions.debounce = kDebounce;
  if (options.pollMs) watcherOptions.pollInterval = std::chrono::milliseconds(*options.pollMs);
  watcherOptions.wake = [&wake] { wake.notify(); };
  live::FileWatcher watcher(std::move(watcherOptions));
  // Before the reloader, which tells it to forget its builds as it goes.
  std::unique_ptr<live::BuildWorker> worker;
  if (options.buildThread == cli::BuildThreadChoice::On) {
    auto started = startWorker(context, wake);
    if (!started) {
      std::cerr << kMe << started.error() << "\n";
      return cli::kExitEnvironment;
    }
    worker = std::move(*started);
  }
  live::LiveReloader reloader(scene, watcher);
  if (worker) {
    // The warm-up as the window's: the plane and the scene's textures, in the measured frame's format.
    const render::WarmUpState state =
        render::warmUpStateOf(scene.mesh(live::MeshKind::Plane), scene.textures(), target.colour(), target.samples());
    reloader.buildEditsOn(worker.get(), [state] {
      return render::warmUpWith(state);
    });
  }

  ReloadBench bench{scene, reloader, wake, target, render::OrbitCamera{}, render::defaultSceneParams()};
  // The first frames JIT the program and fill caches; they are not measured.
  for (int i = 0; i < 3; ++i) bench.drawAndFinish();

  RunDescription run = describeRun(options, watcher, context, shaderCache);
  run.buildThread = worker != nullptr;
  run.loadBefore = loadAverage();
  StyleRun styleRun{SaveStyle::InPlace, scene.files().fragment, baseText, std::random_device{}(), options.saves,
                    kSaveTimeout + 2 * std::chrono::milliseconds(options.pollMs.value_or(0))};
  std::vector<StyleResult> results;
  const double styles = double(std::size(kStyles));
  std::cerr << "bench reload: " << options.saves << " saves x " << std::size(kStyles) << " styles, at least "
            << int(std::lround(styles * options.saves * (ms(kBetweenSaves) + 20.0) / 1000.0)) << " s\n";
  for (SaveStyle style : kStyles) {
    styleRun.style = style;
    auto result = measureStyle(bench, styleRun);
    if (!result) {
      std::cerr << kMe << result.error() << "\n";
      return cli::kExitInput;
    }
    results.push_back(std::move(*result));
  }
  auto compiles = measureCompiles({shipped, scratch, loadImage, driverLogs, kCompileSamples}, target);
  if (!compiles) {
    std::cerr << kMe << compiles.error() << "\n";
    return cli::kExitInput;
  }
  run.loadAfter = loadAverage();

  const Report report = makeReport(run, results, *compiles);
  std::cout << report.table << "\n" << report.json;
  if (!options.json.empty()) {
    if (auto problem = writeProblem(options.json, report.json); !problem.empty()) {
      std::cerr << kMe << problem << "\n";
      return cli::kExitInput;
    }
  }
  int timeouts = 0, failed = 0, extra = 0;
  for (const auto& r : results) {
    if (r.samples.empty()) {
      std::cerr << kMe << "the " << styleLabel(r.style) << " saves never reloaded: " << r.firstFailure << "\n";
      return cli::kExitEnvironment;
    }
    timeouts += r.timeouts;
    failed += r.failedBuilds;
    extra += r.extraRebuilds;
  }
  if (timeouts + failed + extra > 0)
    std::cerr << kMe << timeouts << " timeouts, " << failed << " failed builds, " << extra << " extra rebuilds\n";
  return cli::kExitOk;
}

}  // namespace

int runBenchReload(const cli::BenchReloadOptions& options, const live::ImageLoader& loadImage) {
  auto shipped = shippedSceneFiles();
  if (!shipped) {
    std::cerr << kMe << shipped.error() << "\n";
    return cli::kExitInput;
  }
  auto dir = ScratchDir::create();
  if (!dir) {
    std::cerr << kMe << dir.error() << "\n";
    return cli::kExitInput;
  }
  // Before the context: the driver's cache is on, as in the window, but
  // empty at the start, so only the undo saves can find their text in it.
  const std::string shaderCache = useFreshShaderCache(dir->path());
  live::DriverLogMemory driverLogs(dir->path() / "driver-logs");
  auto context = platform::EglContext::create();
  if (!context) {
    std::cerr << kMe << context.error() << "\n";
    return cli::kExitEnvironment;
  }
  auto files = copyShaders(*shipped, dir->path());
  if (!files) {
    std::cerr << kMe << files.error() << "\n";
    return cli::kExitInput;
  }
  auto baseText = live::readTextFile(files->fragment);
  if (!baseText) {
    std::cerr << kMe << baseText.error() << "\n";
    return cli::kExitInput;
  }
  auto scene = live::SceneSession::load({.files = *files, .planeQuads = kPlaneQuads, .driverLogs = &driverLogs}, loadImage);
  if (!scene) {
    std::cerr << kMe << scene.error() << "\n";
    return cli::kExitInput;
  }
  if (!scene->shaders().history().back().ok) {
    std::cerr << kMe << "the shipped shaders do not build:\n" << scene->shaders().lastOutcome().report();
    return cli::kExitInput;
  }
  auto target = render::RenderTarget::create(options.size.width, options.size.height, kSamples);
  if (!target) {
    std::cerr << kMe << target.error() << "\n";
    return cli::kExitInput;
  }
  return measureAndReport(options, *scene, *baseText, *target,
                          {*context, *shipped, shaderCache, dir->path(), loadImage, &driverLogs});
}

}  // namespace ps::bench
