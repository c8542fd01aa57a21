// The in-app editor's safety rules, on real files in a fresh temp directory:
// writeFileAtomically (mode kept, no temp files left, the name swapped to a
// complete new inode, a clear message when it cannot save) and EditorBuffer's
// states (a clean buffer follows the disk, our own save comes back as Ours,
// an outside change to a dirty buffer is a Conflict that keeps both texts
// until the user picks one; a save that finds the disk changed writes
// nothing).
#include <gtest/gtest.h>

#include "temp_dir.h"
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "watch/atomic_write.h"
#include "watch/editor_buffer.h"

namespace {

namespace fs = std::filesystem;
using ps::live::EditorBuffer;
using ps::live::writeFileAtomically;
using DiskChange = EditorBuffer::DiskChange;

// Each test gets its own directory, named after this suite.
class TempDir : public ps::test::TempDir {
 public:
  TempDir() : ps::test::TempDir("ps_editor") {}
};

void writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct stat statOf(const fs::path& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st;
}

// ---- writeFileAtomically ---------------------------------------------------

TEST(AtomicWrite, KeepsTheFileMode) {
  TempDir dir;
  const auto file = dir / "tool.sh";
  writeFile(file, "#!/bin/sh\necho old\n");
  ASSERT_EQ(::chmod(file.c_str(), 0755), 0);
  ASSERT_TRUE(writeFileAtomically(file, "#!/bin/sh\necho new\n").ok());
  EXPECT_EQ(statOf(file).st_mode & 07777, 0755u);
  EXPECT_EQ(readFile(file), "#!/bin/sh\necho new\n");

  // And a restrictive mode too (not just "executable").
  ASSERT_EQ(::chmod(file.c_str(), 0600), 0);
  ASSERT_TRUE(writeFileAtomically(file, "x").ok());
  EXPECT_EQ(statOf(file).st_mode & 07777, 0600u);
}

TEST(AtomicWrite, NewFileGetsTheUsualMode) {
  TempDir dir;
  const auto file = dir / "new.frag";
  ASSERT_TRUE(writeFileAtomically(file, "void main() {}\n").ok());
  EXPECT_EQ(statOf(file).st_mode & 07777, 0644u);
  EXPECT_EQ(readFile(file), "void main() {}\n");
}

TEST(AtomicWrite, LeavesNoTemporaryFiles) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "old\n");
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(writeFileAtomically(file, "version " + std::to_string(i) + "\n").ok());
  EXPECT_EQ(dir.names(), std::vector<std::string>{"a.frag"});
  EXPECT_EQ(readFile(file), "version 4\n");
}

TEST(AtomicWrite, ReplacesTheFileWithANewCompleteInode) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "old contents\n");
  const ino_t before = statOf(file).st_ino;
  // Keep the old inode alive so the new one cannot reuse its number.
  std::ifstream holder(file);
  const std::string text(256 * 1024, 'x');
  ASSERT_TRUE(writeFileAtomically(file, text).ok());
  const struct stat after = statOf(file);
  EXPECT_NE(after.st_ino, before) << "the file was written in place, not renamed over";
  EXPECT_EQ(after.st_size, off_t(text.size()));
  EXPECT_EQ(readFile(file), text);
  // The old inode still holds the old text for whoever had it open.
  std::string old;
  std::getline(holder, old);
  EXPECT_EQ(old, "old contents");
}

TEST(AtomicWrite, AReaderNeverSeesHalfAFile) {
  TempDir dir;
  const auto file = dir / "big.frag";
  const std::string a(512 * 1024, 'a');
  const std::string b(300 * 1024, 'b');
  writeFile(file, a);
  std::atomic<bool> done{false};
  std::atomic<int> reads{0}, torn{0};
  std::thread reader([&] {
    while (!done) {
      const std::string seen = readFile(file);
      if (seen != a && seen != b) ++torn;
      ++reads;
    }
  });
  // The reads must overlap the writes: on a loaded machine 40 writes can end
  // before the reader's thread first runs (a CI run here saw no read at
  // all), so the writes start after its first read and go on until it has
  // read 20 times more, or 5 s have passed.
  while (reads.load() == 0) std::this_thread::yield();
  const int readsBefore = reads.load();
  const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (int i = 0; i < 40 || (reads.load() < readsBefore + 20 && std::chrono::steady_clock::now() < giveUp); ++i)
    ASSERT_TRUE(writeFileAtomically(file, i % 2 ? a : b).ok());
  const int readsDuring = reads.load() - readsBefore;
  done = true;
  reader.join();
  EXPECT_GT(readsDuring, 0) << "no read overlapped the writes, so the check proves nothing";
  EXPECT_EQ(torn.load(), 0) << "a reader saw a file that was neither the old nor the new text";
}

TEST(AtomicWrite, MissingDirectoryFailsWithAClearMessage) {
  TempDir dir;
  const auto file = dir / "no" / "such" / "dir" / "a.frag";
  const auto saved = writeFileAtomically(file, "text");
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find("cannot save " + file.string()), std::string::npos) << saved.error();
  EXPECT_NE(saved.error().find("No such file or directory"), std::string::npos) << saved.error();
  EXPECT_FALSE(fs::exists(file));
}

