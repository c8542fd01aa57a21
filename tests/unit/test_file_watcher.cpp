// The file watcher against real file operations in a fresh temp directory per
// test: every way editors save, bursts, deletion, symlinks, polling and the
// fallback to polling. Waits have deadlines (3 s for an event that must come,
// 300 ms for "no event"), so a broken watcher fails instead of hanging.
#include "watch/file_watcher.h"

#include <fcntl.h>
#include <gtest/gtest.h>

#include "temp_dir.h"
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <future>
#include <mutex>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "watch/content_hash.h"
#include "watch/file_snapshot.h"
#include "watch/watched_file.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ps::live::contentHash;
using ps::live::FileSnapshot;
using ps::live::FileWatcher;
using ps::live::WatcherOptions;
using ps::live::WatchEvent;
using ps::live::WatchMode;
using ps::live::WatchedFile;
using Events = std::vector<WatchEvent>;
using Clock = std::chrono::steady_clock;

constexpr auto kEventDeadline = 3s;
constexpr auto kNoEventWait = 300ms;

// Each test gets its own directory, named after this suite.
class TempDir : public ps::test::TempDir {
 public:
  TempDir() : ps::test::TempDir("ps_watch") {}
};

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

void appendFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

ino_t inodeOf(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

void run(const std::string& command) { ASSERT_EQ(std::system(command.c_str()), 0) << command; }

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// Collects events until `done` holds for them or the deadline passes.
Events waitUntil(FileWatcher& watcher, const std::function<bool(const Events&)>& done,
                 std::chrono::milliseconds deadline = kEventDeadline) {
  Events all;
  const auto end = Clock::now() + deadline;
  while (Clock::now() < end) {
    for (auto& event : watcher.takeEvents()) all.push_back(std::move(event));
    if (done(all)) break;
    std::this_thread::sleep_for(5ms);
  }
  return all;
}

// Waits for an event that says `path` now holds `content`.
Events waitForContent(FileWatcher& watcher, const fs::path& path, const std::string& content) {
  const std::uint64_t hash = contentHash(content);
  return waitUntil(watcher, [&](const Events& events) {
    return std::any_of(events.begin(), events.end(),
                       [&](const WatchEvent& e) { return e.path == path && e.exists && e.contentHash == hash; });
  });
}

// Everything that arrives within `duration`.
Events collectFor(FileWatcher& watcher, std::chrono::milliseconds duration) {
  return waitUntil(watcher, [](const Events&) { return false; }, duration);
}

std::string describe(const Events& events) {
  std::string text;
  for (const auto& e : events)
    text += e.path.filename().string() + (e.exists ? " hash " + std::to_string(e.contentHash) : " deleted") + "; ";
  return text.empty() ? "no events" : text;
}

// The last event must say `path` holds `content`, and it must be the only one.
void expectOneEvent(const Events& events, const fs::path& path, const std::string& content) {
  ASSERT_EQ(events.size(), 1u) << describe(events);
  EXPECT_EQ(events[0].path, path);
  EXPECT_TRUE(events[0].exists);
  EXPECT_EQ(events[0].contentHash, contentHash(content));
}

// Saves with `save` and expects exactly one event carrying the new content,
// and nothing after it.
void expectSaveFires(const fs::path& file, const std::string& newContent, const std::function<void()>& save) {
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  save();
  ASSERT_EQ(readFile(file), newContent) << "the save itself did not produce the expected file";
  Events events = waitForContent(watcher, file, newContent);
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  expectOneEvent(events, file, newContent);
}

// Saves `file` in place `count` times, each after the burst window has passed,
// and returns the median time from the write to the event being taken.
Clock::duration medianSaveLatency(FileWatcher& watcher, const fs::path& file, int count) {
  std::vector<Clock::duration> latencies;
  for (int i = 0; i < count; ++i) {
    std::this_thread::sleep_for(260ms);
    const std::string content = "save " + std::to_string(i) + "\n";
    const auto before = Clock::now();
    writeFile(file, content);
    const Events events = waitForContent(watcher, file, content);
    latencies.push_back(Clock::now() - before);
    EXPECT_EQ(events.size(), 1u) << describe(events);
  }
  std::sort(latencies.begin(), latencies.end());
  return latencies[latencies.size() / 2];
}

long long toMs(Clock::duration d) { return std::chrono::duration_cast<std::chrono::milliseconds>(d).count(); }

// ---- content hash and snapshots ----

TEST(ContentHash, MatchesPublishedFnv1aVectors) {
  EXPECT_EQ(contentHash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(contentHash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(contentHash("foobar"), 0x85944171f73967e8ull);
}

TEST(ContentHash, SeesEveryByte) {
  EXPECT_NE(contentHash("void main() {}"), contentHash("void main() {}\n"));
  EXPECT_NE(contentHash(std::string("a\0b", 3)), contentHash(std::string("a\0c", 3)));
  EXPECT_NE(contentHash(std::string(1, '\0')), contentHash(""));
}

TEST(FileWatcherSnapshot, ReadsMissingReadableAndDirectory) {
  TempDir dir;
  EXPECT_EQ(ps::live::snapshotFile(dir / "none").kind, FileSnapshot::Kind::Missing);
  EXPECT_EQ(ps::live::snapshotFile(dir / "none" / "deeper").kind, FileSnapshot::Kind::Missing);
  EXPECT_EQ(ps::live::snapshotFile(dir.path()).kind, FileSnapshot::Kind::Unreadable);
  EXPECT_EQ(ps::live::snapshotFile("").kind, FileSnapshot::Kind::Missing);
  writeFile(dir / "f", "abc");
  const FileSnapshot s = ps::live::snapshotFile(dir / "f");
  EXPECT_EQ(s.kind, FileSnapshot::Kind::Readable);
  EXPECT_TRUE(s.stable);
  EXPECT_EQ(s.hash, contentHash("abc"));
}

// ---- the debounce rules, with made-up times and snapshots ----

FileSnapshot readable(const std::string& content, bool stable = true) {
  return FileSnapshot{FileSnapshot::Kind::Readable, contentHash(content), content.size(), stable};
}
const FileSnapshot kMissing{FileSnapshot::Kind::Missing, 0, 0, true};
const FileSnapshot kUnreadable{FileSnapshot::Kind::Unreadable, 0, 0, true};
const Clock::time_point t0 = Clock::time_point{} + 1000s;

WatchedFile watchedWith(const FileSnapshot& baseline) {
  WatchedFile file("given.frag", "/nonexistent-dir-for-tests/given.frag");
  file.setBaseline(baseline);
  return file;
}

TEST(FileWatcherDebounce, ChangedContentGivesOneEventAfterTheQuiet) {
  WatchedFile file = watchedWith(readable("a"));
  EXPECT_FALSE(file.pending());
  file.noteActivity(t0);
  file.noteActivity(t0 + 3ms);
  ASSERT_TRUE(file.pending());
  EXPECT_EQ(file.deadline(8ms), t0 + 11ms);
  const auto event = file.settle(readable("b"), t0 + 11ms);
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->path, "given.frag");
  EXPECT_TRUE(event->exists);
  EXPECT_EQ(event->contentHash, contentHash("b"));
  EXPECT_EQ(event->firstSeen, t0);
  EXPECT_FALSE(file.pending());
}

TEST(FileWatcherDebounce, SameContentGivesNothing) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0);
  EXPECT_FALSE(file.settle(readable("a"), t0 + 8ms).has_value());
  EXPECT_FALSE(file.pending());
}

