#include "cli/data_paths.h"

#include <gtest/gtest.h>

#include "temp_dir.h"

#include <chrono>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ps::cli::resolveDataPath;

// A fresh directory under the system temp dir, removed with everything in it.
// Each test gets its own directory, named after this suite.
class TempDir : public ps::test::TempDir {
 public:
  TempDir() : ps::test::TempDir("ps_data_paths") {}
};

// Switches the current directory for one scope and always switches back.
class ScopedCurrentDir {
 public:
  explicit ScopedCurrentDir(const fs::path& dir) : saved_(fs::current_path()) { fs::current_path(dir); }
  ~ScopedCurrentDir() {
    std::error_code ec;
    fs::current_path(saved_, ec);
  }
  ScopedCurrentDir(const ScopedCurrentDir&) = delete;
  ScopedCurrentDir& operator=(const ScopedCurrentDir&) = delete;

 private:
  fs::path saved_;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A relative name that nobody's current directory holds.
const std::string kName = "ps_unit_test_shaders/unlikely_name_1f3a.frag";

TEST(DataPath, FindsAFileInTheOnlyDataDir) {
  TempDir tmp;
  tmp.write("data", kName, "only");
  const auto found = resolveDataPath(kName, {tmp.path() / "data"});
  ASSERT_TRUE(found.ok()) << found.error();
  EXPECT_EQ(readAll(*found), "only");
  EXPECT_TRUE(fs::equivalent(*found, tmp.path() / "data" / kName));
}

TEST(DataPath, DataDirsAreTriedInOrder) {
  TempDir tmp;
  tmp.write("first", kName, "first");
  tmp.write("second", kName, "second");
  const auto found = resolveDataPath(kName, {tmp.path() / "first", tmp.path() / "second"});
  ASSERT_TRUE(found.ok()) << found.error();
  EXPECT_EQ(readAll(*found), "first");

  const auto reversed = resolveDataPath(kName, {tmp.path() / "second", tmp.path() / "first"});
  ASSERT_TRUE(reversed.ok()) << reversed.error();
  EXPECT_EQ(readAll(*reversed), "second");
}

TEST(DataPath, SkipsDataDirsThatLackTheFile) {
  TempDir tmp;
  tmp.write("later", kName, "later");
  const auto found = resolveDataPath(kName, {tmp.path() / "missing", tmp.path() / "empty", tmp.path() / "later"});
  ASSERT_TRUE(found.ok()) << found.error();
  EXPECT_EQ(readAll(*found), "later");
}

TEST(DataPath, CurrentDirectoryComesBeforeTheDataDirs) {
  TempDir tmp;
  tmp.write("cwd", kName, "cwd");
  tmp.write("data", kName, "data");
  const fs::path dataDir = tmp.path() / "data";
  {
    ScopedCurrentDir inside(tmp.path() / "cwd");
    const auto found = resolveDataPath(kName, {dataDir});
    ASSERT_TRUE(found.ok()) << found.error();
    EXPECT_EQ(readAll(*found), "cwd");
  }
  {
    // Without the file in the current directory, the data dir supplies it.
    ScopedCurrentDir inside(tmp.path());
    const auto found = resolveDataPath(kName, {dataDir});
    ASSERT_TRUE(found.ok()) << found.error();
    EXPECT_EQ(readAll(*found), "data");
  }
}

TEST(DataPath, AbsolutePathThatExistsIsReturnedAsIs) {
  TempDir tmp;
  const fs::path file = tmp.write("abs", "here.png", "abs");
  ASSERT_TRUE(file.is_absolute());
  tmp.write("data", file.relative_path(), "decoy");  // must not be consulted
  const auto found = resolveDataPath(file.string(), {tmp.path() / "data"});
  ASSERT_TRUE(found.ok()) << found.error();
  EXPECT_EQ(*found, file);
}

TEST(DataPath, AbsolutePathThatIsMissingFailsWithoutSearchingDataDirs) {
  TempDir tmp;
  const fs::path missing = tmp.path() / "nowhere" / "gone.png";
  // A data dir holding the same path re-rooted under it must not be used.
  tmp.write("data", missing.relative_path(), "decoy");
  const auto found = resolveDataPath(missing.string(), {tmp.path() / "data"});
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().find(missing.string()), std::string::npos) << found.error();
}