// ---- EditorBuffer ------------------------------------------------------------

TEST(EditorBuffer, OpensTheFileClean) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "void main() {}\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok()) << buffer.error();
  EXPECT_EQ(buffer->path(), file);
  EXPECT_EQ(buffer->text(), "void main() {}\n");
  EXPECT_FALSE(buffer->dirty());
  EXPECT_FALSE(buffer->inConflict());
  buffer->setText(buffer->text() + "// edit\n");
  EXPECT_TRUE(buffer->dirty());
  buffer->setText("void main() {}\n");
  EXPECT_FALSE(buffer->dirty()) << "typing back the disk's text makes the buffer clean again";
}

TEST(EditorBuffer, MissingFileOpensEmptyAndSaveCreatesIt) {
  TempDir dir;
  const auto file = dir / "new.frag";
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok()) << buffer.error();
  EXPECT_EQ(buffer->text(), "");
  EXPECT_FALSE(buffer->dirty());
  EXPECT_FALSE(fs::exists(file)) << "opening must not create the file";
  buffer->setText("#version 330 core\n");
  EXPECT_TRUE(buffer->dirty());
  ASSERT_TRUE(buffer->save().ok());
  EXPECT_FALSE(buffer->dirty());
  EXPECT_EQ(readFile(file), "#version 330 core\n");
}

TEST(EditorBuffer, SaveWritesAtomicallyAndKeepsTheMode) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "old\n");
  ASSERT_EQ(::chmod(file.c_str(), 0755), 0);
  const ino_t before = statOf(file).st_ino;
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  std::ifstream holder(file);  // so the new inode cannot reuse the number
  buffer->setText("new\n");
  ASSERT_TRUE(buffer->save().ok());
  EXPECT_EQ(readFile(file), "new\n");
  EXPECT_NE(statOf(file).st_ino, before);
  EXPECT_EQ(statOf(file).st_mode & 07777, 0755u);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"a.frag"});
}

TEST(EditorBuffer, CleanBufferFollowsTheDisk) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "one\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  writeFile(file, "two\n");
  EXPECT_EQ(buffer->onDiskChanged("two\n"), DiskChange::Reloaded);
  EXPECT_EQ(buffer->text(), "two\n");
  EXPECT_FALSE(buffer->dirty());
  EXPECT_FALSE(buffer->inConflict());
}

TEST(EditorBuffer, OwnSaveComesBackAsOurs) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "one\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  ASSERT_TRUE(buffer->save().ok());
  // The watcher reports the save it just saw.
  EXPECT_EQ(buffer->onDiskChanged(readFile(file)), DiskChange::Ours);
  EXPECT_EQ(buffer->text(), "mine\n");
  EXPECT_FALSE(buffer->dirty());
  // Still Ours while the user types on after saving: the disk has not moved.
  buffer->setText(buffer->text() + "more\n");
  EXPECT_EQ(buffer->onDiskChanged("mine\n"), DiskChange::Ours);
  EXPECT_EQ(buffer->text(), "mine\nmore\n");
  EXPECT_TRUE(buffer->dirty());
}

TEST(EditorBuffer, DirtyBufferAndOutsideChangeIsAConflictThatKeepsBoth) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  writeFile(file, "theirs\n");
  EXPECT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  EXPECT_TRUE(buffer->inConflict());
  EXPECT_EQ(buffer->text(), "mine\n") << "the user's text must not be overwritten";
  EXPECT_EQ(buffer->conflictingDiskText(), "theirs\n");
  EXPECT_TRUE(buffer->dirty());
  EXPECT_EQ(readFile(file), "theirs\n") << "nor the other writer's file";
}

TEST(EditorBuffer, OutsideChangeToOurTextIsUnchanged) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("same\n");
  EXPECT_EQ(buffer->onDiskChanged("same\n"), DiskChange::Unchanged);
  EXPECT_FALSE(buffer->inConflict());
  EXPECT_FALSE(buffer->dirty());
  EXPECT_EQ(buffer->text(), "same\n");
}

TEST(EditorBuffer, ReloadFromDiskTakesTheirText) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  ASSERT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  buffer->reloadFromDisk();
  EXPECT_FALSE(buffer->inConflict());
  EXPECT_EQ(buffer->text(), "theirs\n");
  EXPECT_FALSE(buffer->dirty());
  // Their text is now the base: hearing about it again is nothing new.
  EXPECT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Ours);
}

TEST(EditorBuffer, OverwriteWritesOursOverTheirs) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  writeFile(file, "theirs\n");
  ASSERT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  ASSERT_TRUE(buffer->overwrite().ok());
  EXPECT_FALSE(buffer->inConflict());
  EXPECT_FALSE(buffer->dirty());
  EXPECT_EQ(readFile(file), "mine\n");
  // Our write comes back from the watcher as ours.
  EXPECT_EQ(buffer->onDiskChanged("mine\n"), DiskChange::Ours);
  // A third version from outside while dirty again is a new conflict.
  buffer->setText("mine 2\n");
  EXPECT_EQ(buffer->onDiskChanged("theirs 2\n"), DiskChange::Conflict);
}

