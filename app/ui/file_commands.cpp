#include "ui/file_commands.h"

#include <imgui.h>

#include <iostream>
#include <system_error>

#include "cli/data_paths.h"
#include "ui/config_files.h"
#include "ui/imgui_compat.h"
#include "ui/item_record.h"
#include "ui/texture_slot.h"
#include "ui/uniforms_panel.h"
#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::ui {

namespace fs = std::filesystem;

namespace {
constexpr const char* kMessagesTitle = "Files###psFileMessages";
constexpr const char* kUseAsStage = "Use it as the scene's %s shader";
}  // namespace

FileCommands::FileCommands(bool userSettings) {
  if (!userSettings) return;
  auto file = configFile("recent.json");
  if (!file) {
    addMessage("Open Recent is not kept: " + file.error());
    return;
  }
  recentFile_ = *file;
  std::string why;
  recent_ = RecentFiles::load(*file, &why);
  if (!why.empty()) addMessage(why);
}

void FileCommands::addMessage(std::string text) {
  std::cerr << "ProgrammableShading: " << text << "\n";
  messages_.push_back(std::move(text));
}

void FileCommands::fillMenuView(const Workspace& ws, MainMenuView& view) const {
  view.recent = recent_.files();
  view.editorHasFile = ws.activeTab && *ws.activeTab < ws.tabs.size();
}

fs::path FileCommands::startFolder(const Workspace& ws) const {
  if (ws.activeTab && *ws.activeTab < ws.tabs.size()) return ws.tabs[*ws.activeTab].buffer.path().parent_path();
  std::error_code ec;
  return fs::current_path(ec);
}

void FileCommands::handle(const MenuAction& action, Workspace& ws) {
  using Kind = MenuAction::Kind;
  switch (action.kind) {
    case Kind::NewVertexShader: startNew(ws, true); break;
    case Kind::NewFragmentShader: startNew(ws, false); break;
    case Kind::Open:
      purpose_ = Purpose::Open;
      dialog_.startOpen(startFolder(ws), kShaderFilter);
      break;
    case Kind::OpenRecent: openInEditor(ws, action.file); break;
    case Kind::OpenObj: {
      purpose_ = Purpose::Mesh;
      const fs::path& now = ws.scene->files().mesh;
      dialog_.startOpen(now.empty() ? startFolder(ws) : now.parent_path(), kMeshFilter);
      break;
    }
    case Kind::ClearRecent:
      recent_.clear();
      saveRecent();
      break;
    case Kind::UseAsVertex:
    case Kind::UseAsFragment:
      if (ws.activeTab && *ws.activeTab < ws.tabs.size())
        useAsStage(ws, ws.tabs[*ws.activeTab].buffer.path(), action.kind == Kind::UseAsVertex);
      break;
    default: break;
  }
}

void FileCommands::startNew(const Workspace& ws, bool vertex) {
  purpose_ = vertex ? Purpose::NewVertex : Purpose::NewFragment;
  SaveAsRequest request;
  request.title = vertex ? "New vertex shader" : "New fragment shader";
  request.suggestedName = vertex ? "my_shader.vert" : "my_shader.frag";
  request.extension = vertex ? ".vert" : ".frag";
  char label[64];
  std::snprintf(label, sizeof label, kUseAsStage, vertex ? "vertex" : "fragment");
  request.checkboxLabel = label;
  dialog_.startSaveAs(startFolder(ws), kShaderFilter, std::move(request));
}

bool FileCommands::openInEditor(Workspace& ws, const fs::path& file) {
  // The editor would take a missing file for a new, empty one; from Open
  // Recent it is one that has gone away, and it leaves the list.
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    addMessage("cannot open " + file.string() + ": it no longer exists");
    recent_.remove(file);
    saveRecent();
    return false;
  }
  std::string why;
  if (!ws.open(file, &why)) {
    addMessage("cannot open " + file.string() + ": " + why);
    return false;
  }
  recent_.add(file);
  saveRecent();
  return true;
}

void FileCommands::useAsStage(Workspace& ws, const fs::path& file, bool vertex) {
  auto next = ws.scene->shaders().sources();
  (vertex ? next.vertex : next.fragment) = file;
  ws.reloader->setShaderSources(next);
  PathField& field = ws.stageFields[vertex ? 0 : 1];
  field.text = file.string();
  field.error.clear();
}