TEST(FileWatcherDebounce, AnOpenWriterGetsTheLongerQuietUntilItCloses) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0, WatchedFile::Activity::Writing);
  EXPECT_EQ(file.deadline(8ms), t0 + 100ms);
  file.noteActivity(t0 + 5ms, WatchedFile::Activity::Changed);  // the close
  EXPECT_EQ(file.deadline(8ms), t0 + 13ms);
}

// A close after writing or a rename into place ends a save: 1 ms of quiet,
// not the debounce. A create or delete is not the end of one.
TEST(FileWatcherDebounce, TheEndOfASaveIsReadAfterOneMillisecond) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0, WatchedFile::Activity::Writing);
  file.noteActivity(t0 + 4ms, WatchedFile::Activity::Completed);
  EXPECT_EQ(file.deadline(8ms), t0 + 5ms);
  EXPECT_EQ(file.deadline(0ms), t0 + 4ms) << "a shorter debounce stays shorter";
  const auto event = file.settle(readable("b"), t0 + 5ms);
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->firstSeen, t0);
  EXPECT_EQ(event->lastSeen, t0 + 4ms) << "the save's end, which the reload benchmark measures from";

  file.noteActivity(t0 + 400ms, WatchedFile::Activity::Changed);  // created: the writes are still to come
  EXPECT_EQ(file.deadline(8ms), t0 + 408ms);
}

