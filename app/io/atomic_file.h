#pragma once
// How writeImage makes a file appear complete or not at all: the data goes
// to a hidden temporary file in the target's directory, which is then
// renamed over the target.
#include <cstdio>
#include <filesystem>
#include <string>

#include "base/image.h"
#include "base/result.h"

namespace ps::io::detail {

// A name no other writer uses: hidden, in the target's directory (so the
// final rename cannot cross file systems), ending in the real extension so
// a writer that goes by the name picks the right format.
std::filesystem::path temporaryPath(const std::filesystem::path& target);

// Flushes and closes a file a codec wrote; a failure of either (a full
// disk shows only here, at the flush) is "write error: <why>".
Status closeWritten(std::FILE* file);

// Moves the finished temporary file to its name. Without overwrite the
// kernel refuses, in the same step, a name that is taken.
Status moveIntoPlace(const std::filesystem::path& tmp, const std::filesystem::path& target, bool overwrite);

// " (the disk is full: N KiB free in DIR)" when that explains a failed
// write of `image`, else empty.
std::string spaceHint(const std::filesystem::path& dir, const ps::Image& image);

}  // namespace ps::io::detail