void FileCommands::useAsMesh(Workspace& ws, const fs::path& file) {
  if (auto loaded = ws.reloader->setMeshFile(file); !loaded) {
    addMessage("cannot draw " + file.string() + ": " + loaded.error());
    return;
  }
  ws.mesh = live::MeshKind::Obj;
  ws.meshMessages = ws.scene->meshWarnings();
  ws.meshFailed = false;
}

void FileCommands::createFromTemplate(Workspace& ws, const fs::path& target, bool vertex, bool useAsStage_) {
  const char* name = vertex ? "shaders/templates/new.vert" : "shaders/templates/new.frag";
  auto found = cli::resolveDataPath(name, cli::defaultDataDirs());
  if (!found) {
    addMessage("cannot make the new shader, the template is missing: " + found.error());
    return;
  }
  auto text = live::readTextFile(*found);
  if (!text) {
    addMessage("cannot read the template: " + text.error());
    return;
  }
  if (auto written = live::writeFileAtomically(target, *text); !written) {
    addMessage("cannot write " + target.string() + ": " + written.error());
    return;
  }
  if (openInEditor(ws, target) && useAsStage_) useAsStage(ws, target, vertex);
}

void FileCommands::saveRecent() {
  if (!recentFile_) return;
  if (auto saved = recent_.save(*recentFile_); !saved) addMessage("the recent-files list was not saved: " + saved.error());
}

void FileCommands::queueDrop(std::vector<fs::path> files, float x, float y) {
  drops_.push_back({std::move(files), x, y});
}

void FileCommands::handleDrops(Workspace& ws, const DropTargets& targets) {
  for (const QueuedDrop& drop : drops_) {
    for (const DropStep& step : routeDrop(drop.files, drop.x, drop.y, targets)) {
      switch (step.what) {
        case DropStep::What::OpenInEditor: openInEditor(ws, step.file); break;
        case DropStep::What::SetTexture: loadTextureField(ws, step.textureField, step.file.string()); break;
        case DropStep::What::SetUserTexture: loadUserTexture(ws, step.uniform, step.file.string()); break;
        case DropStep::What::SetMesh: useAsMesh(ws, step.file); break;
        case DropStep::What::Message: addMessage(step.message); break;
      }
    }
  }
  drops_.clear();
}

void FileCommands::browseForStage(const Workspace& ws, bool vertex) {
  purpose_ = vertex ? Purpose::StageVertex : Purpose::StageFragment;
  const auto sources = ws.scene->shaders().sources();
  dialog_.startOpen((vertex ? sources.vertex : sources.fragment).parent_path(), kShaderFilter);
}

void FileCommands::browseForTexture(const Workspace& ws, const std::string& uniform) {
  purpose_ = Purpose::Texture;
  textureUniform_ = uniform;
  const live::UserTexture* slot = ws.scene->userTextures().find(uniform);
  const fs::path now = slot != nullptr && !slot->file.empty() ? slot->file.parent_path()
                                                              : ws.scene->shaders().sources().fragment.parent_path();
  dialog_.startOpen(now.empty() ? startFolder(ws) : now, kImageFilter);
}

void FileCommands::chosen(Workspace& ws, const fs::path& file) {
  switch (purpose_) {
    case Purpose::Open: openInEditor(ws, file); break;
    case Purpose::NewVertex:
    case Purpose::NewFragment: createFromTemplate(ws, file, purpose_ == Purpose::NewVertex, dialog_.checkbox()); break;
    case Purpose::StageVertex:
    case Purpose::StageFragment:
      useAsStage(ws, file, purpose_ == Purpose::StageVertex);
      recent_.add(file);
      saveRecent();
      break;
    case Purpose::Mesh: useAsMesh(ws, file); break;
    case Purpose::Texture: loadUserTexture(ws, textureUniform_, file.string()); break;
  }
}

void FileCommands::draw(Workspace& ws) {
  if (auto file = dialog_.draw()) chosen(ws, *file);
  if (!dialog_.open()) drawMessages();
}

void FileCommands::drawMessages() {
  if (messages_.empty()) return;
  if (!ImGui::IsPopupOpen(kMessagesTitle)) ImGui::OpenPopup(kMessagesTitle);
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize(ImVec2(std::min(vp->WorkSize.x * 0.8f, 34.0f * ImGui::GetFontSize()), 0.0f));
  ImGui::SetNextWindowPos(vp->GetWorkCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kMessagesTitle, nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  for (const std::string& m : messages_) ImGui::TextWrapped("%s", m.c_str());
  if (item::Button("OK") || compat::pressed(compat::Key::Escape) || compat::pressed(compat::Key::Enter)) {
    messages_.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace ps::ui
