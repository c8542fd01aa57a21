#include "watch/watcher_core.h"

#include <algorithm>
#include <set>

namespace ps::live {
namespace fs = std::filesystem;
namespace {

using namespace std::chrono_literals;
// Polling when inotify is unavailable, and retrying files whose directory is
// missing: fast enough to feel live, slow enough to cost nothing.
constexpr auto kFallbackPoll = 250ms;

std::string describePolling(std::chrono::milliseconds every, const std::string& why) {
  return "polling every " + std::to_string(every.count()) + " ms (" + why + ")";
}

}  // namespace

WatcherCore::WatcherCore(std::chrono::milliseconds debounce, std::optional<std::chrono::milliseconds> pollInterval,
                         bool coalesceBursts)
    : debounce_(std::max<std::chrono::milliseconds>(debounce, 0ms)),
      coalesceBursts_(coalesceBursts),
      pollEvery_(kFallbackPoll) {
  if (pollInterval) {
    pollEvery_ = std::max<std::chrono::milliseconds>(*pollInterval, 1ms);
    mode_ = WatchMode::Polling;
    description_ = describePolling(pollEvery_, "requested");
  } else if (!inotify_.ok()) {
    mode_ = WatchMode::Polling;
    description_ = describePolling(pollEvery_, "inotify unavailable: " + inotify_.initError());
  }
}

WatcherCore::Entry* WatcherCore::find(const fs::path& absolute) {
  const fs::path identity = absolute.lexically_normal();
  for (auto& entry : files_)
    if (entry.file.identity() == identity) return &entry;
  return nullptr;
}

void WatcherCore::add(const std::vector<Request>& requests) {
  const std::size_t first = files_.size();
  for (const auto& [given, absolute] : requests) {
    if (find(absolute) == nullptr) files_.push_back(Entry{WatchedFile(given, absolute)});
  }
  if (files_.size() == first) return;
  reconcile(Clock::now());
  for (std::size_t i = first; i < files_.size(); ++i)
    files_[i].file.setBaseline(snapshotFile(files_[i].file.absolute()));
}

void WatcherCore::dropQueued(const fs::path& given) {
  std::erase_if(queue_, [&](const WatchEvent& event) { return event.path == given; });
}

void WatcherCore::remove(const fs::path& absolute) {
  const fs::path identity = absolute.lexically_normal();
  const auto it = std::find_if(files_.begin(), files_.end(),
                               [&](const Entry& entry) { return entry.file.identity() == identity; });
  if (it == files_.end()) return;
  dropQueued(it->file.given());
  files_.erase(it);
  reconcile(Clock::now());
}

void WatcherCore::replace(const std::vector<Request>& keep) {
  std::set<fs::path> wanted;
  for (const auto& request : keep) wanted.insert(request.second.lexically_normal());
  std::erase_if(files_, [&](const Entry& entry) {
    if (wanted.count(entry.file.identity()) != 0) return false;
    dropQueued(entry.file.given());
    return true;
  });
  add(keep);
  reconcile(Clock::now());
}

// Watches exactly the directories the files need. A directory that does not
// exist leaves its files to polling until it appears; a directory inotify
// refuses means inotify does not work here, and everything is polled.
void WatcherCore::reconcile(Clock::time_point now) {
  reconcileWanted_ = false;
  if (mode_ == WatchMode::Polling) return;
  std::set<fs::path> needed;
  for (auto& entry : files_) {
    entry.file.refreshKeys();
    for (const auto& dir : entry.file.directories()) needed.insert(dir);
  }
  for (const auto& dir : needed) {
    std::string error;
    if (inotify_.add(dir, error) == InotifyBackend::AddOutcome::Failed) return switchToPolling(error, now);
  }
  inotify_.retainOnly(needed);
  for (auto& entry : files_) {
    const auto dirs = entry.file.directories();
    const bool anchored = std::all_of(dirs.begin(), dirs.end(), [&](const fs::path& d) { return inotify_.watching(d); });
    // It was only polled until now: look once, in case it changed since the last poll.
    if (anchored && !entry.anchored) entry.file.noteActivity(now);
    entry.anchored = anchored;
  }
}

void WatcherCore::switchToPolling(const std::string& reason, Clock::time_point now) {
  mode_ = WatchMode::Polling;
  pollEvery_ = kFallbackPoll;
  description_ = describePolling(pollEvery_, "inotify unavailable: " + reason);
  inotify_.retainOnly({});
  nextPoll_ = now;
  for (auto& entry : files_) entry.anchored = false;
}

bool WatcherCore::needsPolling(const Entry& entry) const { return mode_ == WatchMode::Polling || !entry.anchored; }

int WatcherCore::inotifyFd() const { return mode_ == WatchMode::Inotify ? inotify_.fd() : -1; }

void WatcherCore::readInotify(Clock::time_point now) {
  if (mode_ != WatchMode::Inotify) return;
  using Kind = DirectoryEvent::Kind;
  for (const auto& event : inotify_.drain()) {
    const auto activity = event.kind == Kind::EntryWritten     ? WatchedFile::Activity::Writing
                          : event.kind == Kind::EntryCompleted ? WatchedFile::Activity::Completed
                                                               : WatchedFile::Activity::Changed;
    for (auto& entry : files_) {
      const bool concerns = event.kind == Kind::Overflow ||
                            (event.kind == Kind::DirectoryGone && entry.file.inDirectory(event.path)) ||
                            (event.kind != Kind::Overflow && event.kind != Kind::DirectoryGone &&
                             entry.file.matches(event.path));
      if (concerns) entry.file.noteActivity(now, activity);
    }
    if (event.kind == Kind::DirectoryGone) reconcileWanted_ = true;
  }
}

void WatcherCore::pollDue(Clock::time_point now) {
  if (now < nextPoll_) return;
  nextPoll_ = now + pollEvery_;
  for (auto& entry : files_) {
    if (!needsPolling(entry)) continue;
    entry.file.notePolled(snapshotFile(entry.file.absolute()), now);
    if (mode_ == WatchMode::Inotify) reconcileWanted_ = true;  // its directory may exist now
  }
}

// Reads every file that has been quiet long enough, then looks at inotify
// once more before trusting the reads: an event that came in the meantime
// means a writer may have been caught half-way, so that file keeps waiting.
void WatcherCore::settleDue(Clock::time_point now) {
  struct Read {
    Entry* entry;
    FileSnapshot seen;
    Clock::time_point activity;
  };
  std::vector<Read> reads;
  for (auto& entry : files_) {
    if (!entry.file.pending() || entry.file.deadline(debounce_, coalesceBursts_) > now) continue;
    reads.push_back({&entry, snapshotFile(entry.file.absolute()), entry.file.lastActivity()});
  }
  if (reads.empty()) return;
  const auto afterReads = Clock::now();
  readInotify(afterReads);
  for (const auto& [entry, seen, activity] : reads) {
    if (entry->file.lastActivity() != activity) continue;
    if (auto event = entry->file.settle(seen, afterReads)) queue_.push_back(std::move(*event));
    // A symlink re-pointed, or the file came back in a recreated directory.
    if (mode_ == WatchMode::Inotify && entry->file.refreshKeys()) reconcileWanted_ = true;
  }
}

bool WatcherCore::step(Clock::time_point now) {
  const std::size_t queued = queue_.size();
  readInotify(now);
  pollDue(now);
  settleDue(now);
  if (reconcileWanted_) reconcile(now);
  return queue_.size() > queued;
}

int WatcherCore::timeoutMs(Clock::time_point now) const {
  std::optional<Clock::time_point> next;
  const auto consider = [&](Clock::time_point t) { next = next ? std::min(*next, t) : t; };
  for (const auto& entry : files_) {
    if (entry.file.pending()) consider(entry.file.deadline(debounce_, coalesceBursts_));
    if (needsPolling(entry)) consider(nextPoll_);
  }
  if (!next) return -1;
  if (*next <= now) return 0;
  return static_cast<int>(std::chrono::ceil<std::chrono::milliseconds>(*next - now).count());
}

std::vector<WatchEvent> WatcherCore::takeEvents() {
  std::vector<WatchEvent> events;
  events.swap(queue_);
  return events;
}

}  // namespace ps::live
