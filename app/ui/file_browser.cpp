#include "ui/file_browser.h"

#include <system_error>

namespace ps::ui {

namespace fs = std::filesystem;

FileBrowser::FileBrowser(fs::path dir, std::size_t filter) : filter_(filter < filters_.size() ? filter : 0) {
  go(dir);
}

void FileBrowser::go(const fs::path& dir) {
  std::error_code ec;
  fs::path absolute = fs::absolute(dir, ec);
  if (ec) absolute = dir;
  dir_ = absolute.lexically_normal();
  // "/a/b/" normalises to "/a/b/"; the trailing slash would make
  // parent_path() return the folder itself.
  if (dir_.has_parent_path() && !dir_.has_filename()) dir_ = dir_.parent_path();
  refresh();
}

void FileBrowser::up() { go(dir_.parent_path()); }

void FileBrowser::refresh() {
  auto listed = listDirectory(dir_, {&filters_[filter_], showHidden_});
  if (listed) {
    entries_ = std::move(*listed);
    error_.clear();
  } else {
    entries_.clear();
    error_ = listed.error();
  }
}

void FileBrowser::setFilter(std::size_t index) {
  if (index >= filters_.size() || index == filter_) return;
  filter_ = index;
  refresh();
}

void FileBrowser::setShowHidden(bool show) {
  if (show == showHidden_) return;
  showHidden_ = show;
  refresh();
}

std::optional<fs::path> FileBrowser::enter(const std::string& typed) {
  if (typed.empty()) {
    error_ = "type a file or folder name";
    return std::nullopt;
  }
  const fs::path target = (dir_ / typed).lexically_normal();  // an absolute typed path replaces dir_
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::is_directory(status)) {
    go(target);
    return std::nullopt;
  }
  if (fs::is_regular_file(status)) return target;
  error_ = fs::exists(status) ? target.string() + " is not a regular file" : "there is no file or folder " + target.string();
  return std::nullopt;
}

std::optional<fs::path> FileBrowser::activate(const DirEntry& entry) {
  if (entry.broken) {
    error_ = entry.name + " is a link to something that does not exist";
    return std::nullopt;
  }
  if (entry.directory) {
    go(dir_ / entry.name);
    return std::nullopt;
  }
  return dir_ / entry.name;
}

Result<fs::path> saveTarget(const fs::path& dir, const std::string& name, const std::string& extension) {
  if (name.empty()) return fail("type a name for the new file");
  fs::path target = (dir / name).lexically_normal();
  if (!target.has_filename()) return fail(name + " names a folder, not a file");
  if (!target.has_extension()) target += extension;
  std::error_code ec;
  if (fs::is_directory(target, ec)) return fail(target.string() + " is a folder");
  if (!fs::is_directory(target.parent_path(), ec)) return fail("there is no folder " + target.parent_path().string());
  return target;
}

}  // namespace ps::ui
