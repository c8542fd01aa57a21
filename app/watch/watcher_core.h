#pragma once
// The file watcher's state and its one step, without the thread: which files
// are watched, which directories inotify watches for them, the polling
// schedule and the queue of events. FileWatcher runs step() on its thread and
// calls everything here under its lock; nothing here locks or blocks.
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "watch/file_watcher.h"
#include "watch/inotify_backend.h"
#include "watch/watched_file.h"

namespace ps::live {

class WatcherCore {
 public:
  using Clock = std::chrono::steady_clock;
  // A path as the caller gave it, and made absolute.
  using Request = std::pair<std::filesystem::path, std::filesystem::path>;

  WatcherCore(std::chrono::milliseconds debounce, std::optional<std::chrono::milliseconds> pollInterval,
              bool coalesceBursts = true);

  // Adds the files not watched yet: their directories are watched first and
  // their content recorded second, so no change falls between the two.
  void add(const std::vector<Request>& requests);
  void remove(const std::filesystem::path& absolute);
  // Removes the files that are not in `keep`, then adds.
  void replace(const std::vector<Request>& keep);

  // Reads inotify, polls what is due, settles what has been quiet long
  // enough. Returns true if it queued events.
  bool step(Clock::time_point now);
  // Milliseconds until step() has work without an inotify event; -1: none.
  int timeoutMs(Clock::time_point now) const;
  // The descriptor to wait on, or -1 when polling.
  int inotifyFd() const;

  std::vector<WatchEvent> takeEvents();
  WatchMode mode() const { return mode_; }
  const std::string& description() const { return description_; }

 private:
  struct Entry {
    WatchedFile file;
    // All its directories have inotify watches. Starts true: a new file's
    // content is recorded after its watches are set, so there is nothing to
    // catch up on; reconcile() sets it false if a directory is missing.
    bool anchored = true;
  };

  Entry* find(const std::filesystem::path& absolute);
  void dropQueued(const std::filesystem::path& given);
  void reconcile(Clock::time_point now);
  void switchToPolling(const std::string& reason, Clock::time_point now);
  bool needsPolling(const Entry& entry) const;
  void readInotify(Clock::time_point now);
  void pollDue(Clock::time_point now);
  void settleDue(Clock::time_point now);

  std::chrono::milliseconds debounce_;
  bool coalesceBursts_;
  InotifyBackend inotify_;
  WatchMode mode_ = WatchMode::Inotify;
  std::string description_ = "inotify";
  // In polling mode, the interval for every file; in inotify mode, for the
  // files whose directory does not exist yet (retried at each poll).
  std::chrono::milliseconds pollEvery_;
  Clock::time_point nextPoll_{};
  bool reconcileWanted_ = false;
  std::vector<Entry> files_;
  std::vector<WatchEvent> queue_;
};

}  // namespace ps::live
