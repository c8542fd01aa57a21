#include "watch/watched_file.h"

#include <algorithm>
#include <system_error>
#include <utility>

namespace ps::live {
namespace fs = std::filesystem;
namespace {

using namespace std::chrono_literals;
// The rules in watched_file.h, in numbers.
constexpr auto kBurstWindow = 250ms;
constexpr int kBurstQuietFactor = 8;
constexpr auto kMaxBurstQuiet = 250ms;
constexpr auto kOpenWriterQuiet = 100ms;
constexpr auto kTransientGrace = 50ms;
constexpr auto kCompletedQuiet = 1ms;

// The directory resolved, or as it is when it does not exist (yet).
fs::path resolvedDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::path resolved = fs::canonical(dir, ec);
  return ec ? dir : resolved;
}

// Where a path resolves to; for a dangling symlink, where it points.
fs::path resolvedTarget(const fs::path& path) {
  std::error_code ec;
  fs::path resolved = fs::canonical(path, ec);
  if (!ec) return resolved;
  if (!fs::is_symlink(path, ec)) return {};
  fs::path target = fs::read_symlink(path, ec);
  if (ec) return {};
  if (target.is_relative()) target = path.parent_path() / target;
  resolved = fs::weakly_canonical(target, ec);
  return ec ? target.lexically_normal() : resolved;
}

}  // namespace

WatchedFile::WatchedFile(fs::path given, fs::path absolute)
    : given_(std::move(given)), absolute_(std::move(absolute)), identity_(absolute_.lexically_normal()) {
  refreshKeys();
}

bool WatchedFile::refreshKeys() {
  fs::path nameKey = absolute_.has_filename() ? resolvedDirectory(absolute_.parent_path()) / absolute_.filename()
                                              : absolute_;
  fs::path targetKey = resolvedTarget(absolute_);
  if (targetKey == nameKey) targetKey.clear();
  const bool changed = nameKey != nameKey_ || targetKey != targetKey_;
  nameKey_ = std::move(nameKey);
  targetKey_ = std::move(targetKey);
  return changed;
}

std::vector<fs::path> WatchedFile::directories() const {
  std::vector<fs::path> dirs;
  if (nameKey_.has_parent_path()) dirs.push_back(nameKey_.parent_path());
  if (targetKey_.has_parent_path() && targetKey_.parent_path() != nameKey_.parent_path())
    dirs.push_back(targetKey_.parent_path());
  return dirs;
}

bool WatchedFile::matches(const fs::path& entry) const {
  return entry == nameKey_ || (!targetKey_.empty() && entry == targetKey_);
}

bool WatchedFile::inDirectory(const fs::path& dir) const {
  return nameKey_.parent_path() == dir || (!targetKey_.empty() && targetKey_.parent_path() == dir);
}

void WatchedFile::noteActivity(Clock::time_point now, Activity activity) {
  if (!pending_) {
    pending_ = true;
    firstSeen_ = now;
  }
  lastActivity_ = now;
  lastRaw_ = now;
  writerOpen_ = activity == Activity::Writing;
  completed_ = activity == Activity::Completed;
  transient_ = false;  // it changed since: a later read must see it missing or empty afresh
}

void WatchedFile::notePolled(const FileSnapshot& seen, Clock::time_point now) {
  if (pending_) return;  // settle() is already reading it
  const bool differs = seen.kind != FileSnapshot::Kind::Unreadable && !seen.sameContent(reported_);
  if (!differs && seen.stable) return;
  noteActivity(now);
  probe_ = seen;
}

WatchedFile::Clock::time_point WatchedFile::deadline(std::chrono::milliseconds debounce, bool coalesceBursts) const {
  std::chrono::milliseconds quiet = completed_ ? std::min(debounce, kCompletedQuiet) : debounce;
  if (coalesceBursts && lastEventAt_ && firstSeen_ - *lastEventAt_ < kBurstWindow) {
    // From the whole debounce even after a close: a second save this soon
    // is a script's or a formatter's, and more may follow.
    std::chrono::milliseconds burst = debounce;
    for (int i = 0; i < burstLevel_ && burst < kMaxBurstQuiet; ++i) burst *= kBurstQuietFactor;
    quiet = std::max(debounce, std::min<std::chrono::milliseconds>(burst, kMaxBurstQuiet));
  }
  if (writerOpen_) quiet = std::max<std::chrono::milliseconds>(quiet, kOpenWriterQuiet);
  const Clock::time_point quietEnds = lastActivity_ + quiet;
  return transient_ ? std::max(quietEnds, transientSince_ + kTransientGrace) : quietEnds;
}

void WatchedFile::restartQuiet(Clock::time_point now, const FileSnapshot& seen) {
  lastActivity_ = now;
  if (probe_) probe_ = seen;
}

std::optional<WatchEvent> WatchedFile::settle(const FileSnapshot& seen, Clock::time_point now) {
  if (!seen.stable || (probe_ && !probe_->sameContent(seen))) {
    restartQuiet(now, seen);
    return std::nullopt;
  }
  const bool missingOrEmpty = !seen.exists() || (seen.kind == FileSnapshot::Kind::Readable && seen.size == 0);
  if (missingOrEmpty && !seen.sameContent(reported_) && (!transient_ || now - transientSince_ < kTransientGrace)) {
    if (!transient_) transientSince_ = now;
    transient_ = true;
    return std::nullopt;
  }
  pending_ = false;
  writerOpen_ = false;
  completed_ = false;
  transient_ = false;
  probe_.reset();
  if (seen.kind == FileSnapshot::Kind::Unreadable || seen.sameContent(reported_)) return std::nullopt;
  return report(seen, now);
}

std::optional<WatchEvent> WatchedFile::report(const FileSnapshot& seen, Clock::time_point now) {
  const bool inBurst = lastEventAt_ && firstSeen_ - *lastEventAt_ < kBurstWindow;
  burstLevel_ = inBurst ? burstLevel_ + 1 : 1;
  lastEventAt_ = now;
  reported_ = seen;
  return WatchEvent{given_, seen.exists(), seen.exists() ? seen.hash : 0, firstSeen_, lastRaw_};
}

}  // namespace ps::live
