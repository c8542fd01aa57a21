#pragma once
// One look at a watched file: is it there, can it be read, and what is the
// hash of its bytes. The watcher compares snapshots, never raw events, so a
// file-system event that did not change the content never reaches the app.
#include <cstdint>
#include <filesystem>

namespace ps::live {

struct FileSnapshot {
  enum class Kind {
    Missing,     // no such file (or a path component is not a directory)
    Readable,    // a regular file whose bytes were read; `hash` is valid
    Unreadable,  // present but not readable now (permissions, a directory, I/O error)
  };
  Kind kind = Kind::Missing;
  std::uint64_t hash = 0;
  std::uint64_t size = 0;  // bytes read; valid with `hash`
  // False when the file changed while it was being read (its size, mtime or
  // inode moved, or fewer bytes came than its size said): a writer is still at
  // work, and the caller should look again later instead of trusting `hash`.
  bool stable = true;

  bool exists() const { return kind != Kind::Missing; }
  // Same state for the watcher's purposes: both missing, or both readable
  // with equal hashes. `stable` is not compared.
  bool sameContent(const FileSnapshot& other) const;
};

// Follows symlinks. Never throws; every failure is a Kind.
FileSnapshot snapshotFile(const std::filesystem::path& path);

}  // namespace ps::live