TEST(FileWatcherDebounce, ASaveSoonAfterTheLastStillWaitsTheBurstQuiet) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0, WatchedFile::Activity::Completed);
  ASSERT_TRUE(file.settle(readable("b"), t0 + 1ms).has_value());
  file.noteActivity(t0 + 20ms, WatchedFile::Activity::Completed);  // a script's second write
  EXPECT_EQ(file.deadline(8ms), t0 + 20ms + 64ms) << "8 times the debounce, as before";
}

TEST(FileWatcherDebounce, ReadCaughtChangingIsReadAgain) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0);
  EXPECT_FALSE(file.settle(readable("b", /*stable=*/false), t0 + 8ms).has_value());
  ASSERT_TRUE(file.pending());
  EXPECT_EQ(file.deadline(8ms), t0 + 16ms);
  EXPECT_EQ(file.settle(readable("bc"), t0 + 16ms)->contentHash, contentHash("bc"));
}

TEST(FileWatcherDebounce, MissingMustBeSeenTwiceFiftyMillisecondsApart) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0);
  EXPECT_FALSE(file.settle(kMissing, t0 + 8ms).has_value());
  ASSERT_TRUE(file.pending());
  EXPECT_EQ(file.deadline(8ms), t0 + 58ms);
  const auto event = file.settle(kMissing, t0 + 58ms);
  ASSERT_TRUE(event.has_value());
  EXPECT_FALSE(event->exists);
  EXPECT_EQ(event->contentHash, 0u);
  file.noteActivity(t0 + 100ms);  // gone, and gone again: nothing new
  EXPECT_FALSE(file.settle(kMissing, t0 + 108ms).has_value());
  EXPECT_FALSE(file.settle(kMissing, t0 + 158ms).has_value());
  EXPECT_FALSE(file.pending());
}

TEST(FileWatcherDebounce, EmptiedFileWaitsAndActivityRestartsTheWait) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0);
  EXPECT_FALSE(file.settle(readable(""), t0 + 8ms).has_value());
  file.noteActivity(t0 + 40ms);  // the writer went on
  EXPECT_EQ(file.deadline(8ms), t0 + 48ms);
  // Empty again, but this is a new sighting: wait again.
  EXPECT_FALSE(file.settle(readable(""), t0 + 70ms).has_value());
  EXPECT_EQ(file.deadline(8ms), t0 + 120ms);
  EXPECT_EQ(file.settle(readable("full"), t0 + 120ms)->contentHash, contentHash("full"));
}

TEST(FileWatcherDebounce, BurstsNeedLongerQuietEachTime) {
  WatchedFile file = watchedWith(readable("0"));
  Clock::time_point t = t0;
  const std::vector<std::chrono::milliseconds> expected{8ms, 64ms, 250ms, 250ms};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    t += 10ms;
    file.noteActivity(t);
    EXPECT_EQ(toMs(file.deadline(8ms) - t), expected[i].count()) << "event " << i;
    t = file.deadline(8ms);
    ASSERT_TRUE(file.settle(readable(std::to_string(i + 1)), t).has_value());
  }
  t += 300ms;  // past the burst window: back to the plain debounce
  file.noteActivity(t);
  EXPECT_EQ(toMs(file.deadline(8ms) - t), 8);
}

