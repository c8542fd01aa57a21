#pragma once
// The render thread's half of live reload: it drains the watcher's events,
// rebuilds the program when a shader or one of its includes changed, reloads
// an image in place, and keeps the watcher's set in step with the include
// graph. The window, the reload benchmark and the headless reload test all go
// through here, so they measure and test the same path.
#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "live/scene_session.h"
#include "shader/build_worker.h"
#include "watch/file_watcher.h"

namespace ps::live {

struct ReloadStep {
  bool shadersRebuilt = false;
  // With shadersRebuilt from a file change: the latest WatchEvent::lastSeen
  // of the shader changes it took in, when their saves had ended.
  std::optional<std::chrono::steady_clock::time_point> shaderSaveEnded;
  // With shadersRebuilt from the build thread (buildEditsOn): the driver's
  // time there, compile+link and the warm-up, inside the latency.
  std::optional<double> workerMs;
  // ... and its wait for the driver's cache writes after that
  // (BuildWorker::kCacheWriteGrace), also inside the latency.
  std::optional<double> cacheWaitMs;
  std::vector<std::filesystem::path> changedFiles;     // every event's path, in order, deduplicated
  std::vector<std::filesystem::path> deletedFiles;     // watched files that are gone
  // An image that failed to reload (old one kept), and those read again.
  // Streamed (the window), a read finishes in a later poll than the change
  // that asked for it, and both are reported: the change when it was queued
  // (or checked, for an image nothing samples), the read when it is done.
  std::vector<std::string> textureErrors;
  std::vector<std::filesystem::path> texturesReloaded;
  // A texture slot's image (a sampler2D of the shader's own) that failed to
  // load, after a change or a build; SceneSession::userTextureErrors() keeps
  // saying so until it loads.
  std::vector<std::string> userTextureErrors;
  // The OBJ file changed: loaded again (meshReloaded, with what it lacks in
  // meshWarnings), or not, the old mesh kept and the reason in meshError.
  bool meshReloaded = false;
  std::string meshError;
  std::vector<std::string> meshWarnings;
};

class LiveReloader {
 public:
  LiveReloader(SceneSession& scene, FileWatcher& watcher);
  LiveReloader(const LiveReloader&) = delete;
  LiveReloader& operator=(const LiveReloader&) = delete;
  ~LiveReloader();

  // An edit's build goes to the worker (shader/build_worker.h) first: poll()
  // queues it, and the frames go on with the old program. At a later poll,
  // once the worker is done, a build that linked is built again here (a
  // lookup in the driver's cache by then), and a failed one's diagnostics
  // are taken in.
  // warmUp, when given, is asked on this thread for each build's warm-up
  // (render/warm_up.h). Null builds here again. A build asked for by the
  // user (the Shaders panel's files, the reload button) is built here, at
  // once, and wins over one still on the worker.
  void buildEditsOn(BuildWorker* worker, std::function<BuildWorker::WarmUp()> warmUp = {});
  // An edit's build is on the worker, not taken in yet.
  bool buildPending() const { return !queued_.empty(); }

  // Call once per frame on the render thread; it also reads the images a
  // new program samples and uploads what was decoded meanwhile
  // (SceneSession::updateTextures).
  ReloadStep poll();

  // More files to watch for the caller's own use (open editor buffers);
  // their events are reported in changedFiles like any other.
  void watchExtra(const std::filesystem::path& file);
  // Applies a new vertex or fragment file (the Shaders panel's "open"),
  // rebuilds, and re-aims the watcher.
  void setShaderSources(const ProgramSources& sources);
  // Shows another image in a texture slot and watches it instead.
  Status setTextureFile(TextureSlot slot, const std::filesystem::path& file);
  // Draws another OBJ file and watches it instead; on failure the old one
  // stays (SceneSession::setMeshFile).
  Status setMeshFile(const std::filesystem::path& file);
  // Binds an image to a shader's sampler2D (its texture slot) and watches
  // it; on failure the slot keeps what it showed (SceneSession::bindUserTexture).
  Status setUserTexture(const std::string& uniform, const std::filesystem::path& file);
  void clearUserTexture(const std::string& uniform);
  // Rebuilds now, as the reload button does.
  void rebuildNow(const std::string& why);

 private:
  ReloadStep pollFiles();
  void updateWatchSet();
  // After a build: the texture slots follow the table; errors of their
  // @texture defaults go into step (when given) and the watch set follows.
  void afterBuild(ReloadStep* step);
  void reloadUserTextures(const std::filesystem::path& changed, ReloadStep& step);
  bool isShaderDependency(const std::filesystem::path& p) const;
  void queueBuild(const std::string& trigger, Clock::time_point firstEvent,
                  std::optional<Clock::time_point> saveEnded);
  // Takes in the worker's finished build, if any, into step.
  void takeFinishedBuild(ReloadStep& step);
  void dropQueuedBuilds();

  SceneSession& scene_;
  FileWatcher& watcher_;
  std::vector<std::filesystem::path> extra_;
  BuildWorker* worker_ = nullptr;
  std::function<BuildWorker::WarmUp()> warmUpFor_;
  // The builds sent to the worker and not taken in, oldest first. A build
  // the worker replaced before it began is never taken in; the one taken in
  // after it carries its save's latency.
  struct QueuedBuild {
    std::uint64_t ticket = 0;
    std::string trigger;
    Clock::time_point firstEvent;
    std::optional<Clock::time_point> saveEnded;
  };
  std::deque<QueuedBuild> queued_;
};

}  // namespace ps::live
