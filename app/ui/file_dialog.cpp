#include "ui/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <system_error>

#include "ui/imgui_compat.h"
#include "ui/item_record.h"

namespace ps::ui {

namespace fs = std::filesystem;

namespace {
constexpr const char* kDialogId = "###psFileDialog";  // one popup for both modes
constexpr const char* kReplaceTitle = "Replace file?###psReplaceFile";
const ImVec4 kErrorColour(1.0f, 0.45f, 0.45f, 1.0f);

std::string entryLabel(const DirEntry& e) {
  std::string label = e.name;
  if (e.directory) label += "/";
  if (e.broken) label += "  (broken link)";
  else if (e.symlink) label += "  (link)";
  return label;
}
}  // namespace

void FileDialog::startOpen(const fs::path& dir, std::size_t filter) {
  browser_.emplace(dir, filter);
  saveAs_.reset();
  pathText_ = browser_->dir().string();
  nameText_.clear();
  selected_.clear();
  replaceAsked_.reset();
  openRequested_ = true;
  cancelled_ = false;
}

void FileDialog::startSaveAs(const fs::path& dir, std::size_t filter, SaveAsRequest request) {
  startOpen(dir, filter);
  nameText_ = request.suggestedName;
  checkbox_ = request.checkbox;
  saveAs_ = std::move(request);
}

void FileDialog::close() {
  browser_.reset();
  replaceAsked_.reset();
}

std::optional<fs::path> FileDialog::draw() {
  if (!browser_) return std::nullopt;
  const std::string title = (saveAs_ ? saveAs_->title : std::string("Open file")) + kDialogId;
  if (openRequested_) {
    ImGui::OpenPopup(title.c_str());
    openRequested_ = false;
  }
  // At most 90% of the window each way, so that the buttons stay on screen
  // in a small window and at a large UI scale; the user may resize it.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize(ImVec2(std::min(vp->WorkSize.x * 0.9f, 48.0f * em), std::min(vp->WorkSize.y * 0.9f, 32.0f * em)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(vp->GetWorkCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(vp->WorkSize.x, 16.0f * em), std::min(vp->WorkSize.y, 12.0f * em)),
                                      vp->WorkSize);
  ImGui::SetNextWindowBgAlpha(1.0f);  // the panels behind would show through the list
  bool keepOpen = true;
  if (!ImGui::BeginPopupModal(title.c_str(), &keepOpen, ImGuiWindowFlags_NoSavedSettings)) {
    close();  // closed by its title bar's button, or by another popup
    return std::nullopt;
  }
  // Read before the body: Escape in the replace question closes only that.
  const bool escape = !replaceAsked_ && compat::pressed(compat::Key::Escape);
  auto chosen = drawBody();
  const bool done = chosen.has_value() || cancelled_ || escape;
  if (done) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  if (done) {
    cancelled_ = false;
    close();
  }
  return chosen;
}

std::optional<fs::path> FileDialog::drawBody() {
  drawTopRow();
  if (!browser_->error().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColour);
    ImGui::TextWrapped("%s", browser_->error().c_str());
    ImGui::PopStyleColor();
  }
  const float row = ImGui::GetFrameHeightWithSpacing();
  const int footerRows = !saveAs_ ? 1 : saveAs_->checkboxLabel.empty() ? 2 : 3;
  if (auto chosen = drawListing(row * float(footerRows) + ImGui::GetStyle().ItemSpacing.y)) return chosen;
  if (auto chosen = drawFooter()) return chosen;
  return drawReplaceQuestion();
}