// WatcherOptions::coalesceBursts false: the same burst waits the plain
// debounce every time.
TEST(FileWatcherDebounce, WithoutBurstCoalescingEveryChangeWaitsTheDebounceAlone) {
  WatchedFile file = watchedWith(readable("0"));
  Clock::time_point t = t0;
  for (int i = 0; i < 4; ++i) {
    t += 10ms;
    file.noteActivity(t);
    EXPECT_EQ(toMs(file.deadline(8ms, false) - t), 8) << "event " << i;
    EXPECT_GE(toMs(file.deadline(8ms, true) - t), 8) << "event " << i;
    t = file.deadline(8ms, false);
    ASSERT_TRUE(file.settle(readable(std::to_string(i + 1)), t).has_value());
  }
  t += 10ms;
  file.noteActivity(t);
  EXPECT_EQ(toMs(file.deadline(8ms, false) - t), 8);
  EXPECT_EQ(toMs(file.deadline(8ms, true) - t), 250) << "with the rule, the same burst would wait 250 ms by now";
}

TEST(FileWatcherDebounce, PollsMustAgreeTwice) {
  WatchedFile file = watchedWith(readable("a"));
  file.notePolled(readable("a"), t0);
  EXPECT_FALSE(file.pending()) << "a poll that sees the reported content is no change";
  file.notePolled(readable("b"), t0);
  ASSERT_TRUE(file.pending());
  EXPECT_FALSE(file.settle(readable("bc"), t0 + 8ms).has_value());  // still being written
  EXPECT_TRUE(file.pending());
  EXPECT_EQ(file.settle(readable("bc"), t0 + 16ms)->contentHash, contentHash("bc"));
}

TEST(FileWatcherDebounce, UnreadableIsNeverReported) {
  WatchedFile file = watchedWith(readable("a"));
  file.noteActivity(t0);
  EXPECT_FALSE(file.settle(kUnreadable, t0 + 8ms).has_value());
  EXPECT_FALSE(file.pending());
  file.noteActivity(t0 + 20ms);  // chmod back, same bytes: nothing
  EXPECT_FALSE(file.settle(readable("a"), t0 + 28ms).has_value());
  WatchedFile later = watchedWith(kUnreadable);  // unreadable when watched, readable now
  later.noteActivity(t0);
  EXPECT_TRUE(later.settle(readable("a"), t0 + 8ms).has_value());
}

// ---- every way editors save ----

TEST(FileWatcher, StartsWithInotify) {
  FileWatcher watcher(WatcherOptions{});
  EXPECT_EQ(watcher.mode(), WatchMode::Inotify) << watcher.modeDescription();
  EXPECT_EQ(watcher.modeDescription(), "inotify");
}

TEST(FileWatcher, InPlaceWriteWithOfstream) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  expectSaveFires(file, "new\n", [&] { writeFile(file, "new\n"); });
}

TEST(FileWatcher, CpOverTheFile) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  writeFile(dir / "other.frag", "copied\n");
  expectSaveFires(file, "copied\n", [&] { run("cp " + quoted(dir / "other.frag") + " " + quoted(file)); });
}

TEST(FileWatcher, ShellRedirect) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  expectSaveFires(file, "from shell\n", [&] { run("sh -c \"echo 'from shell' > " + quoted(file) + "\""); });
}

TEST(FileWatcher, WriteTempThenRename) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  const ino_t before = inodeOf(file);
  expectSaveFires(file, "renamed in\n", [&] {
    writeFile(dir / "a.frag.tmp", "renamed in\n");
    ASSERT_EQ(::rename((dir / "a.frag.tmp").c_str(), file.c_str()), 0);
  });
  EXPECT_NE(inodeOf(file), before);
}

// Vim in Vi-compatible mode (-u NONE) makes no backup and writes in place.
TEST(FileWatcher, VimDefaultWrite) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old line\n");
  const ino_t before = inodeOf(file);
  expectSaveFires(file, "new line\n",
                  [&] { run("vim -es -u NONE -c 's/old/new/' -c 'wq' " + quoted(file) + " </dev/null"); });
  std::printf("  vim -u NONE saved %s\n", inodeOf(file) == before ? "in place" : "by rename");
}