TEST(EditorBuffer, ReloadWithoutAConflictChangesNothing) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  const auto revision = buffer->diskRevision();
  buffer->reloadFromDisk();
  EXPECT_EQ(buffer->text(), "mine\n");
  EXPECT_TRUE(buffer->dirty());
  EXPECT_EQ(buffer->diskRevision(), revision);
}

TEST(EditorBuffer, SaveDuringAConflictWritesNothing) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  writeFile(file, "theirs\n");
  ASSERT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  EXPECT_FALSE(buffer->save().ok());
  EXPECT_EQ(readFile(file), "theirs\n");
  EXPECT_TRUE(buffer->inConflict());
  EXPECT_TRUE(buffer->dirty());
}

TEST(EditorBuffer, SaveRefusesToWriteOverAChangeTheWatcherHasNotReported) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  writeFile(file, "theirs\n");  // no onDiskChanged: the save comes first
  const auto saved = buffer->save();
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find("changed on disk"), std::string::npos) << saved.error();
  EXPECT_NE(saved.error().find("Overwrite"), std::string::npos) << saved.error();
  EXPECT_EQ(readFile(file), "theirs\n") << "the other writer's file must stay";
  EXPECT_TRUE(buffer->inConflict());
  EXPECT_EQ(buffer->conflictingDiskText(), "theirs\n");
  EXPECT_EQ(buffer->text(), "mine\n");
  // The watcher's late report is the same conflict, and Save still refuses.
  EXPECT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  EXPECT_FALSE(buffer->save().ok());
  EXPECT_EQ(readFile(file), "theirs\n");
  ASSERT_TRUE(buffer->overwrite().ok());
  EXPECT_EQ(readFile(file), "mine\n");
}

TEST(EditorBuffer, SaveOfACleanBufferFollowsAnUnreportedChange) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  writeFile(file, "theirs\n");
  const auto revision = buffer->diskRevision();
  ASSERT_TRUE(buffer->save().ok());
  EXPECT_EQ(readFile(file), "theirs\n");
  EXPECT_EQ(buffer->text(), "theirs\n");
  EXPECT_FALSE(buffer->inConflict());
  EXPECT_GT(buffer->diskRevision(), revision) << "the widget must be told to take the new text";
}

TEST(EditorBuffer, SaveAfterTheFileWasDeletedWritesItAgain) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  fs::remove(file);
  ASSERT_TRUE(buffer->save().ok());
  EXPECT_EQ(readFile(file), "mine\n");
}

TEST(EditorBuffer, SaveRefusesWhenTheFileBecameBinary) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  writeFile(file, std::string("\x89PNG\0\0", 6));
  const auto saved = buffer->save();
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find("NUL"), std::string::npos) << saved.error();
  EXPECT_EQ(readFile(file).size(), 6u);
}

TEST(EditorBuffer, DiskBackAtTheBaseEndsTheConflict) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  ASSERT_EQ(buffer->onDiskChanged("theirs\n"), DiskChange::Conflict);
  EXPECT_EQ(buffer->onDiskChanged("base\n"), DiskChange::Ours);
  EXPECT_FALSE(buffer->inConflict());
  EXPECT_EQ(buffer->text(), "mine\n");
  EXPECT_TRUE(buffer->dirty());
}

TEST(EditorBuffer, ReloadsCountAsDiskRevisions) {
  TempDir dir;
  const auto file = dir / "a.frag";
  writeFile(file, "one\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  const auto r0 = buffer->diskRevision();
  ASSERT_EQ(buffer->onDiskChanged("two\n"), DiskChange::Reloaded);
  const auto r1 = buffer->diskRevision();
  EXPECT_GT(r1, r0);
  buffer->setText("mine\n");
  EXPECT_EQ(buffer->diskRevision(), r1) << "the user's own edits are not disk revisions";
  ASSERT_EQ(buffer->onDiskChanged("three\n"), DiskChange::Conflict);
  EXPECT_EQ(buffer->diskRevision(), r1);
  buffer->reloadFromDisk();
  EXPECT_GT(buffer->diskRevision(), r1);
  EXPECT_EQ(buffer->text(), "three\n");
}

TEST(EditorBuffer, FailedSaveKeepsTheEditsAndSaysWhy) {
  TempDir dir;
  const auto sub = dir / "sub";
  fs::create_directories(sub);
  const auto file = sub / "a.frag";
  writeFile(file, "base\n");
  auto buffer = EditorBuffer::open(file);
  ASSERT_TRUE(buffer.ok());
  buffer->setText("mine\n");
  fs::remove_all(sub);
  const auto saved = buffer->save();
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().find(file.string()), std::string::npos) << saved.error();
  EXPECT_TRUE(buffer->dirty());
  EXPECT_EQ(buffer->text(), "mine\n");
}

}  // namespace
