#pragma once
// A directory of the benchmark's own under the system's temp directory,
// removed with everything in it when the object goes.
#include <filesystem>

#include "base/result.h"

namespace ps::bench {

class ScratchDir {
 public:
  static Result<ScratchDir> create();
  ScratchDir(ScratchDir&& other) noexcept;
  ScratchDir& operator=(ScratchDir&&) = delete;
  ~ScratchDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  ScratchDir() = default;
  std::filesystem::path path_;
};

}  // namespace ps::bench