// With a write backup and backupcopy=no, vim renames the original away and
// writes a new file: the name is briefly missing, then a new inode.
// (backupskip= because its default skips /tmp, where the test files are.)
TEST(FileWatcher, VimRenameWrite) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old line\n");
  const ino_t before = inodeOf(file);
  expectSaveFires(file, "new line\n", [&] {
    run("vim -es -u NONE -c 'set nocompatible writebackup backupcopy=no backupskip=' -c 's/old/new/' -c 'wq' " +
        quoted(file) + " </dev/null");
  });
  EXPECT_NE(inodeOf(file), before) << "vim wrote in place: this test no longer covers the rename path";
  EXPECT_FALSE(fs::exists(dir / "a.frag~"));
}

TEST(FileWatcher, SedInPlace) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "color = red;\n");
  const ino_t before = inodeOf(file);
  expectSaveFires(file, "color = blue;\n", [&] { run("sed -i 's/red/blue/' " + quoted(file)); });
  EXPECT_NE(inodeOf(file), before) << "sed -i is expected to rename a temp file over the original";
}

// Truncate, then append in pieces, each by its own open and close, with a few
// milliseconds between: every close is an event, the debounce must wait.
TEST(FileWatcher, TruncateThenAppendPieces) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "the old content that is longer than the new one\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  std::string final;
  writeFile(file, "");
  for (int i = 0; i < 5; ++i) {
    std::this_thread::sleep_for(2ms);
    const std::string piece = "piece " + std::to_string(i) + "\n";
    appendFile(file, piece);
    final += piece;
  }
  ASSERT_EQ(readFile(file), final);
  Events events = waitForContent(watcher, file, final);
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().contentHash, contentHash(final)) << describe(events);
  EXPECT_LE(events.size(), 2u) << describe(events);
}

// One descriptor: ftruncate, then writes with pauses, then close.
TEST(FileWatcher, TruncateThenWriteOnOneDescriptor) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old old old old old old old old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC);
  ASSERT_GE(fd, 0);
  std::string final;
  for (int i = 0; i < 5; ++i) {
    std::this_thread::sleep_for(3ms);
    const std::string piece = "line " + std::to_string(i) + "\n";
    ASSERT_EQ(::write(fd, piece.data(), piece.size()), static_cast<ssize_t>(piece.size()));
    final += piece;
  }
  ::close(fd);
  Events events = waitForContent(watcher, file, final);
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().contentHash, contentHash(final)) << describe(events);
  EXPECT_LE(events.size(), 2u) << describe(events);
}

TEST(FileWatcher, DeleteThenRecreateGivesOnlyTheNewContent) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  expectSaveFires(file, "recreated\n", [&] {
    fs::remove(file);
    std::this_thread::sleep_for(2ms);
    writeFile(file, "recreated\n");
  });
}

TEST(FileWatcher, DeletionIsReportedOnceThenTheReturn) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "here\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  fs::remove(file);
  Events events = waitUntil(watcher, [](const Events& e) { return !e.empty(); });
  for (auto& e : collectFor(watcher, kNoEventWait)) events.push_back(e);
  ASSERT_EQ(events.size(), 1u) << describe(events);
  EXPECT_FALSE(events[0].exists);
  EXPECT_EQ(events[0].path, file);
  writeFile(file, "back\n");
  events = waitForContent(watcher, file, "back\n");
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  expectOneEvent(events, file, "back\n");
}

TEST(FileWatcher, TouchAndSameContentSaveGiveNoEvent) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "same\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  run("touch " + quoted(file));
  writeFile(file, "same\n");
  run("cp " + quoted(file) + " " + quoted(dir / "copy") + " && mv " + quoted(dir / "copy") + " " + quoted(file));
  const Events events = collectFor(watcher, kNoEventWait);
  EXPECT_TRUE(events.empty()) << describe(events);
}

TEST(FileWatcher, BurstOfFiftyWritesGivesAtMostTwoEventsLastOneFinal) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "start\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  const auto start = Clock::now();
  std::string content;
  for (int i = 0; i < 50; ++i) {
    content = "write " + std::to_string(i) + "\n";
    writeFile(file, content);
    std::this_thread::sleep_for(2ms);
  }
  const auto took = Clock::now() - start;
  Events events = waitForContent(watcher, file, content);
  for (auto& e : collectFor(watcher, kNoEventWait)) events.push_back(e);
  ASSERT_FALSE(events.empty());
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(took).count();
  EXPECT_LE(events.size(), 2u) << describe(events) << "(the burst took " << ms << " ms)";
  EXPECT_EQ(events.back().contentHash, contentHash(content));
}

