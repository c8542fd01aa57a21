#include "ui/workspace.h"

#include <algorithm>

#include "ui/diff_view.h"
#include "watch/text_file.h"

namespace ps::ui {

namespace {
bool samePath(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  return a == b || std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}
}  // namespace

EditorTab::EditorTab(live::EditorBuffer b) : buffer(std::move(b)) { editor.follow(buffer); }
EditorTab::~EditorTab() = default;
EditorTab::EditorTab(EditorTab&&) noexcept = default;
EditorTab& EditorTab::operator=(EditorTab&&) noexcept = default;

EditorTab* Workspace::open(const std::filesystem::path& file, std::string* error) {
  for (std::size_t i = 0; i < tabs.size(); ++i) {
    if (samePath(tabs[i].buffer.path(), file)) {
      selectTab = i;
      return &tabs[i];
    }
  }
  auto buffer = live::EditorBuffer::open(file);
  if (!buffer) {
    if (error) *error = buffer.error();
    return nullptr;
  }
  tabs.emplace_back(std::move(*buffer));
  // The editor learns of outside changes through the same watcher as the build.
  reloader->watchExtra(file);
  selectTab = tabs.size() - 1;
  return &tabs.back();
}

EditorTab* Workspace::openAt(const std::filesystem::path& file, int line, int column, std::string* error) {
  EditorTab* tab = open(file, error);
  if (tab != nullptr && line > 0) tab->editor.goTo(line, column);
  return tab;
}

void Workspace::close(std::size_t index) {
  if (index >= tabs.size()) return;
  tabs.erase(tabs.begin() + std::ptrdiff_t(index));
  // The indices after it moved down by one.
  const auto shift = [index](std::optional<std::size_t>& i) {
    if (!i) return;
    if (*i == index) i.reset();
    else if (*i > index) --*i;
  };
  shift(activeTab);
  shift(selectTab);
  shift(closingTab);
}

void Workspace::onFilesChanged(const std::vector<std::filesystem::path>& changed) {
  for (auto& tab : tabs) {
    const bool mine = std::any_of(changed.begin(), changed.end(),
                                  [&](const std::filesystem::path& p) { return samePath(p, tab.buffer.path()); });
    if (!mine) continue;
    std::error_code ec;
    if (!std::filesystem::exists(tab.buffer.path(), ec)) {
      tab.deletedOnDisk = true;
      tab.message = "deleted on disk; Save writes it again";
      continue;
    }
    auto text = live::readTextFile(tab.buffer.path());
    if (!text) {
      tab.message = text.error();
      continue;
    }
    tab.deletedOnDisk = false;
    tab.message.clear();
    tab.buffer.onDiskChanged(*text);
    tab.editor.follow(tab.buffer);
  }
}

bool Workspace::anyDirty() const {
  return std::any_of(tabs.begin(), tabs.end(), [](const EditorTab& t) { return t.buffer.dirty(); });
}

bool Workspace::save(EditorTab& tab) {
  auto saved = tab.buffer.save();
  tab.message = saved ? "" : saved.error();
  if (saved) tab.deletedOnDisk = false;
  tab.editor.follow(tab.buffer);  // a clean buffer's save may have taken the disk's text
  return saved.ok();
}

bool Workspace::saveAll() {
  bool ok = true;
  for (auto& tab : tabs) {
    if (tab.buffer.dirty() && !save(tab)) ok = false;
  }
  return ok;
}

}  // namespace ps::ui
