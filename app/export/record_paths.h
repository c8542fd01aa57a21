#pragma once
// Where the files of a scene record are, as an image tells it and as a
// render from the image finds them. A shared picture should not tell the
// world its maker's name and folders, so by default a path is stored
// relative to the image's folder when the file is beneath it or near it
// (at most two folders up), with the home folder as "~" otherwise. And a
// record is input from a stranger: reading one back, each file is looked
// for next to the image first, then where the record says, and a file that
// lies outside both the image's folder tree and the current folder's (a
// symbolic link leading out counts as outside) is not read unless the user
// allows it.
#include <filesystem>
#include <string>
#include <vector>

#include "base/output_spec.h"
#include "export/scene_record.h"

namespace ps::exporting {

// The path `file` (absolute) is stored as in an image in imageDir (absolute).
std::string storedPath(const std::filesystem::path& file, const std::filesystem::path& imageDir, RecordLevel level,
                       const std::filesystem::path& home);
// The record with every file's path stored for an image in imageDir.
SceneRecord recordForImage(SceneRecord record, const std::filesystem::path& imageDir, RecordLevel level,
                           const std::filesystem::path& home);
// One line for the user: what an image exported at this level tells others.
std::string recordLevelNote(RecordLevel level);

struct FoundFile {
  std::filesystem::path path;  // absolute; empty when no candidate exists
  std::string how;             // "next to the image" or "as recorded"
  bool outside = false;        // outside the image's folder tree and the current folder's
};

// Looks for a recorded file: a relative path against the image's folder,
// then the current folder; "~/..." in the home folder; an absolute path as
// the file of that name next to the image, then as recorded.
FoundFile findRecordedFile(const std::string& stored, const std::filesystem::path& imageDir,
                           const std::filesystem::path& currentDir, const std::filesystem::path& home);

// Whether `file` (after following symbolic links) lies within `root`.
bool isWithin(const std::filesystem::path& file, const std::filesystem::path& root);

}  // namespace ps::exporting