TEST(FileWatcher, FirstSeenIsTheStartOfTheChange) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  const auto before = Clock::now();
  writeFile(file, "new\n");
  const Events events = waitForContent(watcher, file, "new\n");
  const auto after = Clock::now();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_GE(events[0].firstSeen, before);
  EXPECT_LE(events[0].firstSeen, after);
}

// A save that closes the file is reported after the debounce, not after the
// longer wait for writers that keep the file open.
TEST(FileWatcher, ClosedSaveIsReportedQuickly) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  const auto latency = medianSaveLatency(watcher, file, 3);
  EXPECT_LT(latency, 80ms) << toMs(latency) << " ms";
}

// A writer that keeps the file open is still seen (IN_MODIFY), while it is open.
TEST(FileWatcher, WriterThatKeepsTheFileOpenIsSeen) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC);
  ASSERT_GE(fd, 0);
  const std::string content = "written, not closed\n";
  ASSERT_EQ(::write(fd, content.data(), content.size()), static_cast<ssize_t>(content.size()));
  const Events events = waitForContent(watcher, file, content);
  ::close(fd);
  expectOneEvent(events, file, content);
}

// ---- symlinks ----

TEST(FileWatcher, SymlinkFiresWhenItsTargetElsewhereIsSaved) {
  TempDir dir;
  fs::create_directories(dir / "real");
  fs::create_directories(dir / "links");
  const fs::path target = dir / "real" / "shader.frag";
  const fs::path link = dir / "links" / "shader.frag";
  writeFile(target, "v1\n");
  fs::create_symlink(target, link);
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(link);
  writeFile(target, "v2\n");
  expectOneEvent(waitForContent(watcher, link, "v2\n"), link, "v2\n");
  // A rename-style save of the target, too.
  writeFile(dir / "real" / "tmp", "v3\n");
  fs::rename(dir / "real" / "tmp", target);
  expectOneEvent(waitForContent(watcher, link, "v3\n"), link, "v3\n");
}

// Re-pointed to a file in another directory: that directory is watched from
// then on, so saving the new target fires too.
TEST(FileWatcher, SymlinkRepointedFires) {
  TempDir dir;
  fs::create_directories(dir / "other");
  writeFile(dir / "one", "one\n");
  writeFile(dir / "other" / "two", "two\n");
  const fs::path link = dir / "current.frag";
  fs::create_symlink(dir / "one", link);
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(link);
  run("ln -sfn " + quoted(dir / "other" / "two") + " " + quoted(link));
  expectOneEvent(waitForContent(watcher, link, "two\n"), link, "two\n");
  writeFile(dir / "other" / "two", "two edited\n");
  expectOneEvent(waitForContent(watcher, link, "two edited\n"), link, "two edited\n");
  writeFile(dir / "one", "one edited\n");  // no longer the target
  const Events none = collectFor(watcher, kNoEventWait);
  EXPECT_TRUE(none.empty()) << describe(none);
}

// ---- polling ----

TEST(FileWatcher, PollingCatchesInPlaceWriteAndRename) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{.debounce = 8ms, .pollInterval = 20ms, .wake = {}});
  EXPECT_EQ(watcher.mode(), WatchMode::Polling);
  EXPECT_EQ(watcher.modeDescription(), "polling every 20 ms (requested)");
  watcher.watch(file);
  writeFile(file, "in place\n");
  expectOneEvent(waitForContent(watcher, file, "in place\n"), file, "in place\n");
  writeFile(dir / "tmp", "renamed\n");
  fs::rename(dir / "tmp", file);
  expectOneEvent(waitForContent(watcher, file, "renamed\n"), file, "renamed\n");
  run("touch " + quoted(file));
  const Events none = collectFor(watcher, 200ms);
  EXPECT_TRUE(none.empty()) << describe(none);
}

