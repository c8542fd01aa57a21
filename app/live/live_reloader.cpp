#include "live/live_reloader.h"

#include <algorithm>

namespace ps::live {

namespace {

bool samePath(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (a == b) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

template <class Range>
bool containsPath(const Range& range, const std::filesystem::path& p) {
  return std::any_of(range.begin(), range.end(), [&](const auto& q) { return samePath(p, q); });
}

}  // namespace

LiveReloader::LiveReloader(SceneSession& scene, FileWatcher& watcher) : scene_(scene), watcher_(watcher) {
  updateWatchSet();
}

LiveReloader::~LiveReloader() { dropQueuedBuilds(); }

void LiveReloader::buildEditsOn(BuildWorker* worker, std::function<BuildWorker::WarmUp()> warmUp) {
  dropQueuedBuilds();
  worker_ = worker;
  warmUpFor_ = std::move(warmUp);
}

void LiveReloader::dropQueuedBuilds() {
  if (worker_ != nullptr) worker_->forget(this);
  queued_.clear();
}

void LiveReloader::queueBuild(const std::string& trigger, Clock::time_point firstEvent,
                              std::optional<Clock::time_point> saveEnded) {
  ProgramSources sources = scene_.shaders().sourcesFor(BuildCause::Edit);
  const std::uint64_t ticket = worker_->submit(this, std::move(sources), warmUpFor_ ? warmUpFor_() : BuildWorker::WarmUp{});
  queued_.push_back({ticket, trigger, firstEvent, saveEnded});
}

void LiveReloader::takeFinishedBuild(ReloadStep& step) {
  // While a newer save is on the worker, an older result waits for it:
  // built here, the older text would cost a compile the cache has not seen,
  // and the newer would follow at once.
  if (worker_ == nullptr || queued_.empty() || worker_->pending(this)) return;
  std::optional<FinishedBuild> done = worker_->take(this);
  if (!done) return;
  // The save that waits longest is the one this build puts on screen.
  const QueuedBuild first = queued_.front();
  std::optional<Clock::time_point> saveEnded;
  while (!queued_.empty() && queued_.front().ticket <= done->ticket) {
    saveEnded = queued_.front().saveEnded;
    queued_.pop_front();
  }
  const auto before = scene_.shaders().dependencies();
  if (done->linked) {
    // Built again here from the files, which the driver's cache makes a
    // lookup of what the worker compiled (shader/build_worker.h says why).
    scene_.shaders().reload(first.trigger, first.firstEvent, BuildCause::Edit);
  } else {
    scene_.shaders().adopt(std::move(done->outcome), done->sources, first.trigger, first.firstEvent);
  }
  scene_.shaders().noteBuildThread(done->outcome.compileLinkMs);
  step.shadersRebuilt = true;
  step.shaderSaveEnded = saveEnded;
  step.workerMs = done->outcome.compileLinkMs + done->warmUpMs;
  step.cacheWaitMs = done->cacheWaitMs;
  if (scene_.shaders().dependencies() != before) updateWatchSet();
  afterBuild(&step);
}

void LiveReloader::updateWatchSet() {
  std::vector<std::filesystem::path> files = scene_.shaders().dependencies();
  files.push_back(scene_.texturePath(TextureSlot::NormalMap));
  files.push_back(scene_.texturePath(TextureSlot::LightProbe));
  if (!scene_.files().mesh.empty()) files.push_back(scene_.files().mesh);
  for (const UserTexture* slot : scene_.userTextures().withFiles()) files.push_back(slot->file);
  for (const auto& e : extra_) files.push_back(e);
  watcher_.setWatched(files);
}

bool LiveReloader::isShaderDependency(const std::filesystem::path& p) const {
  return containsPath(scene_.shaders().dependencies(), p);
}

void LiveReloader::watchExtra(const std::filesystem::path& file) {
  if (containsPath(extra_, file)) return;
  extra_.push_back(file);
  updateWatchSet();
}

ReloadStep LiveReloader::poll() {
  ReloadStep step = pollFiles();
  takeFinishedBuild(step);
  // After the files: a rebuild above may sample an image not read yet.
  for (auto& e : scene_.updateTextures()) {
    if (e.status) {
      step.texturesReloaded.push_back(e.file);
    } else {
      step.textureErrors.push_back(e.status.error());
    }
  }
  return step;
}

ReloadStep LiveReloader::pollFiles() {
  ReloadStep step;
  const auto events = watcher_.takeEvents();
  if (events.empty()) return step;

  // A burst may bring several events; the program is rebuilt once, and its
  // latency is counted from the earliest of them.
  std::optional<Clock::time_point> firstShaderEvent;
  std::string trigger;
  for (const auto& e : events) {
    if (!containsPath(step.changedFiles, e.path)) step.changedFiles.push_back(e.path);
    if (!e.exists && !containsPath(step.deletedFiles, e.path)) step.deletedFiles.push_back(e.path);
    if (isShaderDependency(e.path)) {
      if (!firstShaderEvent || e.firstSeen < *firstShaderEvent) {
        firstShaderEvent = e.firstSeen;
        trigger = e.path.string();
      }
      if (!step.shaderSaveEnded || e.lastSeen > *step.shaderSaveEnded) step.shaderSaveEnded = e.lastSeen;
    }
    for (TextureSlot slot : {TextureSlot::NormalMap, TextureSlot::LightProbe}) {
      if (!e.exists || !samePath(e.path, scene_.texturePath(slot))) continue;
      if (auto loaded = scene_.reloadTexture(slot); loaded) {
        step.texturesReloaded.push_back(e.path);
      } else {
        step.textureErrors.push_back(loaded.error());
      }
    }
    if (e.exists) reloadUserTextures(e.path, step);
  }
  // A mesh file is written in one go by most tools, but a burst may still
  // bring several events: it is read once, after all of them.
  const bool meshChanged = !scene_.files().mesh.empty() && std::any_of(events.begin(), events.end(), [&](const auto& e) {
    return e.exists && samePath(e.path, scene_.files().mesh);
  });
  if (meshChanged) {
    if (auto loaded = scene_.reloadMesh(); loaded) {
      step.meshReloaded = true;
      step.meshWarnings = scene_.meshWarnings();
    } else {
      step.meshError = loaded.error();
    }
  }
  if (firstShaderEvent && worker_ != nullptr) {
    queueBuild(trigger, *firstShaderEvent, step.shaderSaveEnded);
    step.shaderSaveEnded.reset();  // it goes with the build, when that is taken in
  } else if (firstShaderEvent) {
    const auto before = scene_.shaders().dependencies();
    scene_.shaders().reload(trigger, *firstShaderEvent, BuildCause::Edit);
    step.shadersRebuilt = true;
    if (scene_.shaders().dependencies() != before) updateWatchSet();
    afterBuild(&step);
  }
  return step;
}

void LiveReloader::reloadUserTextures(const std::filesystem::path& changed, ReloadStep& step) {
  std::vector<std::string> names;
  for (const UserTexture* slot : scene_.userTextures().withFiles())
    if (samePath(changed, slot->file)) names.push_back(slot->uniform);
  for (const auto& name : names) {
    if (auto loaded = scene_.reloadUserTexture(name); loaded) {
      step.texturesReloaded.push_back(changed);
    } else {
      step.userTextureErrors.push_back(loaded.error());
    }
  }
}

void LiveReloader::afterBuild(ReloadStep* step) {
  std::vector<std::filesystem::path> before;
  for (const UserTexture* slot : scene_.userTextures().withFiles()) before.push_back(slot->file);
  auto errors = scene_.syncUserTextures();
  if (step != nullptr) step->userTextureErrors.insert(step->userTextureErrors.end(), errors.begin(), errors.end());
  std::vector<std::filesystem::path> after;
  for (const UserTexture* slot : scene_.userTextures().withFiles()) after.push_back(slot->file);
  if (after != before) updateWatchSet();
}

Status LiveReloader::setUserTexture(const std::string& uniform, const std::filesystem::path& file) {
  auto status = scene_.bindUserTexture(uniform, file);
  if (status) updateWatchSet();
  return status;
}

void LiveReloader::clearUserTexture(const std::string& uniform) {
  scene_.clearUserTexture(uniform);
  updateWatchSet();
}

void LiveReloader::setShaderSources(const ProgramSources& sources) {
  dropQueuedBuilds();
  scene_.shaders().setSources(sources);
  scene_.shaders().reload("opened " + sources.vertex.filename().string() + " + " + sources.fragment.filename().string());
  updateWatchSet();
  afterBuild(nullptr);
}

Status LiveReloader::setTextureFile(TextureSlot slot, const std::filesystem::path& file) {
  auto status = scene_.setTextureFile(slot, file);
  if (status) updateWatchSet();
  return status;
}

Status LiveReloader::setMeshFile(const std::filesystem::path& file) {
  auto status = scene_.setMeshFile(file);
  if (status) updateWatchSet();
  return status;
}

void LiveReloader::rebuildNow(const std::string& why) {
  dropQueuedBuilds();
  scene_.shaders().reload(why);
  updateWatchSet();
  afterBuild(nullptr);
}

}  // namespace ps::live
