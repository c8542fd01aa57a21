#pragma once
// What the Open and Save as dialog (ui/file_dialog.h) lists, kept apart from
// its drawing so that tests can check it without ImGui: one folder's
// entries, folders first, each group sorted by name regardless of case,
// files narrowed to a filter's extensions.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "base/result.h"

namespace ps::ui {

struct FileFilter {
  std::string label;                    // as the dialog's combo shows it
  std::vector<std::string> extensions;  // lower case, with the dot; empty: every file
  bool accepts(const std::filesystem::path& file) const;  // compares the extension ignoring case
};

// Shaders, Images, All files: the dialog's choices, in that order.
std::vector<FileFilter> standardFilters();
inline constexpr std::size_t kShaderFilter = 0;
inline constexpr std::size_t kImageFilter = 1;
inline constexpr std::size_t kMeshFilter = 2;
inline constexpr std::size_t kAllFilesFilter = 3;

struct DirEntry {
  std::string name;
  bool directory = false;  // a link to a folder counts as one
  bool symlink = false;
  bool broken = false;     // a link to nothing: listed, but opening it says so
};

struct ListOptions {
  const FileFilter* filter = nullptr;  // null: every file
  bool showHidden = false;             // names starting with a dot
};

// The folder's entries, sorted; an error in words when it cannot be read
// (missing, not a folder, no permission).
Result<std::vector<DirEntry>> listDirectory(const std::filesystem::path& dir, const ListOptions& options);

// For sorting and filtering: the ASCII lower case of text.
std::string lowerCase(std::string text);

}  // namespace ps::ui
