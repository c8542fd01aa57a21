// The Open dialog's model (ui/file_listing.h, ui/file_browser.h), on real
// folders: sorting, filters, hidden files, links, folders that cannot be
// read, and what a typed path or a Save as name means.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "temp_dir.h"
#include "ui/file_browser.h"
#include "ui/file_listing.h"

namespace {

namespace fs = std::filesystem;
using namespace ps::ui;

std::vector<std::string> names(const std::vector<DirEntry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.name + (e.directory ? "/" : ""));
  return out;
}

class FileListing : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"b.frag", "A.vert", "c.GLSL", "notes.txt", "Photo.PNG", "probe.hdr", ".hidden.frag"})
      dir_.write("", f, "x");
    fs::create_directories(dir_ / "zeta");
    fs::create_directories(dir_ / "Alpha");
    fs::create_directories(dir_ / ".git");
  }
  ps::test::TempDir dir_{"file_listing"};
  std::vector<FileFilter> filters_ = standardFilters();
};

TEST_F(FileListing, FoldersFirstThenFilesEachSortedIgnoringCase) {
  auto all = listDirectory(dir_.path(), {&filters_[kAllFilesFilter], false});
  ASSERT_TRUE(all) << all.error();
  EXPECT_EQ(names(*all), (std::vector<std::string>{"Alpha/", "zeta/", "A.vert", "b.frag", "c.GLSL", "notes.txt",
                                                    "Photo.PNG", "probe.hdr"}));
}

TEST_F(FileListing, FiltersMatchExtensionsIgnoringCaseAndKeepFolders) {
  auto shaders = listDirectory(dir_.path(), {&filters_[kShaderFilter], false});
  ASSERT_TRUE(shaders);
  EXPECT_EQ(names(*shaders), (std::vector<std::string>{"Alpha/", "zeta/", "A.vert", "b.frag", "c.GLSL"}));
  auto images = listDirectory(dir_.path(), {&filters_[kImageFilter], false});
  ASSERT_TRUE(images);
  EXPECT_EQ(names(*images), (std::vector<std::string>{"Alpha/", "zeta/", "Photo.PNG", "probe.hdr"}));
  EXPECT_TRUE(filters_[kImageFilter].accepts("x.TIFF"));
  EXPECT_FALSE(filters_[kShaderFilter].accepts("frag"));  // a name, not an extension
}

TEST_F(FileListing, HiddenEntriesOnlyWhenAskedFor) {
  auto shown = listDirectory(dir_.path(), {&filters_[kShaderFilter], true});
  ASSERT_TRUE(shown);
  EXPECT_EQ(names(*shown), (std::vector<std::string>{".git/", "Alpha/", "zeta/", ".hidden.frag", "A.vert", "b.frag",
                                                     "c.GLSL"}));
}

TEST_F(FileListing, LinksToFoldersAreFoldersAndBrokenLinksSaySo) {
  fs::create_directory_symlink(dir_ / "zeta", dir_ / "link-dir");
  fs::create_symlink(dir_ / "b.frag", dir_ / "link.frag");
  fs::create_symlink(dir_ / "missing.frag", dir_ / "dangling.frag");
  auto listed = listDirectory(dir_.path(), {&filters_[kShaderFilter], false});
  ASSERT_TRUE(listed);
  EXPECT_EQ(names(*listed), (std::vector<std::string>{"Alpha/", "link-dir/", "zeta/", "A.vert", "b.frag", "c.GLSL",
                                                      "dangling.frag", "link.frag"}));
  for (const auto& e : *listed) {
    EXPECT_EQ(e.symlink, e.name.rfind("link", 0) == 0 || e.name == "dangling.frag") << e.name;
    EXPECT_EQ(e.broken, e.name == "dangling.frag") << e.name;
  }
  FileBrowser browser(dir_.path(), kShaderFilter);
  for (const auto& e : browser.entries()) {
    if (e.name != "dangling.frag") continue;
    EXPECT_FALSE(browser.activate(e).has_value());
    EXPECT_NE(browser.error().find("does not exist"), std::string::npos) << browser.error();
  }
}

TEST_F(FileListing, MissingFoldersAndFilesAreErrorsInWords) {
  auto missing = listDirectory(dir_ / "nope", {});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("no folder"), std::string::npos) << missing.error();
  auto file = listDirectory(dir_ / "b.frag", {});
  ASSERT_FALSE(file);
  EXPECT_NE(file.error().find("not a folder"), std::string::npos) << file.error();
}

// The check runs as a user without the right to read the folder: as root
// (who may read anything) a child process drops to "nobody" first.
TEST_F(FileListing, AFolderWithoutReadPermissionIsAnErrorNotACrash) {
  const fs::path locked = dir_ / "locked";
  fs::create_directories(locked);
  dir_.write("locked", "inside.frag", "x");
  ASSERT_EQ(::chmod(locked.c_str(), 0), 0);
  ASSERT_EQ(::chmod(dir_.path().c_str(), 0755), 0);
  const pid_t child = fork();
  if (child == 0) {
    if (::geteuid() == 0 && ::setuid(65534) != 0) _exit(3);
    FileBrowser browser(locked, kShaderFilter);
    const bool ok = browser.entries().empty() && browser.error().find("Permission denied") != std::string::npos &&
                    browser.dir() == locked;
    browser.up();  // and the way out still works
    _exit(ok && browser.error().empty() && browser.dir() == dir_.path() ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ::chmod(locked.c_str(), 0755);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error in words for the locked folder, 3: could not drop root";
}

TEST_F(FileListing, TypedPathsGoToFoldersOrChooseFiles) {
  FileBrowser browser(dir_.path(), kShaderFilter);
  EXPECT_FALSE(browser.enter("Alpha").has_value());
  EXPECT_EQ(browser.dir(), dir_ / "Alpha");
  EXPECT_TRUE(browser.error().empty());
  EXPECT_EQ(browser.enter("../b.frag"), dir_ / "b.frag");
  EXPECT_FALSE(browser.enter("ghost.frag").has_value());
  EXPECT_NE(browser.error().find("no file or folder"), std::string::npos) << browser.error();
  EXPECT_FALSE(browser.enter((dir_ / "zeta").string()).has_value());
  EXPECT_EQ(browser.dir(), dir_ / "zeta");
  browser.up();
  EXPECT_EQ(browser.dir(), dir_.path());
  browser.up();
  EXPECT_EQ(browser.dir(), dir_.path().parent_path());
}

TEST_F(FileListing, SaveAsNamesGetTheExtensionAndMustNameAFile) {
  EXPECT_EQ(*saveTarget(dir_.path(), "mine", ".frag"), dir_ / "mine.frag");
  EXPECT_EQ(*saveTarget(dir_.path(), "mine.glsl", ".frag"), dir_ / "mine.glsl");
  EXPECT_EQ(*saveTarget(dir_.path(), "Alpha/x", ".vert"), dir_ / "Alpha" / "x.vert");
  EXPECT_FALSE(saveTarget(dir_.path(), "", ".frag"));
  EXPECT_FALSE(saveTarget(dir_.path(), "Alpha/", ".frag"));
  EXPECT_FALSE(saveTarget(dir_.path(), "nowhere/x", ".frag"));
}

}  // namespace
