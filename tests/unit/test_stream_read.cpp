// Pipes and FIFOs as inputs (watch/stream_read.h, commands/stream_copies.h):
// read whole, within a size limit and a silence limit, and copied to files
// the rest of the program can read by path.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "commands/stream_copies.h"
#include "temp_dir.h"
#include "watch/stream_read.h"
#include "watch/text_file.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using ps::live::readStream;
using ps::live::StreamLimits;

fs::path makeFifo(const ps::test::TempDir& dir, const char* name) {
  const fs::path p = dir / name;
  EXPECT_EQ(::mkfifo(p.c_str(), 0600), 0);
  return p;
}

// Opens the FIFO for writing after `delay`, writes the parts with a pause
// between them, and closes it.
std::thread writer(fs::path fifo, std::vector<std::string> parts, std::chrono::milliseconds delay) {
  return std::thread([fifo, parts, delay] {
    std::this_thread::sleep_for(delay);
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    for (const auto& part : parts) {
      EXPECT_EQ(::write(fd, part.data(), part.size()), static_cast<ssize_t>(part.size()));
      std::this_thread::sleep_for(20ms);
    }
    ::close(fd);
  });
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StreamRead, KnowsPipesFromFiles) {
  ps::test::TempDir dir("stream_read");
  std::ofstream(dir / "file.frag") << "void main() {}\n";
  EXPECT_FALSE(ps::live::isStream(dir / "file.frag"));
  EXPECT_FALSE(ps::live::isStream(dir.path()));
  EXPECT_FALSE(ps::live::isStream(dir / "missing"));
  EXPECT_TRUE(ps::live::isStream(makeFifo(dir, "fifo")));
  EXPECT_TRUE(ps::live::isStream("/dev/null"));
}

TEST(StreamRead, ReadsAFifoWholeWhateverTheWriterPaces) {
  ps::test::TempDir dir("stream_read");
  const fs::path fifo = makeFifo(dir, "fifo");
  std::thread w = writer(fifo, {"void ", "main() ", "{}\n"}, 100ms);
  auto text = readStream(fifo, {2000ms, 1024});
  w.join();
  ASSERT_TRUE(text) << text.error();
  EXPECT_EQ(*text, "void main() {}\n");
}

TEST(StreamRead, AFifoWithNoWriterFailsAfterTheSilenceLimit) {
  ps::test::TempDir dir("stream_read");
  const fs::path fifo = makeFifo(dir, "fifo");
  const auto start = std::chrono::steady_clock::now();
  auto text = readStream(fifo, {300ms, 1024});
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error(), fifo.string() + " sent nothing for 300 ms (is anything writing to it?)");
  EXPECT_GE(std::chrono::steady_clock::now() - start, 300ms);
}

TEST(StreamRead, AWriterThatStallsIsToldApartFromNone) {
  ps::test::TempDir dir("stream_read");
  const fs::path fifo = makeFifo(dir, "fifo");
  std::thread w([fifo] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    EXPECT_EQ(::write(fd, "x", 1), 1);
    std::this_thread::sleep_for(600ms);
    ::close(fd);
  });
  auto text = readStream(fifo, {200ms, 1024});
  w.join();
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error(), fifo.string() + " stopped sending for 200 ms");
}

TEST(StreamRead, AnEndlessDeviceStopsAtTheSizeLimit) {
  auto text = readStream("/dev/zero", {1000ms, std::size_t{1} << 20});
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error(), "/dev/zero sent more than 1 MiB; the limit for one input");
  auto empty = readStream("/dev/null");
  ASSERT_TRUE(empty) << empty.error();
  EXPECT_EQ(*empty, "");
}

TEST(StreamRead, TextReadingRefusesAFifoInsteadOfBlocking) {
  ps::test::TempDir dir("stream_read");
  const fs::path fifo = makeFifo(dir, "fifo");
  auto text = ps::live::readTextFile(fifo);
  ASSERT_FALSE(text);
  EXPECT_EQ(text.error(), "cannot read " + fifo.string() + ": it is a pipe or a device, not a regular file");
}

TEST(StreamCopies, ATemporaryCopyHoldsTheBytesAndGoesAtTheEnd) {
  ps::test::TempDir dir("stream_copies");
  const fs::path fifo = makeFifo(dir, "fifo");
  fs::path copied;
  {
    auto copies = ps::commands::StreamCopies::temporary({2000ms, 1024});
    std::thread w = writer(fifo, {"#version 330 core\n"}, 50ms);
    auto copy = copies.copy(fifo, "fragment shader", ".frag");
    w.join();
    ASSERT_TRUE(copy) << copy.error();
    copied = *copy;
    EXPECT_EQ(copied.filename(), "fragment-shader-1.frag");
    EXPECT_EQ(readAll(copied), "#version 330 core\n");
    ASSERT_EQ(copies.notes().size(), 1u);
    EXPECT_NE(copies.notes()[0].find("the fragment shader " + fifo.string() + " is a pipe"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(copied));
  EXPECT_FALSE(fs::exists(copied.parent_path()));
}

TEST(StreamCopies, AKeptCopyStaysInTheCacheFolder) {
  ps::test::TempDir dir("stream_copies");
  ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  const fs::path fifo = makeFifo(dir, "fifo");
  fs::path copied;
  {
    auto copies = ps::commands::StreamCopies::kept({2000ms, 1024});
    std::thread w = writer(fifo, {"\x89PNG\r\n\x1a\n rest"}, 50ms);
    auto copy = copies.copy(fifo, "normal map", "");
    w.join();
    ASSERT_TRUE(copy) << copy.error();
    copied = *copy;
  }
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_TRUE(fs::exists(copied));
  EXPECT_EQ(copied.extension(), ".png");
  EXPECT_EQ(copied.parent_path().parent_path(), dir / "cache" / "ProgrammableShading" / "from-pipes");
}

TEST(StreamCopies, ImagesAreKnownByTheirFirstBytes) {
  using ps::commands::imageExtensionOf;
  EXPECT_EQ(imageExtensionOf("\x89PNG\r\n\x1a\n...."), ".png");
  EXPECT_EQ(imageExtensionOf("\xff\xd8\xff\xe0"), ".jpg");
  EXPECT_EQ(imageExtensionOf(std::string("\x76\x2f\x31\x01\x02", 5)), ".exr");
  EXPECT_EQ(imageExtensionOf("#?RADIANCE\n"), ".hdr");
  EXPECT_EQ(imageExtensionOf(std::string("II*\0", 4)), ".tif");
  EXPECT_EQ(imageExtensionOf("\x89PN"), "");
  EXPECT_EQ(imageExtensionOf(""), "");
}

}  // namespace
