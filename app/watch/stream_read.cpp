#include "watch/stream_read.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ps::live {

namespace {

// Closes the descriptor on every way out of readStream.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string seconds(std::chrono::milliseconds t) {
  const long long ms = t.count();
  return ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms";
}

std::string mebibytes(std::size_t bytes) {
  return bytes % (std::size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace

bool isStream(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return false;
  return !std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status);
}

Result<std::string> readStream(const std::filesystem::path& path, const StreamLimits& limits) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise block until a
  // writer opens it, which may be never; poll() below waits with a limit.
  Descriptor in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (in.fd < 0) return fail("cannot read " + name + ": " + std::strerror(errno));
  std::string data;
  char chunk[65536];
  bool heardFromWriter = false;
  for (;;) {
    pollfd p{in.fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(limits.silence.count()));
    if (ready < 0) {
      if (errno == EINTR) continue;
      return fail("cannot read " + name + ": " + std::strerror(errno));
    }
    if (ready == 0)
      return fail(name + (heardFromWriter ? " stopped sending" : " sent nothing") + " for " + seconds(limits.silence) +
                  (heardFromWriter ? "" : " (is anything writing to it?)"));
    const ssize_t got = ::read(in.fd, chunk, sizeof chunk);
    if (got < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      return fail("cannot read " + name + ": " + std::strerror(errno));
    }
    // poll() reported the FIFO ready, so 0 here is the writer's close, not
    // "no writer yet" (which a non-blocking read also answers with 0).
    if (got == 0) return data;
    heardFromWriter = true;
    if (data.size() + static_cast<std::size_t>(got) > limits.maxBytes)
      return fail(name + " sent more than " + mebibytes(limits.maxBytes) + "; the limit for one input");
    data.append(chunk, static_cast<std::size_t>(got));
  }
}

}  // namespace ps::live
