#pragma once
// One watched file and its debounce: raw events (inotify) or polls only mark
// the file as pending; once it has been quiet long enough, settle() reads it
// and turns the change into at most one WatchEvent.
//
// The rules, and why:
// - `debounce` of quiet after the last raw event: an editor's save is several
//   events (truncate, writes, close; or create, write, rename); reading after
//   the first would see half a file.
// - Only 1 ms of quiet (or `debounce`, if shorter) when that last event ends a
//   save: a close after writing or a rename into place. The file is whole
//   then, and the rest of the same save (a chmod, the editor's backup copy)
//   comes within microseconds; a full debounce would only delay every save.
//   A script's second write right after its first close is the burst rule's.
// - While a writer has the file open (its last event was a write, not a
//   close, rename, create or delete), the quiet is at least 100 ms: a writer
//   that truncated and was then descheduled for a moment must not have its
//   empty file compiled. A writer that never closes is still seen, late.
// - A read that catches the file changing (size, mtime or inode moved while
//   reading) is not trusted: the quiet starts again and the file is read again.
// - When polling, two reads `debounce` apart must agree, because no event
//   says when a writer has finished.
// - A file that vanished or became empty must still be so 50 ms after a read
//   first saw it so before that is reported: rename-based saves leave
//   the name missing for a moment, and `: > f; cat new >> f` leaves it empty;
//   the app should not flash "file deleted" or a compile error for each save.
// - Bursts (a script writing repeatedly): a change that starts within 250 ms
//   of the file's previous event needs 8 times the quiet, and 8 times more for
//   each further event in a row (8, 64, then at most 250 ms), so 50 writes in
//   100 ms give one event, two if the writer stalls. A person never saves
//   that fast; a format-on-save rewrite just after a save waits 64 ms.
// - No event when the content (hash) is what was last reported: touch, a
//   save without edits, delete-and-recreate with the same bytes.
#include <chrono>
#include <filesystem>
#include <optional>
#include <vector>

#include "watch/file_snapshot.h"
#include "watch/file_watcher.h"

namespace ps::live {

class WatchedFile {
 public:
  using Clock = std::chrono::steady_clock;

  // What a raw event says about the file.
  enum class Activity {
    Changed,    // created, moved away, deleted, chmod-ed, or seen changed by a poll
    Completed,  // closed after writing, or renamed into place: a save ended
    Writing,    // written to by a process that has not closed it yet (IN_MODIFY)
  };

  // `absolute` is the path made absolute but not normalized: "link/.." must
  // mean what the kernel makes of it. Starts as if the file were missing; the
  // caller sets the baseline once the file's directories are watched, so a
  // change between the two cannot slip through.
  WatchedFile(std::filesystem::path given, std::filesystem::path absolute);
  void setBaseline(const FileSnapshot& snapshot) { reported_ = snapshot; }

  const std::filesystem::path& given() const { return given_; }
  const std::filesystem::path& absolute() const { return absolute_; }
  // Lexically normal: how watch() and unwatch() recognise the same file
  // ("a.frag" and "./a.frag").
  const std::filesystem::path& identity() const { return identity_; }

  // Recomputes where this file's events show up: the path as given with its
  // directory resolved, and the file it resolves to (symlinks followed).
  // Returns true if either changed (a symlink was re-pointed, a directory came).
  bool refreshKeys();
  // The directories to watch for this file.
  std::vector<std::filesystem::path> directories() const;
  // Does an event on `entry` (canonical directory + name) concern this file?
  bool matches(const std::filesystem::path& entry) const;
  bool inDirectory(const std::filesystem::path& dir) const;

  // A raw event that may concern this file.
  void noteActivity(Clock::time_point now, Activity activity = Activity::Changed);
  // What a poll saw; marks the file pending only if it differs from the
  // content last reported.
  void notePolled(const FileSnapshot& seen, Clock::time_point now);

  bool pending() const { return pending_; }
  // When settle() should run, given the quiet the rules above ask for.
  // coalesceBursts false leaves the burst rule out.
  Clock::time_point deadline(std::chrono::milliseconds debounce, bool coalesceBursts = true) const;
  Clock::time_point lastActivity() const { return lastActivity_; }
  // Takes `seen`, a snapshotFile() read after deadline(): returns an event if
  // its content differs from the last one reported, nothing if it is unchanged
  // or still settling (then pending() stays true and deadline() moves).
  std::optional<WatchEvent> settle(const FileSnapshot& seen, Clock::time_point now);

 private:
  void restartQuiet(Clock::time_point now, const FileSnapshot& seen);
  std::optional<WatchEvent> report(const FileSnapshot& seen, Clock::time_point now);

  std::filesystem::path given_;
  std::filesystem::path absolute_;
  std::filesystem::path identity_;
  std::filesystem::path nameKey_;    // canonical(parent) / filename
  std::filesystem::path targetKey_;  // the resolved file, empty if none
  FileSnapshot reported_;

  bool pending_ = false;
  bool writerOpen_ = false;  // the last raw event was a write, not a close
  bool completed_ = false;   // the last raw event ended a save (Activity::Completed)
  // A read saw it missing or empty (at transientSince_): look again after the grace time.
  bool transient_ = false;
  Clock::time_point transientSince_{};
  Clock::time_point firstSeen_{};
  Clock::time_point lastActivity_{};
  Clock::time_point lastRaw_{};  // the last raw event; lastActivity_ also moves when a read is retried
  std::optional<Clock::time_point> lastEventAt_;
  int burstLevel_ = 0;  // events in a row, each within the burst window of the one before
  std::optional<FileSnapshot> probe_;  // polling: the previous read, to agree with
};

}  // namespace ps::live
