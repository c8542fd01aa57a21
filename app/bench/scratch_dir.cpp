#include "bench/scratch_dir.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

namespace ps::bench {

Result<ScratchDir> ScratchDir::create() {
  std::string pattern = (std::filesystem::temp_directory_path() / "ps-bench-reload-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    return fail("cannot create the directory " + pattern + ": " + std::strerror(errno));
  ScratchDir dir;
  dir.path_ = pattern;
  return dir;
}

ScratchDir::ScratchDir(ScratchDir&& other) noexcept : path_(std::exchange(other.path_, {})) {}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

}  // namespace ps::bench
