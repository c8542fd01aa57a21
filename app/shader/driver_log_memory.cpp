#include "shader/driver_log_memory.h"

#include <cstdio>
#include <system_error>

#include "watch/atomic_write.h"
#include "watch/content_hash.h"
#include "watch/text_file.h"

namespace ps::live {

std::uint64_t DriverLogMemory::key(std::string_view driver, std::string_view what,
                                   const std::vector<std::string>& texts) {
  // Each part's length goes in with it, so no two different lists of
  // strings run together into the same bytes.
  std::string bytes;
  const auto add = [&bytes](std::string_view part) {
    bytes += std::to_string(part.size());
    bytes += ':';
    bytes += part;
  };
  add(driver);
  add(what);
  for (const std::string& text : texts) add(text);
  return contentHash(bytes);
}

std::filesystem::path DriverLogMemory::fileFor(std::uint64_t key) const {
  char name[24];
  std::snprintf(name, sizeof name, "%016llx.log", static_cast<unsigned long long>(key));
  return dir_ / name;
}

std::string DriverLogMemory::recall(std::uint64_t key, const std::string& fresh) {
  std::lock_guard lock(mutex_);
  const std::filesystem::path file = fileFor(key);
  std::error_code ec;
  if (!fresh.empty()) {
    // The same words are filed already on every compile after the first.
    if (auto filed = readTextFile(file); filed && *filed == fresh) return fresh;
    std::filesystem::create_directories(dir_, ec);
    if (ec) {
      lastProblem_ = "cannot make " + dir_.string() + ": " + ec.message();
    } else if (auto written = writeFileAtomically(file, fresh); !written) {
      lastProblem_ = written.error();
    }
    return fresh;
  }
  if (!std::filesystem::exists(file, ec)) return {};
  auto filed = readTextFile(file);
  if (!filed) {
    lastProblem_ = filed.error();
    return {};
  }
  return *filed;
}

}  // namespace ps::live
