#pragma once
// Watches shader files and reports when their content changes, however the
// file was saved: by the app's editor or by any outside editor, in place, by
// renaming a temp file over it, or by deleting and recreating it.
//
// Why a thread of its own: a reload must not wait for user input, so the
// watcher blocks on the file system, not the render loop. It never touches a
// GL object; it queues events and calls `wake` (the app passes
// glfwPostEmptyEvent) so the render thread wakes up, drains takeEvents() and
// recompiles there.
//
// Why content hashes: a save without an edit, `touch` or a chmod produce
// file-system events but no new bytes, and must not recompile; a burst of
// writes must not recompile fifty times. Raw events only mark a file as
// "maybe changed"; the watcher waits for `debounce` of quiet, reads the file
// and reports it only when the hash differs from the last one reported.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ps::live {

struct WatchEvent {
  std::filesystem::path path;  // as passed to watch() or setWatched()
  // False once the file has been gone for a while (the app shows "file
  // deleted"); a later event with true carries the content it came back with.
  bool exists = true;
  std::uint64_t contentHash = 0;  // contentHash() of the bytes read; 0 when !exists
  // The first raw file-system event (or poll) of this change, so the app can
  // measure save-to-picture latency, debounce included.
  std::chrono::steady_clock::time_point firstSeen;
  // The last raw event before the file was read: when the save ended (its
  // close or rename). From firstSeen to here is the writer's own time.
  std::chrono::steady_clock::time_point lastSeen;
};

enum class WatchMode { Inotify, Polling };

struct WatcherOptions {
  // Quiet time after the last raw event before the file is read: coalesces
  // truncate-then-write-in-pieces and rename dances into one event. After a
  // close or rename that ends a save it is 1 ms (watched_file.h).
  std::chrono::milliseconds debounce{8};
  // The burst rule of watched_file.h (a change soon after the last event
  // waits longer, so a script's 50 writes give one event). False: every
  // change waits the debounce alone, for a caller that saves back to back on
  // purpose and must see each save (the soak test).
  bool coalesceBursts = true;
  // Set (the app's --poll-ms N): never use inotify, read every watched file at
  // this interval. For network and FUSE file systems where inotify is silent
  // about changes made elsewhere; the watcher cannot detect that by itself.
  std::optional<std::chrono::milliseconds> pollInterval;
  // Called from the watcher thread, outside its lock, after events are queued,
  // so takeEvents() may be called from it. May be empty; must stay callable
  // until the FileWatcher's destructor returns.
  std::function<void()> wake;
};

class FileWatcher {
 public:
  // Starts the thread. If inotify cannot be set up (inotify_init1 fails, or
  // later inotify_add_watch fails for a directory that exists) it falls back
  // to polling every 250 ms instead of throwing; mode() and modeDescription()
  // say so.
  explicit FileWatcher(WatcherOptions options);
  ~FileWatcher();  // stops and joins the thread promptly (an eventfd wakes it)
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Thread-safe. Records the file's current content, so only later changes
  // fire: call it before reading the file for the first build, and a change in
  // between gives one extra event rather than a missed one. Relative paths are
  // made absolute against the current directory now. The file, or its
  // directory, need not exist yet: it fires when it appears. A symlink fires
  // when it is re-pointed and when its target is saved. Watching a path twice
  // is a no-op; an empty path is ignored.
  void watch(const std::filesystem::path& file);
  // Thread-safe. Also drops this file's events that were not taken yet.
  void unwatch(const std::filesystem::path& file);
  // Thread-safe. Replaces the whole set (an include graph changed); files in
  // both the old and the new set keep their state, so no change is lost.
  void setWatched(const std::vector<std::filesystem::path>& files);
  // Thread-safe. The changes since the last call, oldest first; the render
  // thread drains this each frame. A file that changed several times between
  // calls may appear several times: the last one is the current content.
  std::vector<WatchEvent> takeEvents();

  WatchMode mode() const;
  // "inotify", "polling every 20 ms (requested)" or
  // "polling every 250 ms (inotify unavailable: inotify_init1: ...)".
  std::string modeDescription() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ps::live
