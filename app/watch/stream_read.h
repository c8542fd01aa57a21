#pragma once
// Inputs that are not files on disk: a pipe (`render default.vert
// <(generate.sh)` passes /dev/fd/63), /dev/stdin, a FIFO made with mkfifo.
// Such a path can be read once and has no size until it ends, so it is read
// here, whole, with a stated size limit and a limit on how long it may stay
// silent: a FIFO that nobody writes to must not hang the program.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>

#include "base/result.h"

namespace ps::live {

// True for a FIFO, a pipe, a socket or a character device (what
// std::filesystem calls neither a regular file nor a directory), after
// following symbolic links (/dev/stdin -> /proc/self/fd/0 -> pipe:[...]).
bool isStream(const std::filesystem::path& path);

struct StreamLimits {
  // Longest wait for the next byte, the first one included: a FIFO with no
  // writer, or a generator that stalls, fails after this long.
  std::chrono::milliseconds silence{10000};
  // More than this is refused; /dev/zero or /dev/urandom would never end.
  std::size_t maxBytes = std::size_t{256} << 20;
};

// Everything until the writer closes its end. Errors name the path and say
// what happened: "... sent nothing for 10 s (is anything writing to it?)",
// "... sent more than 256 MiB", or the system's word for a failed open/read.
Result<std::string> readStream(const std::filesystem::path& path, const StreamLimits& limits = {});

}  // namespace ps::live
