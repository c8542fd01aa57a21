#pragma once
// The driver's words for every shader it compiled, kept by us, so that
// Mesa's shader cache can be on.
//
// Why: with the cache on, Mesa skips the compile of a source it has seen and
// returns success with an empty log, so a shader that warned once would
// never warn again (a failed compile is never cached: errors always come
// back). The cache is worth having: on llvmpipe it also keeps the machine
// code of each program, which an undo back to a seen text then does not
// compile again. So each compile's log is filed under a key of the driver
// and the exact text, and a compile that comes back empty gets the log filed
// under its key, if any. One small file per key, written atomically, so
// several windows may share the directory. The window's build thread
// (shader/build_worker.h) and its render thread may both recall at once.
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace ps::live {

class DriverLogMemory {
 public:
  // `dir` need not exist; it is made at the first log worth keeping.
  explicit DriverLogMemory(std::filesystem::path dir) : dir_(std::move(dir)) {}

  // A key for one compile or link: the driver (renderer and version: its
  // words change with it), what was done ("vertex", "link", ...) and every
  // string of text it was given, in order.
  static std::uint64_t key(std::string_view driver, std::string_view what, const std::vector<std::string>& texts);

  // The log to show for a successful compile or link whose driver log was
  // `fresh`: `fresh` itself when it says anything (and then it is filed
  // under `key`), else what was filed under `key`, else nothing. Never fails:
  // a log that cannot be filed is a warning lost on a later cache hit, which
  // lastProblem() names.
  std::string recall(std::uint64_t key, const std::string& fresh);

  // The last file that could not be written or read, in words; empty if none.
  std::string lastProblem() const {
    std::lock_guard lock(mutex_);
    return lastProblem_;
  }
  const std::filesystem::path& directory() const { return dir_; }

 private:
  std::filesystem::path fileFor(std::uint64_t key) const;

  std::filesystem::path dir_;
  mutable std::mutex mutex_;  // guards lastProblem_ and each file's read and write
  std::string lastProblem_;
};

}  // namespace ps::live
