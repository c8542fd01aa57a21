#pragma once
// inotify on directories, not on files. Editors that save by writing a temp
// file and renaming it (vim, sed -i, JetBrains' safe write) replace the inode,
// and a watch on the old inode would go silent after the first save; a watch
// on the directory sees every name that is created, moved in, written or
// deleted there, whatever inode it points to.
//
// Used only by the watcher thread and, under the watcher's lock, by watch().
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace ps::live {

struct DirectoryEvent {
  enum class Kind {
    Entry,           // `path` (a directory entry) was created, moved away, deleted or chmod-ed
    EntryCompleted,  // `path` was closed after writing (IN_CLOSE_WRITE) or renamed into place (IN_MOVED_TO)
    EntryWritten,    // `path` was written to by a process that still has it open (IN_MODIFY)
    DirectoryGone,  // `path` is a watched directory that was deleted or moved away
    Overflow,       // the kernel dropped events; anything may have changed
  };
  Kind kind = Kind::Entry;
  std::filesystem::path path;
};

class InotifyBackend {
 public:
  InotifyBackend();  // never throws; see ok()
  ~InotifyBackend();
  InotifyBackend(const InotifyBackend&) = delete;
  InotifyBackend& operator=(const InotifyBackend&) = delete;

  bool ok() const { return fd_ >= 0; }
  const std::string& initError() const { return initError_; }
  int fd() const { return fd_; }

  enum class AddOutcome {
    Watching,  // (already) watched
    Missing,   // the directory does not exist (yet): not inotify's fault
    Failed,    // inotify refused (watch limit, permissions, file system without inotify)
  };
  // `dir` must be canonical: events are reported under this path. Idempotent.
  AddOutcome add(const std::filesystem::path& dir, std::string& error);
  bool watching(const std::filesystem::path& dir) const { return wdOfDir_.count(dir) != 0; }
  // Removes every watch whose directory is not in `keep`.
  void retainOnly(const std::set<std::filesystem::path>& keep);
  // Everything queued so far; returns at once when there is nothing.
  std::vector<DirectoryEvent> drain();

 private:
  void forget(int wd, std::vector<DirectoryEvent>& gone);
  void decode(const char* buffer, std::size_t length, std::vector<DirectoryEvent>& out);

  int fd_ = -1;
  std::string initError_;
  // Two paths to one directory (a bind mount) share a watch descriptor.
  std::map<int, std::set<std::filesystem::path>> dirsOfWd_;
  std::map<std::filesystem::path, int> wdOfDir_;
};

}  // namespace ps::live
