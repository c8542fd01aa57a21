#include "watch/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace ps::live {

namespace {

std::string why(const std::filesystem::path& path, const char* what) {
  return "cannot save " + path.string() + ": " + what + ": " + std::strerror(errno);
}

bool writeAll(int fd, std::string_view data) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data.remove_prefix(std::size_t(n));
  }
  return true;
}

}  // namespace

Status writeFileAtomically(const std::filesystem::path& path, std::string_view contents) {
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // A dot-name, so editors and the watcher's directory listing treat it as
  // hidden; the pid keeps two instances apart.
  const auto temp = dir / ("." + path.filename().string() + ".ps-save-" + std::to_string(::getpid()));

  mode_t mode = 0644;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) mode = st.st_mode & 07777;

  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return fail(why(path, "cannot create a temporary file beside it"));
  const bool ok = writeAll(fd, contents) && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
  const std::string failure = ok ? "" : why(path, "writing the temporary file failed");
  if (::close(fd) != 0 && ok) {
    ::unlink(temp.c_str());
    return fail(why(path, "closing the temporary file failed"));
  }
  if (!ok) {
    ::unlink(temp.c_str());
    return fail(failure);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string message = why(path, "renaming the temporary file over it failed");
    ::unlink(temp.c_str());
    return fail(message);
  }
  return {};
}

}  // namespace ps::live
