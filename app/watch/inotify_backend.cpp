#include "watch/inotify_backend.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ps::live {
namespace {

// IN_CLOSE_WRITE: an in-place save finished (cp, shell >, nano, vim in place).
// IN_MOVED_TO: a temp file was renamed over the name (vim, sed -i, safe write).
// IN_CREATE / IN_DELETE / IN_MOVED_FROM: delete-and-recreate, or the name
//   went away. IN_MODIFY: writes by a process that keeps the file open; it
//   also pushes the debounce back while a writer is still appending.
// IN_ATTRIB: a chmod can make an unreadable file readable.
// IN_DELETE_SELF / IN_MOVE_SELF: the directory itself went away.
constexpr std::uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM | IN_MODIFY |
                                IN_ATTRIB | IN_DELETE_SELF | IN_MOVE_SELF | IN_ONLYDIR;

}  // namespace

InotifyBackend::InotifyBackend() {
  fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) initError_ = std::string("inotify_init1: ") + std::strerror(errno);
}

InotifyBackend::~InotifyBackend() {
  if (fd_ >= 0) ::close(fd_);
}

InotifyBackend::AddOutcome InotifyBackend::add(const std::filesystem::path& dir, std::string& error) {
  if (wdOfDir_.count(dir) != 0) return AddOutcome::Watching;
  if (fd_ < 0) {
    error = initError_;
    return AddOutcome::Failed;
  }
  const int wd = ::inotify_add_watch(fd_, dir.c_str(), kMask);
  if (wd < 0) {
    if (errno == ENOENT || errno == ENOTDIR) return AddOutcome::Missing;
    error = "inotify_add_watch(" + dir.string() + "): " + std::strerror(errno);
    return AddOutcome::Failed;
  }
  wdOfDir_[dir] = wd;
  dirsOfWd_[wd].insert(dir);
  return AddOutcome::Watching;
}

void InotifyBackend::retainOnly(const std::set<std::filesystem::path>& keep) {
  for (auto it = wdOfDir_.begin(); it != wdOfDir_.end();) {
    if (keep.count(it->first) != 0) {
      ++it;
      continue;
    }
    const int wd = it->second;
    auto& dirs = dirsOfWd_[wd];
    dirs.erase(it->first);
    if (dirs.empty()) {
      ::inotify_rm_watch(fd_, wd);
      dirsOfWd_.erase(wd);
    }
    it = wdOfDir_.erase(it);
  }
}

void InotifyBackend::forget(int wd, std::vector<DirectoryEvent>& gone) {
  const auto found = dirsOfWd_.find(wd);
  if (found == dirsOfWd_.end()) return;
  for (const auto& dir : found->second) {
    gone.push_back({DirectoryEvent::Kind::DirectoryGone, dir});
    wdOfDir_.erase(dir);
  }
  dirsOfWd_.erase(found);
}

void InotifyBackend::decode(const char* buffer, std::size_t length, std::vector<DirectoryEvent>& out) {
  std::size_t offset = 0;
  while (offset + sizeof(inotify_event) <= length) {
    inotify_event header;
    std::memcpy(&header, buffer + offset, sizeof header);
    const char* name = buffer + offset + sizeof(inotify_event);
    offset += sizeof(inotify_event) + header.len;
    if (header.mask & IN_Q_OVERFLOW) {
      out.push_back({DirectoryEvent::Kind::Overflow, {}});
    } else if (header.mask & (IN_IGNORED | IN_DELETE_SELF | IN_MOVE_SELF | IN_UNMOUNT)) {
      // The watch is dead (IN_IGNORED) or points somewhere else now.
      if (!(header.mask & IN_IGNORED)) ::inotify_rm_watch(fd_, header.wd);
      forget(header.wd, out);
    } else if (header.len > 0) {
      const auto found = dirsOfWd_.find(header.wd);
      if (found == dirsOfWd_.end()) continue;
      using Kind = DirectoryEvent::Kind;
      const Kind kind = (header.mask & IN_MODIFY)                        ? Kind::EntryWritten
                        : (header.mask & (IN_CLOSE_WRITE | IN_MOVED_TO)) ? Kind::EntryCompleted
                                                                         : Kind::Entry;
      for (const auto& dir : found->second) out.push_back({kind, dir / std::string(name)});
    }
  }
}

std::vector<DirectoryEvent> InotifyBackend::drain() {
  std::vector<DirectoryEvent> events;
  if (fd_ < 0) return events;
  alignas(inotify_event) char buffer[16384];
  for (;;) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    decode(buffer, static_cast<std::size_t>(n), events);
  }
  return events;
}

}  // namespace ps::live
