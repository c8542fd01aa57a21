#include "export/record_paths.h"

#include <algorithm>

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

// How many ".." a relative path starts with; -1 when it leaves the root
// some other way (a different drive, an absolute result).
int levelsUp(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute()) return -1;
  int up = 0;
  for (const auto& part : relative) {
    if (part == "..") ++up;
    else break;
  }
  return up;
}

// A relative path that stays inside: no ".." at its start and none later.
bool staysInside(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute()) return false;
  return std::none_of(relative.begin(), relative.end(), [](const fs::path& part) { return part == ".."; });
}

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

}  // namespace

std::string storedPath(const fs::path& file, const fs::path& imageDir, RecordLevel level, const fs::path& home) {
  if (level != RecordLevel::Relative) return file.string();
  const fs::path fromImage = file.lexically_normal().lexically_relative(imageDir.lexically_normal());
  if (const int up = levelsUp(fromImage); up >= 0 && up <= 2) return fromImage.string();
  if (!home.empty()) {
    const fs::path fromHome = file.lexically_normal().lexically_relative(home.lexically_normal());
    if (staysInside(fromHome)) return "~/" + fromHome.string();
  }
  return file.string();  // a system file (/usr/share/...) says nothing about its user
}

SceneRecord recordForImage(SceneRecord record, const fs::path& imageDir, RecordLevel level, const fs::path& home) {
  for (FileRecord& file : record.files) file.path = storedPath(file.path, imageDir, level, home);
  return record;
}

std::string recordLevelNote(RecordLevel level) {
  switch (level) {
    case RecordLevel::Full:
      return "The image's record names every file by its full path, which can show your user name and folders.";
    case RecordLevel::Relative:
      return "The image's record names files relative to the image, or to your home folder as ~: no user name or "
             "folder above them.";
    case RecordLevel::None:
      return "The image carries no record: nothing about its files, and render --from-image cannot remake it.";
  }
  return {};
}

bool isWithin(const fs::path& file, const fs::path& root) {
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(file, ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec) return false;
  return staysInside(f.lexically_relative(r)) || f == r;
}

FoundFile findRecordedFile(const std::string& stored, const fs::path& imageDir, const fs::path& currentDir,
                           const fs::path& home) {
  std::vector<std::pair<fs::path, const char*>> candidates;
  const fs::path recorded(stored);
  if (stored.rfind("~/", 0) == 0) {
    candidates.emplace_back(home / stored.substr(2), "as recorded, in the home folder");
  } else if (recorded.is_relative()) {
    candidates.emplace_back(imageDir / recorded, "next to the image");
    candidates.emplace_back(currentDir / recorded, "as recorded, from the current folder");
  } else {
    candidates.emplace_back(imageDir / recorded.filename(), "next to the image");
    candidates.emplace_back(recorded, "as recorded");
  }
  FoundFile found;
  for (const auto& [path, how] : candidates) {
    if (!present(path)) continue;
    found.path = path.lexically_normal();
    found.how = how;
    break;
  }
  if (found.path.empty()) return found;
  found.outside = !isWithin(found.path, imageDir) && !isWithin(found.path, currentDir);
  return found;
}

}  // namespace ps::exporting