// With no descriptor left, inotify_init1 fails (EMFILE): the watcher must
// come up polling, say why, and still see changes.
TEST(FileWatcher, FallsBackToPollingWhenInotifyCannotStart) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &saved), 0);
  rlimit low = saved;
  low.rlim_cur = std::min<rlim_t>(saved.rlim_cur, 256);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &low), 0);
  std::vector<int> fillers;
  for (int fd; (fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC)) >= 0;) fillers.push_back(fd);
  const int fillError = errno;
  auto watcher = std::make_unique<FileWatcher>(WatcherOptions{});
  for (const int fd : fillers) ::close(fd);
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &saved), 0);
  ASSERT_EQ(fillError, EMFILE) << "could not use up the descriptors";
  EXPECT_EQ(watcher->mode(), WatchMode::Polling);
  EXPECT_NE(watcher->modeDescription().find("inotify unavailable: inotify_init1"), std::string::npos)
      << watcher->modeDescription();
  watcher->watch(file);
  writeFile(file, "new\n");
  expectOneEvent(waitForContent(*watcher, file, "new\n"), file, "new\n");
  const auto start = Clock::now();
  watcher.reset();  // no eventfd either: the thread must still stop
  EXPECT_LT(Clock::now() - start, 500ms);
}

// ---- the watched set ----

TEST(FileWatcher, UnwatchStopsEvents) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  watcher.unwatch(file);
  writeFile(file, "new\n");
  const Events events = collectFor(watcher, kNoEventWait);
  EXPECT_TRUE(events.empty()) << describe(events);
}

TEST(FileWatcher, UnwatchDropsEventsNotTakenYet) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  std::atomic<int> wakes{0};
  FileWatcher watcher(WatcherOptions{.debounce = 8ms, .pollInterval = {}, .wake = [&] { ++wakes; }});
  watcher.watch(file);
  writeFile(file, "new\n");
  const auto end = Clock::now() + kEventDeadline;
  while (wakes == 0 && Clock::now() < end) std::this_thread::sleep_for(5ms);
  ASSERT_GT(wakes, 0);
  watcher.unwatch(file);
  EXPECT_TRUE(watcher.takeEvents().empty());
}

TEST(FileWatcher, SetWatchedReplacesTheSet) {
  TempDir dir;
  for (const char* name : {"a", "b", "c"}) writeFile(dir / name, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.setWatched({dir / "a", dir / "b"});
  watcher.setWatched({dir / "b", dir / "c"});
  writeFile(dir / "a", "new a\n");
  writeFile(dir / "b", "new b\n");
  writeFile(dir / "c", "new c\n");
  Events events = waitUntil(watcher, [](const Events& e) { return e.size() >= 2; });
  for (auto& e : collectFor(watcher, kNoEventWait)) events.push_back(e);
  ASSERT_EQ(events.size(), 2u) << describe(events);
  std::vector<fs::path> paths{events[0].path, events[1].path};
  std::sort(paths.begin(), paths.end());
  EXPECT_EQ(paths, (std::vector<fs::path>{dir / "b", dir / "c"}));
  watcher.setWatched({});
  writeFile(dir / "b", "newer b\n");
  const Events none = collectFor(watcher, kNoEventWait);
  EXPECT_TRUE(none.empty()) << describe(none);
}

TEST(FileWatcher, WakeIsCalledAfterEventsAreQueued) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  std::mutex mutex;
  std::condition_variable woken;
  int wakes = 0;
  FileWatcher watcher(WatcherOptions{.debounce = 8ms, .pollInterval = {}, .wake = [&] {
                                       const std::lock_guard lock(mutex);
                                       ++wakes;
                                       woken.notify_all();
                                     }});
  watcher.watch(file);
  writeFile(file, "new\n");
  {
    std::unique_lock lock(mutex);
    ASSERT_TRUE(woken.wait_for(lock, kEventDeadline, [&] { return wakes > 0; }));
  }
  // Queued before the wake, so it is there without any waiting.
  expectOneEvent(watcher.takeEvents(), file, "new\n");
}

