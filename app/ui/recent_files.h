#pragma once
// File > Open Recent: the last files opened, newest first, at most kMax,
// kept as JSON ({"recent": ["/abs/path", ...]}) in recent.json of the
// config folder. A missing file is an empty list; a corrupt one is an empty
// list and a message, never a reason not to start.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "base/result.h"

namespace ps::ui {

class RecentFiles {
 public:
  static constexpr std::size_t kMax = 10;

  // *message: why the file was not used, or left empty.
  static RecentFiles load(const std::filesystem::path& file, std::string* message);
  // Written through a temporary file and a rename, so a crash mid-write
  // leaves the old list.
  Status save(const std::filesystem::path& file) const;

  static RecentFiles fromJson(const std::string& text, std::string* message);
  std::string toJson() const;

  // Moves file (made absolute) to the front; the oldest beyond kMax go.
  void add(const std::filesystem::path& file);
  void remove(const std::filesystem::path& file);
  void clear() { files_.clear(); }
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  std::vector<std::filesystem::path> files_;
};

}  // namespace ps::ui
