#pragma once
// One file open in the in-app editor, and the rules that keep a user's text
// safe: the buffer knows what it last read from or wrote to disk, so a change
// on disk that is not ours, while the buffer has edits, becomes a conflict
// for the user to settle instead of a silent overwrite either way; and a
// save looks at the disk first, so it never writes over a change the watcher
// has not reported yet.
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
  const std::string& text() const { return text_; }
  // The user's edit, as the editor widget holds it now.
  void setText(std::string text) { text_ = std::move(text); }
  bool dirty() const { return text_ != diskText_; }
  bool inConflict() const { return conflict_; }
  // What the disk holds while a conflict waits for an answer.
  const std::string& conflictingDiskText() const { return pendingDisk_; }
  // Counts the times the buffer replaced its text with the disk's, so a
  // widget holding a copy of the text knows when to take it again.
  std::uint64_t diskRevision() const { return diskRevision_; }

  // Writes the text atomically (see atomic_write.h) unless the file changed
  // on disk since the buffer last read or wrote it: then nothing is written,
  // the buffer goes into conflict with what the disk holds, and the error
  // says so. A file deleted on disk is written again.
  Status save();
  // The conflict bar's "Overwrite": writes the text whatever the disk holds.
  Status overwrite();

  enum class DiskChange { Ours, Reloaded, Conflict, Unchanged };
  // The watcher saw the file change; diskContents is what it holds now.
  // Our own save comes back as Ours; a clean buffer follows the disk.
  DiskChange onDiskChanged(const std::string& diskContents);
  // The conflict bar's "Reload from disk": the disk's text replaces ours.
  void reloadFromDisk();

 private:
  void takeDiskText(const std::string& disk);

  std::filesystem::path path_;
  std::string text_;
  std::string diskText_;     // the last contents read from or written to disk
  std::string pendingDisk_;  // what disk holds while a conflict is open
  bool conflict_ = false;
  std::uint64_t diskRevision_ = 0;
};

}  // namespace ps::live