TEST(FileWatcher, OnlyTheChangedFileInADirectoryFires) {
  TempDir dir;
  writeFile(dir / "a.vert", "a\n");
  writeFile(dir / "b.frag", "b\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(dir / "a.vert");
  watcher.watch(dir / "b.frag");
  writeFile(dir / "b.frag", "b changed\n");
  writeFile(dir / "unwatched.txt", "noise\n");
  Events events = waitForContent(watcher, dir / "b.frag", "b changed\n");
  for (auto& e : collectFor(watcher, kNoEventWait)) events.push_back(e);
  expectOneEvent(events, dir / "b.frag", "b changed\n");
}

TEST(FileWatcher, RelativePathIsReportedAsGiven) {
  TempDir dir;
  const fs::path file = dir / "a.frag";
  writeFile(file, "old\n");
  const fs::path relative = fs::relative(file, fs::current_path());
  ASSERT_TRUE(relative.is_relative());
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(relative);
  watcher.watch(file);  // the same file: no second watch, no second event
  writeFile(file, "new\n");
  Events events = waitForContent(watcher, relative, "new\n");
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  expectOneEvent(events, relative, "new\n");
}

// ---- weird input ----

TEST(FileWatcher, FileInADirectoryThatDoesNotExistYet) {
  TempDir dir;
  const fs::path file = dir / "later" / "deeper" / "a.frag";
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  EXPECT_EQ(watcher.mode(), WatchMode::Inotify) << "a missing directory is not a reason to give up inotify";
  EXPECT_TRUE(collectFor(watcher, 50ms).empty());
  fs::create_directories(file.parent_path());
  writeFile(file, "appeared\n");
  expectOneEvent(waitForContent(watcher, file, "appeared\n"), file, "appeared\n");
  // Its directory is watched by inotify now: saves are seen at once, not at
  // the next 250 ms poll.
  const auto latency = medianSaveLatency(watcher, file, 3);
  EXPECT_LT(latency, 80ms) << toMs(latency) << " ms";
}

TEST(FileWatcher, DirectoryRemovedAndRecreated) {
  TempDir dir;
  const fs::path file = dir / "sub" / "a.frag";
  fs::create_directories(file.parent_path());
  writeFile(file, "old\n");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch(file);
  fs::remove_all(dir / "sub");
  Events events = waitUntil(watcher, [](const Events& e) { return !e.empty(); });
  ASSERT_EQ(events.size(), 1u) << describe(events);
  EXPECT_FALSE(events[0].exists);
  fs::create_directories(file.parent_path());
  writeFile(file, "back\n");
  expectOneEvent(waitForContent(watcher, file, "back\n"), file, "back\n");
}

TEST(FileWatcher, OddPathsDoNotCrash) {
  TempDir dir;
  writeFile(dir / "plain", "x\n");
  fs::create_directories(dir / "sub");
  FileWatcher watcher(WatcherOptions{});
  watcher.watch("");
  watcher.watch("/");
  watcher.watch(dir.path());               // a directory, not a file
  watcher.watch(dir / "plain" / "under");  // its parent is a file
  watcher.watch(dir / "dangling");
  fs::create_symlink(dir / "nowhere" / "x", dir / "dangling");
  const fs::path roundabout = dir / "." / "sub" / ".." / "plain";
  watcher.watch(roundabout);
  watcher.unwatch("");
  watcher.unwatch(dir / "never-watched");
  writeFile(dir / "plain", "y\n");
  EXPECT_EQ(watcher.mode(), WatchMode::Inotify) << watcher.modeDescription();
  Events events = waitForContent(watcher, roundabout, "y\n");
  for (auto& e : collectFor(watcher, 100ms)) events.push_back(e);
  expectOneEvent(events, roundabout, "y\n");
}

// Destroyed on another thread, so a watcher that never stops fails the test
// instead of hanging it (the stuck thread is left behind).
TEST(FileWatcher, StopsPromptly) {
  TempDir dir;
  writeFile(dir / "a", "a\n");
  auto watcher = std::make_unique<FileWatcher>(WatcherOptions{});
  watcher->watch(dir / "a");
  std::this_thread::sleep_for(20ms);  // let the thread block in poll()
  std::promise<void> stopped;
  auto done = stopped.get_future();
  const auto start = Clock::now();
  std::thread([w = watcher.release(), p = std::move(stopped)]() mutable {
    delete w;
    p.set_value();
  }).detach();
  ASSERT_EQ(done.wait_for(2s), std::future_status::ready) << "the watcher's thread did not stop";
  EXPECT_LT(Clock::now() - start, 100ms);
}

}  // namespace
