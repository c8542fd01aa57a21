#pragma once
// One file open in the in-app editor, and the rules that keep a user's text
// safe: the buffer knows what it last read from or wrote to disk, so a change
// on disk that is not ours, while the buffer has edits, becomes a conflict
// for the user to settle instead of a silent overwrite either way.
#include <cstdint>
#include <filesystem>
#include <string>

#include "base/result.h"

namespace ps::live {

class EditorBuffer {
 public:
  // Reads the file; a missing file gives an empty, clean buffer so that a
  // save can create it.
  static Result<EditorBuffer> open(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  std::string& text() { return text_; }  // the editor widget edits this in place
  const std::string& text() const { return text_; }
  bool dirty() const;
  bool inConflict() const { return conflict_; }
  // What the disk holds while a conflict waits for an answer.
  const std::string& conflictingDiskText() const { return pendingDisk_; }

  // Atomic save (see atomic_write.h); afterwards the buffer is clean.
  Status save();

  enum class DiskChange { Ours, Reloaded, Conflict, Unchanged };
  // The watcher saw the file change; diskContents is what it holds now.
  // Our own save comes back as Ours; a clean buffer follows the disk.
  DiskChange onDiskChanged(const std::string& diskContents);
  // The two answers of the conflict bar.
  void reloadFromDisk();
  void keepMine();

 private:
  std::filesystem::path path_;
  std::string text_;
  std::string diskText_;     // the last contents read from or written to disk
  std::string pendingDisk_;  // what disk holds while a conflict is open
  bool conflict_ = false;
};

}  // namespace ps::live
