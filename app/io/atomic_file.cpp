#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <system_error>
#include <thread>

namespace ps::io::detail {

namespace fs = std::filesystem;

fs::path temporaryPath(const fs::path& target) {
  const auto stamp = std::uint64_t(std::chrono::steady_clock::now().time_since_epoch().count());
  std::uint64_t n = stamp ^ std::hash<std::thread::id>{}(std::this_thread::get_id());
  fs::path candidate;
  std::error_code ec;  // an unreadable directory shows up when writing, with a better message
  do {
    const std::string name = "." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(n++) + target.extension().string();
    candidate = target.parent_path() / name;
  } while (fs::exists(candidate, ec));
  return candidate;
}

// Where the file system lacks RENAME_NOREPLACE, link() gives the same
// guarantee: it too refuses a name that is taken.
Status moveIntoPlace(const fs::path& tmp, const fs::path& target, bool overwrite) {
  if (overwrite) {
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) return fail(ec.message());
    return {};
  }
  if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) == 0) return {};
  int error = errno;
  if (error == EINVAL || error == ENOSYS || error == ENOTSUP) {
    if (::link(tmp.c_str(), target.c_str()) == 0) {
      ::unlink(tmp.c_str());
      return {};
    }
    error = errno;
  }
  if (error == EEXIST) return fail(target.string() + " already exists");
  return fail(std::strerror(error));
}

// A full disk shows as a failed write of pixel data that names the
// temporary file; say what the user can act on when space is the cause.
// Uncompressed size is the most the file could need.
std::string spaceHint(const fs::path& dir, const ps::Image& image) {
  std::error_code ec;
  const fs::space_info space = fs::space(dir, ec);
  const double needed = double(image.pixels.size()) * sizeof(float);
  if (ec || double(space.available) >= needed) return {};
  return " (the disk is full: " + std::to_string(space.available / 1024) + " KiB free in " + dir.string() + ")";
}

Status closeWritten(std::FILE* file) {
  const bool flushed = std::fflush(file) == 0 && std::ferror(file) == 0;
  const int error = errno;
  if (std::fclose(file) != 0 || !flushed)
    return fail(std::string("write error: ") + std::strerror(flushed ? errno : error));
  return {};
}

}  // namespace ps::io::detail