TEST(DataPath, ErrorListsEveryPlaceTried) {
  TempDir tmp;
  const std::vector<fs::path> dirs{tmp.path() / "one", tmp.path() / "two", tmp.path() / "three"};
  const auto found = resolveDataPath(kName, dirs);
  ASSERT_FALSE(found.ok());
  const std::string& message = found.error();
  EXPECT_NE(message.find(kName), std::string::npos) << message;
  // The current directory first, then every data dir in the order given.
  const std::string inCwd = (fs::current_path() / kName).string();
  const std::size_t cwdAt = message.find(inCwd);
  EXPECT_NE(cwdAt, std::string::npos) << message;
  std::size_t previous = cwdAt;
  for (const auto& dir : dirs) {
    const std::size_t at = message.find((dir / kName).string());
    ASSERT_NE(at, std::string::npos) << "missing " << (dir / kName) << " in:\n" << message;
    EXPECT_GT(at, previous) << message;
    previous = at;
  }
}

TEST(DataPath, ErrorWithNoDataDirsStillNamesTheCurrentDirectory) {
  const auto found = resolveDataPath(kName, {});
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().find((fs::current_path() / kName).string()), std::string::npos) << found.error();
}

TEST(DataPath, EmptyNameIsAnError) {
  TempDir tmp;
  const auto found = resolveDataPath("", {tmp.path()});
  ASSERT_FALSE(found.ok());
  EXPECT_FALSE(found.error().empty());
}

TEST(DataPath, ADirectoryIsNamedAsOneNotAsMissing) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path() / "cwd" / "adir");
  ScopedCurrentDir inside(tmp.path() / "cwd");
  const auto found = resolveDataPath("adir", {tmp.path() / "data"});
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error(), "adir is a directory, not a file");
}

TEST(DataPath, ADirectoryInADataDirNamesWhereItIs) {
  TempDir tmp;
  const fs::path dir = tmp.path() / "data" / kName;
  fs::create_directories(dir);
  const auto found = resolveDataPath(kName, {tmp.path() / "data"});
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error(), kName + " is a directory, not a file (" + dir.string() + ")");
}

TEST(DataPath, AnAbsoluteDirectoryIsNamedAsOne) {
  TempDir tmp;
  const auto found = resolveDataPath(tmp.path().string(), {});
  ASSERT_FALSE(found.ok());
  EXPECT_EQ(found.error(), tmp.path().string() + " is a directory, not a file");
}

TEST(DataPath, TheFirstPlaceWithTheNameDecidesEvenForADirectory) {
  // A file of that name further down the search is not used: the directory
  // is what the user's own folder holds, and most likely what was meant.
  TempDir tmp;
  fs::create_directories(tmp.path() / "first" / kName);
  tmp.write("second", kName, "second");
  const auto found = resolveDataPath(kName, {tmp.path() / "first", tmp.path() / "second"});
  ASSERT_FALSE(found.ok());
  EXPECT_NE(found.error().find("is a directory"), std::string::npos) << found.error();
  // A file before the directory is found as before.
  const auto reversed = resolveDataPath(kName, {tmp.path() / "second", tmp.path() / "first"});
  ASSERT_TRUE(reversed.ok()) << reversed.error();
  EXPECT_EQ(readAll(*reversed), "second");
}

TEST(DataPath, DefaultDataDirsIncludeTheSourceTree) {
  const auto dirs = ps::cli::defaultDataDirs();
  ASSERT_FALSE(dirs.empty());
  bool hasSource = false;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (fs::equivalent(dir, PS_SOURCE_DIR, ec)) hasSource = true;
  }
  EXPECT_TRUE(hasSource);
}

TEST(DataPath, DefaultDataDirsFindTheShippedShader) {
  // Wherever the tests run from, the handout's default vertex shader resolves.
  const auto found = resolveDataPath("shaders/default.vert", ps::cli::defaultDataDirs());
  ASSERT_TRUE(found.ok()) << found.error();
  EXPECT_TRUE(fs::is_regular_file(*found));
}

}  // namespace
