// IdeApp's objects: the command line's one, or a scene file's, every one
// drawn and polled, and the panels showing the one selected in the Shaders
// panel's object list. With one object the scene-only parts do nothing
// (objects_ is null).
#include <algorithm>
#include <iostream>

#include "cli/data_paths.h"
#include "scene/scene_file.h"
#include "ui/ide_app.h"
#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::ui {

bool IdeApp::pollObjects() {
  bool rebuilt = false;
  std::vector<std::filesystem::path> changed;
  for (std::size_t i = 0; i < reloaders_.size(); ++i) {
    const live::ReloadStep step = reloaders_[i]->poll();
    rebuilt = rebuilt || step.shadersRebuilt;
    changed.insert(changed.end(), step.changedFiles.begin(), step.changedFiles.end());
    // A scene object's image or mesh message names it: the Log shows the
    // selected object's build, but every object's files.
    const std::string who = objects_ == nullptr ? "" : objects_->objects()[i]->where + ": ";
    for (const auto& e : step.textureErrors) ws_.imageErrors.push_back(who + e);
    if (i == selected_ && step.meshReloaded) {
      ws_.meshMessages = step.meshWarnings;
      ws_.meshFailed = false;
    }
    if (!step.meshError.empty()) {
      if (i == selected_) {
        ws_.meshMessages = {step.meshError + " (the last good mesh stays)"};
        ws_.meshFailed = true;
      } else {
        ws_.imageErrors.push_back(who + step.meshError + " (the last good mesh stays)");
      }
    }
    // An image read again clears that object's image errors, not another's.
    if (!step.texturesReloaded.empty() && step.textureErrors.empty())
      std::erase_if(ws_.imageErrors, [&who](const std::string& e) { return e.starts_with(who); });
  }
  if (!changed.empty()) {
    // One file can be watched for several objects (a shared shader).
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    ws_.onFilesChanged(changed);
    framesPending_ = std::max(framesPending_, 2);
    if (objects_ != nullptr && std::find(changed.begin(), changed.end(), objects_->scene().path) != changed.end())
      sceneFileChanged();
  }
  if (objects_ != nullptr) refreshObjectRows();
  return rebuilt;
}

void IdeApp::selectObject(std::size_t index) {
  ws_.selectObject.reset();
  if (objects_ == nullptr || index >= sessions_.size()) return;
  const bool changed = index != selected_ || ws_.objects.empty();
  selected_ = index;
  ws_.selectedObject = index;
  ws_.scene = sessions_[index];
  ws_.reloader = reloaders_[index].get();
  ws_.mesh = objects_->objects()[index]->mesh;
  if (!changed) return;
  // The fields show the selected object's paths: emptied, they fill from
  // its session when next drawn.
  ws_.stageFields = {};
  ws_.textureFields = {};
  ws_.meshMessages = ws_.scene->meshWarnings();
  ws_.meshFailed = false;
  // Its fragment shader in the editor, as at the start: what is edited first.
  ws_.open(ws_.scene->shaders().sources().fragment);
  refreshObjectRows();
  framesPending_ = std::max(framesPending_, 2);
}

void IdeApp::syncObjectMesh() {
  if (objects_ == nullptr) return;
  live::MeshKind& mesh = objects_->objects()[selected_]->mesh;
  if (mesh == ws_.mesh) return;
  mesh = ws_.mesh;
  ++meshChanges_;
}

void IdeApp::refreshObjectRows() {
  const auto& objects = objects_->objects();
  ws_.objects.resize(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& shaders = objects[i]->session.shaders();
    const auto& history = shaders.history();
    ws_.objects[i] = {objects[i]->name, !history.empty() && history.back().ok,
                      shaders.state() == live::ProgramState::Fallback && !shaders.droppedWhy().empty()};
  }
}

glm::mat4 IdeApp::firstModel() const { return objects_ == nullptr ? glm::mat4(1.0f) : objects_->modelAt(0, params_.time); }

std::vector<std::filesystem::path> exampleScenes() {
  // The first data folder that has scenes: the source tree's, or the
  // installed share folder (cli::defaultDataDirs).
  std::vector<std::filesystem::path> out;
  for (const auto& dir : cli::defaultDataDirs()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "scenes", ec))
      if (entry.path().extension() == ".json") out.push_back(entry.path());
    if (!out.empty()) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

void IdeApp::openScene(const std::filesystem::path& file) {
  // Read first: a scene that does not parse is a Log warning, and this
  // window stays as it is.
  if (auto read = scene::loadSceneFile(file); !read) {
    ws_.warnings.push_back(read.error());
    return;
  }
  if (ws_.anyDirty()) {
    sceneAsked_ = file;
    askToQuit_ = true;
    return;
  }
  nextScene_ = file;
}

void IdeApp::sceneFileChanged() {
  // Our own Save scene is no change: the file holds what this window wrote.
  const std::filesystem::path& path = objects_->scene().path;
  auto now = live::readTextFile(path);
  if (now && *now == savedSceneText_) return;
  // Another editor's save: the window opens the scene again, as File >
  // Examples would (asking first about unsaved shader edits). A file that
  // does not parse is a Log warning, and the window stays as it is.
  openScene(path);
}

void IdeApp::saveScene() {
  if (objects_ == nullptr) return;
  const scene::SceneCamera camera =
      scene::sceneCameraOf(camera_.pose(), {camera_.fovY, camera_.nearPlane, camera_.farPlane});
  const scene::SceneFile now = objects_->currentFile(camera);
  // Atomic: an editor or a render reading the file never sees half of it,
  // and a failed write leaves the old file whole.
  const std::string text = scene::sceneFileJson(now);
  if (auto written = live::writeFileAtomically(now.path, text); !written) {
    ws_.warnings.push_back("cannot save the scene: " + written.error());
    std::cerr << "ProgrammableShading: cannot save the scene: " << written.error() << std::endl;
    return;
  }
  savedSceneText_ = text;
  std::cout << "ProgrammableShading: saved the scene to " << now.path.string() << std::endl;
}

}  // namespace ps::ui