void FileDialog::drawTopRow() {
  FileBrowser& b = *browser_;
  ImGui::BeginDisabled(b.dir() == b.dir().root_path());
  if (item::Button("Up")) {
    b.up();
    pathText_ = b.dir().string();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (item::InputText("##path", &pathText_, ImGuiInputTextFlags_EnterReturnsTrue)) {
    if (auto file = b.enter(pathText_)) {
      b.go(file->parent_path());
      selected_ = file->filename().string();
      if (saveAs_) nameText_ = selected_;
    }
    if (b.error().empty()) pathText_ = b.dir().string();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Type a folder or a file and press Enter");
  // The filter and the hidden-files switch share a row where they fit.
  const auto& filters = b.filters();
  const float comboWidth = std::min(ImGui::GetContentRegionAvail().x, 22.0f * ImGui::GetFontSize());
  ImGui::SetNextItemWidth(comboWidth);
  if (item::BeginCombo("##filter", filters[b.filterIndex()].label.c_str())) {
    for (std::size_t i = 0; i < filters.size(); ++i) {
      if (item::Selectable(filters[i].label.c_str(), i == b.filterIndex())) b.setFilter(i);
    }
    ImGui::EndCombo();
  }
  const char* hiddenLabel = "Show hidden files";
  const float checkboxWidth = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
                              ImGui::CalcTextSize(hiddenLabel).x;
  if (ImGui::GetContentRegionAvail().x - comboWidth - ImGui::GetStyle().ItemSpacing.x >= checkboxWidth)
    ImGui::SameLine();
  bool hidden = b.showHidden();
  if (item::Checkbox(hiddenLabel, &hidden)) b.setShowHidden(hidden);
}

std::optional<fs::path> FileDialog::drawListing(float footerHeight) {
  FileBrowser& b = *browser_;
  std::optional<fs::path> chosen;
  ImGui::BeginChild("##entries", ImVec2(0.0f, -footerHeight), true,
                    ImGuiWindowFlags_HorizontalScrollbar);
  const ImGuiSelectableFlags flags = ImGuiSelectableFlags_AllowDoubleClick;
  bool navigated = false;
  if (b.dir() != b.dir().root_path() && item::Selectable("../", false, flags) &&
      ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    b.up();
    navigated = true;
  }
  for (std::size_t i = 0; !navigated && i < b.entries().size(); ++i) {
    const DirEntry entry = b.entries()[i];  // a copy: activating a folder replaces the list
    if (!item::Selectable(entryLabel(entry).c_str(), selected_ == entry.name, flags)) continue;
    selected_ = entry.name;
    if (saveAs_ && !entry.directory) nameText_ = entry.name;
    if (!ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) continue;
    const auto file = b.activate(entry);
    navigated = entry.directory;
    if (file && !saveAs_) chosen = file;
    if (file && saveAs_) chosen = confirmSave();
  }
  if (b.entries().empty() && b.error().empty()) ImGui::TextDisabled("(no %s here)", b.filterIndex() == kAllFilesFilter ? "files" : "matching files");
  ImGui::EndChild();
  if (navigated) {
    pathText_ = b.dir().string();
    selected_.clear();
  }
  return chosen;
}

std::optional<fs::path> FileDialog::drawFooter() {
  FileBrowser& b = *browser_;
  std::optional<fs::path> chosen;
  bool confirm = false;
  if (saveAs_) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextUnformatted("File name");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-FLT_MIN);
    confirm |= item::InputText("##name", &nameText_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (!saveAs_->checkboxLabel.empty()) item::Checkbox(saveAs_->checkboxLabel.c_str(), &checkbox_);
  }
  confirm |= item::Button(saveAs_ ? "Save" : "Open");
  ImGui::SameLine();
  if (item::Button("Cancel")) cancelled_ = true;
  if (!confirm) return std::nullopt;
  if (saveAs_) return confirmSave();
  // Open: the selected entry, else what the path field names.
  for (const DirEntry& e : b.entries()) {
    if (e.name != selected_) continue;
    chosen = b.activate(e);
    if (!chosen) pathText_ = b.dir().string();
    return chosen;
  }
  if (fs::path(pathText_) != b.dir()) {
    chosen = b.enter(pathText_);
    if (b.error().empty()) pathText_ = b.dir().string();
    return chosen;
  }
  b.setError("choose a file first: click one in the list, or type its name above");
  return std::nullopt;
}

std::optional<fs::path> FileDialog::confirmSave() {
  auto target = saveTarget(browser_->dir(), nameText_, saveAs_->extension);
  if (!target) {
    browser_->setError(target.error());
    return std::nullopt;
  }
  std::error_code ec;
  if (!fs::exists(*target, ec)) return *target;
  replaceAsked_ = *target;
  ImGui::OpenPopup(kReplaceTitle);
  return std::nullopt;
}

std::optional<fs::path> FileDialog::drawReplaceQuestion() {
  if (!replaceAsked_) return std::nullopt;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowSize(ImVec2(std::min(vp->WorkSize.x * 0.8f, 30.0f * ImGui::GetFontSize()), 0.0f));
  ImGui::SetNextWindowPos(vp->GetWorkCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  std::optional<fs::path> chosen;
  if (ImGui::BeginPopupModal(kReplaceTitle, nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::TextWrapped("%s already exists. Replace it with the new file?", replaceAsked_->string().c_str());
    if (item::Button("Replace")) {
      chosen = replaceAsked_;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (item::Button("Keep it") || compat::pressed(compat::Key::Escape)) {
      replaceAsked_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  return chosen;
}

}  // namespace ps::ui
