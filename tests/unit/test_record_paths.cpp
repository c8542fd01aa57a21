// What an image's record tells of its files, and what a render from a
// record may read (export/record_paths.h): paths stored relative to the
// image or to ~, full or not at all; found next to the image first, then as
// recorded; a file outside the image's folder and the current folder
// (a symbolic link leading out included) flagged. And the GLSL sniff that a
// record's shader files must pass before the compiler sees them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "export/record_paths.h"
#include "shader/glsl_sniff.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using ps::RecordLevel;
using ps::exporting::findRecordedFile;
using ps::exporting::storedPath;

TEST(RecordPaths, RelativeBelowOrNearTheImage) {
  const fs::path home = "/home/alice";
  const fs::path image = "/home/alice/cs148/hw8/out";
  EXPECT_EQ(storedPath("/home/alice/cs148/hw8/out/a.frag", image, RecordLevel::Relative, home), "a.frag");
  EXPECT_EQ(storedPath("/home/alice/cs148/hw8/shaders/phong.frag", image, RecordLevel::Relative, home),
            "../shaders/phong.frag");
  EXPECT_EQ(storedPath("/home/alice/cs148/common/x.glsl", image, RecordLevel::Relative, home), "../../common/x.glsl");
  // Three folders up is no longer "near": the home folder stands in.
  EXPECT_EQ(storedPath("/home/alice/textures/wood.png", image, RecordLevel::Relative, home), "~/textures/wood.png");
  // Outside home and far away: a system file names no user.
  EXPECT_EQ(storedPath("/usr/share/ps/probe.jpg", image, RecordLevel::Relative, home), "/usr/share/ps/probe.jpg");
  EXPECT_EQ(storedPath("/home/alice/cs148/hw8/shaders/phong.frag", image, RecordLevel::Full, home),
            "/home/alice/cs148/hw8/shaders/phong.frag");
}

TEST(RecordPaths, NoUserNameInARelativeRecord) {
  ps::exporting::SceneRecord r;
  r.files = {{"vertex shader", "/home/alice/hw/shaders/default.vert", "h"},
             {"light probe", "/home/alice/Pictures/probe.jpg", "h"}};
  const auto stored = ps::exporting::recordForImage(r, "/home/alice/hw/out", RecordLevel::Relative, "/home/alice");
  for (const auto& f : stored.files) EXPECT_EQ(f.path.find("alice"), std::string::npos) << f.path;
  EXPECT_EQ(stored.files[0].hash, "h");
}

TEST(RecordPaths, LevelsSayWhatTheyReveal) {
  EXPECT_NE(ps::exporting::recordLevelNote(RecordLevel::Full).find("user name"), std::string::npos);
  EXPECT_NE(ps::exporting::recordLevelNote(RecordLevel::None).find("no record"), std::string::npos);
  EXPECT_NE(ps::exporting::recordLevelNote(RecordLevel::Relative).find("relative to the image"), std::string::npos);
}

class RecordFind : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(root_ / "images");
    fs::create_directories(root_ / "work" / "shaders");
    fs::create_directories(root_ / "elsewhere");
    touch(root_ / "images" / "next.frag");
    touch(root_ / "work" / "shaders" / "cwd.frag");
    touch(root_ / "elsewhere" / "secret.frag");
    fs::create_symlink(root_ / "elsewhere" / "secret.frag", root_ / "images" / "link.frag");
  }
  static void touch(const fs::path& p) { std::ofstream(p) << "void main() {}\n"; }
  ps::test::TempDir root_{"ps_record_find"};
  fs::path images() const { return root_ / "images"; }
  fs::path work() const { return root_ / "work"; }
};

TEST_F(RecordFind, RelativeNextToTheImageThenFromTheCurrentFolder) {
  auto a = findRecordedFile("next.frag", images(), work(), "/nonexistent");
  EXPECT_EQ(a.path, images() / "next.frag");
  EXPECT_EQ(a.how, "next to the image");
  EXPECT_FALSE(a.outside);
  auto b = findRecordedFile("shaders/cwd.frag", images(), work(), "/nonexistent");
  EXPECT_EQ(b.path, work() / "shaders/cwd.frag");
  EXPECT_NE(b.how.find("current folder"), std::string::npos);
  EXPECT_FALSE(b.outside);
  EXPECT_TRUE(findRecordedFile("nowhere.frag", images(), work(), "/nonexistent").path.empty());
}

TEST_F(RecordFind, AbsoluteTriesTheImagesFolderFirstAndFlagsOutside) {
  const auto abs = (root_ / "elsewhere" / "secret.frag").string();
  auto a = findRecordedFile(abs, images(), work(), "/nonexistent");
  EXPECT_EQ(a.path, fs::path(abs));
  EXPECT_EQ(a.how, "as recorded");
  EXPECT_TRUE(a.outside);
  // The same name beside the image wins, and is inside.
  touch(images() / "secret.frag");
  auto b = findRecordedFile(abs, images(), work(), "/nonexistent");
  EXPECT_EQ(b.path, images() / "secret.frag");
  EXPECT_FALSE(b.outside);
}

TEST_F(RecordFind, HomePathsAndSymlinksLeadingOutAreOutside) {
  auto h = findRecordedFile("~/secret.frag", images(), work(), root_ / "elsewhere");
  EXPECT_EQ(h.path, root_ / "elsewhere" / "secret.frag");
  EXPECT_TRUE(h.outside);
  auto l = findRecordedFile("link.frag", images(), work(), "/nonexistent");
  EXPECT_EQ(l.path, images() / "link.frag");
  EXPECT_TRUE(l.outside) << "a link inside the image's folder that leads out is outside";
  auto dots = findRecordedFile("../elsewhere/secret.frag", images(), work(), "/nonexistent");
  EXPECT_TRUE(dots.outside);
}

TEST(GlslSniff, ShadersPass) {
  EXPECT_TRUE(ps::live::looksLikeGlsl("#version 330 core\nvoid main() {}\n"));
  EXPECT_TRUE(ps::live::looksLikeGlsl("// header\n/* block\n comment */\n  uniform float t;\n"));
  EXPECT_TRUE(ps::live::looksLikeGlsl("\xEF\xBB\xBFvec3 helper(vec3 v) { return v; }\n"));
  EXPECT_TRUE(ps::live::looksLikeGlsl("mat3x4 m;"));
  EXPECT_TRUE(ps::live::looksLikeGlsl("  #  define X 1\n"));
  EXPECT_TRUE(ps::live::looksLikeGlsl(""));
}

TEST(GlslSniff, OtherTextFails) {
  EXPECT_FALSE(ps::live::looksLikeGlsl("root:x:0:0:root:/root:/bin/bash\n"));
  EXPECT_FALSE(ps::live::looksLikeGlsl("#!/bin/sh\necho hi\n"));
  EXPECT_FALSE(ps::live::looksLikeGlsl("# A heading\n"));
  EXPECT_FALSE(ps::live::looksLikeGlsl("[core]\n\trepositoryformatversion = 0\n"));
  EXPECT_FALSE(ps::live::looksLikeGlsl("-----BEGIN OPENSSH PRIVATE KEY-----\n"));
  EXPECT_FALSE(ps::live::looksLikeGlsl("{\"format\": 2}"));
}

}  // namespace
