#include "watch/file_snapshot.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "watch/content_hash.h"

namespace ps::live {
namespace {

bool sameFileVersion(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino && a.st_size == b.st_size &&
         a.st_mtim.tv_sec == b.st_mtim.tv_sec && a.st_mtim.tv_nsec == b.st_mtim.tv_nsec;
}

// Reads until end of file; false on a read error.
bool readAll(int fd, std::string& bytes) {
  char buffer[16384];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) return true;
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

bool FileSnapshot::sameContent(const FileSnapshot& other) const {
  if (kind != other.kind) return false;
  return kind != Kind::Readable || hash == other.hash;
}

FileSnapshot snapshotFile(const std::filesystem::path& path) {
  FileSnapshot snapshot;
  if (path.empty()) return snapshot;
  const Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK)};
  if (file.fd < 0) {
    const bool missing = errno == ENOENT || errno == ENOTDIR || errno == ELOOP || errno == ENAMETOOLONG;
    snapshot.kind = missing ? FileSnapshot::Kind::Missing : FileSnapshot::Kind::Unreadable;
    return snapshot;
  }
  struct stat before {};
  if (::fstat(file.fd, &before) != 0 || !S_ISREG(before.st_mode)) {
    snapshot.kind = FileSnapshot::Kind::Unreadable;
    return snapshot;
  }
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(before.st_size));
  if (!readAll(file.fd, bytes)) {
    snapshot.kind = FileSnapshot::Kind::Unreadable;
    return snapshot;
  }
  snapshot.kind = FileSnapshot::Kind::Readable;
  snapshot.hash = contentHash(bytes);
  snapshot.size = bytes.size();
  // A writer that is still truncating and appending, or a rename that put a
  // new file at the path while we read the old one, shows up here.
  struct stat after {};
  struct stat atPath {};
  snapshot.stable = ::fstat(file.fd, &after) == 0 && sameFileVersion(before, after) &&
                    static_cast<off_t>(bytes.size()) == after.st_size && ::stat(path.c_str(), &atPath) == 0 &&
                    sameFileVersion(after, atPath);
  return snapshot;
}

}  // namespace ps::live
