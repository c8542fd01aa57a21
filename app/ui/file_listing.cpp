#include "ui/file_listing.h"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace ps::ui {

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

bool FileFilter::accepts(const std::filesystem::path& file) const {
  if (extensions.empty()) return true;
  const std::string ext = lowerCase(file.extension().string());
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

std::vector<FileFilter> standardFilters() {
  return {{"Shaders: .vert .frag .glsl", {".vert", ".frag", ".glsl"}},
          {"Images: .png .jpg .jpeg .exr .hdr .tif .tiff", {".png", ".jpg", ".jpeg", ".exr", ".hdr", ".tif", ".tiff"}},
          {"Meshes: .obj", {".obj"}},
          {"All files", {}}};
}

namespace {

std::string whyUnreadable(const std::filesystem::path& dir, const std::error_code& ec) {
  return "cannot read the folder " + dir.string() + ": " + ec.message();
}

// Sorted as a file manager does: folders, then files; "b" after "A".
bool listedBefore(const DirEntry& a, const DirEntry& b) {
  if (a.directory != b.directory) return a.directory;
  const std::string la = lowerCase(a.name), lb = lowerCase(b.name);
  return la != lb ? la < lb : a.name < b.name;
}

}  // namespace

Result<std::vector<DirEntry>> listDirectory(const std::filesystem::path& dir, const ListOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(dir, ec);
  if (ec || !fs::exists(status)) return fail("there is no folder " + dir.string());
  if (!fs::is_directory(status)) return fail(dir.string() + " is not a folder");
  fs::directory_iterator it(dir, ec);
  if (ec) return fail(whyUnreadable(dir, ec));
  std::vector<DirEntry> entries;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    if (ec) return fail(whyUnreadable(dir, ec));
    DirEntry e;
    e.name = it->path().filename().string();
    if (!options.showHidden && !e.name.empty() && e.name.front() == '.') continue;
    std::error_code entryEc;
    e.symlink = it->is_symlink(entryEc);
    const auto target = fs::status(it->path(), entryEc);  // follows links
    e.broken = e.symlink && (entryEc || !fs::exists(target));
    e.directory = !e.broken && fs::is_directory(target);
    if (!e.directory && options.filter && !options.filter->accepts(e.name)) continue;
    entries.push_back(std::move(e));
  }
  if (ec) return fail(whyUnreadable(dir, ec));
  std::sort(entries.begin(), entries.end(), listedBefore);
  return entries;
}

}  // namespace ps::ui
