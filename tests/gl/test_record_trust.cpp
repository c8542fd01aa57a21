// Image records through the real binary: what a shared picture tells (paths
// relative to the image by default, full with --record full, nothing with
// --record none), and what a stranger's record may make the program read:
// a file outside the image's folder and the current folder is listed and
// not read without --allow-outside-paths, a file that is not GLSL never
// reaches the compiler, the compiler's messages about a record's files do
// not quote them, and a hostile number is refused in words.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "export/scene_record.h"
#include "gl_fixture.h"
#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using json = nlohmann::json;
using test::RunResult;
using test::runProgram;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h
constexpr const char* kSecret = "TOPSECRET_7f3a";

class RecordTrust : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string stamp = std::to_string(::getpid()) + "_" + info->name();
    dir_ = fs::temp_directory_path() / ("ps_record_" + stamp);
    outside_ = fs::temp_directory_path() / ("ps_record_outside_" + stamp);
    fs::remove_all(dir_);
    fs::remove_all(outside_);
    ASSERT_TRUE(fs::create_directories(dir_ / "out"));
    ASSERT_TRUE(fs::create_directories(outside_));
    for (const char* name : {"default.vert", "phong.frag"})
      fs::copy_file(test::sourcePath(std::string("shaders/") + name), dir_ / name);
    for (const char* name : {"lightprobe.jpg", "normalmap.png"})
      fs::copy_file(test::sourcePath(std::string("images/") + name), dir_ / name);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
    fs::remove_all(outside_, ec);
  }

  RunResult render(const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"render", (dir_ / "default.vert").string(), (dir_ / "phong.frag").string(),
                                  (dir_ / "lightprobe.jpg").string(), (dir_ / "normalmap.png").string(),
                                  "--plane-quads", "8", "--size", "16x16", "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runProgram(args);
  }
  json recordOf(const fs::path& image) {
    auto metadata = io::readImageMetadata(image);
    EXPECT_TRUE(metadata) << metadata.error();
    if (!metadata || !metadata->count(exporting::kSceneRecordKey)) return json();
    return json::parse(metadata->at(exporting::kSceneRecordKey));
  }
  // An image carrying `record` as its scene record, as a stranger could make one.
  fs::path imageWith(const json& record) {
    const fs::path file = dir_ / "crafted.png";
    io::WriteOptions write;
    write.metadata.push_back({exporting::kSceneRecordKey, record.dump()});
    EXPECT_TRUE(io::writeImage(file, test::solidImage(4, 4, {0.5f, 0.5f, 0.5f}), write));
    return file;
  }
  // A good record from a real render, to edit.
  json goodRecord() {
    const fs::path shot = dir_ / "good.png";
    EXPECT_EQ(render(shot).exitCode, 0);
    return recordOf(shot);
  }
  static json& fileOf(json& record, const std::string& role) {
    for (auto& f : record["files"])
      if (f["role"] == role) return f;
    ADD_FAILURE() << "no " << role;
    return record;
  }

  fs::path dir_, outside_;
};

TEST_F(RecordTrust, ByDefaultPathsAreRelativeToTheImage) {
  PS_REQUIRE_GL_CONTEXT();
  const json record = goodRecord();
  ASSERT_TRUE(record.is_object());
  EXPECT_EQ(record["format"], 2);
  for (const auto& f : record["files"]) {
    const std::string path = f["path"];
    EXPECT_FALSE(fs::path(path).is_absolute()) << path;
    EXPECT_EQ(path.find(dir_.filename().string()), std::string::npos) << path << " names the folder above the image";
  }
  EXPECT_EQ(fileOf(const_cast<json&>(record), "fragment shader")["path"], "phong.frag");
  // And it renders again, from another current folder.
  const RunResult again = runProgram({"render", "--from-image", (dir_ / "good.png").string(), "--out",
                                      (dir_ / "again.png").string()});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("using the fragment shader " + (dir_ / "phong.frag").string() + " (next to the image)"),
            std::string::npos)
      << again.output;
}

TEST_F(RecordTrust, FilesNearTheImageAreStoredRelativeButReadOnlyFromInside) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path shot = dir_ / "out" / "shot.png";
  ASSERT_EQ(render(shot).exitCode, 0);
  json record = recordOf(shot);
  EXPECT_EQ(fileOf(record, "fragment shader")["path"], "../phong.frag");
  // From a current folder that does not hold them, "../" leads outside the
  // image's folder: listed, not read.
  const RunResult run = runProgram({"render", "--from-image", shot.string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("fragment shader " + (dir_ / "phong.frag").string()), std::string::npos) << run.output;
  const RunResult allowed = runProgram(
      {"render", "--from-image", shot.string(), "--allow-outside-paths", "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(allowed.exitCode, 0) << allowed.output;
}

TEST_F(RecordTrust, FullKeepsAbsolutePathsAndNoneWritesNoRecord) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path full = dir_ / "out" / "full.png", none = dir_ / "out" / "none.png";
  ASSERT_EQ(render(full, {"--record", "full"}).exitCode, 0);
  json record = recordOf(full);
  EXPECT_EQ(fileOf(record, "fragment shader")["path"], (dir_ / "phong.frag").string());
  ASSERT_EQ(render(none, {"--record", "none"}).exitCode, 0);
  auto metadata = io::readImageMetadata(none);
  ASSERT_TRUE(metadata);
  EXPECT_EQ(metadata->count(exporting::kSceneRecordKey), 0u);
  const RunResult run = runProgram({"render", "--from-image", none.string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("holds no ProgrammableShading scene record"), std::string::npos) << run.output;
  EXPECT_EQ(runProgram({"render", "--record", "some", "--out", "x.png"}).exitCode, kExitInput);
}

TEST_F(RecordTrust, AFileOutsideIsListedAndNotRead) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path secret = outside_ / "notes.txt";
  std::ofstream(secret) << "root:x:0:0:" << kSecret << "\n";
  json record = goodRecord();
  fileOf(record, "fragment shader")["path"] = secret.string();
  const fs::path image = imageWith(record);
  const RunResult run = runProgram({"render", "--from-image", image.string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("fragment shader " + secret.string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--allow-outside-paths"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find(kSecret), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));

  // Allowed, it is still not GLSL, so the compiler never sees it.
  const RunResult allowed = runProgram(
      {"render", "--from-image", image.string(), "--allow-outside-paths", "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(allowed.exitCode, kExitInput);
  EXPECT_NE(allowed.output.find("does not look like GLSL"), std::string::npos) << allowed.output;
  EXPECT_EQ(allowed.output.find(kSecret), std::string::npos) << allowed.output;
}

TEST_F(RecordTrust, ASymlinkLeadingOutIsOutside) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path target = outside_ / "real.frag";
  fs::copy_file(dir_ / "phong.frag", target);
  fs::create_symlink(target, dir_ / "link.frag");
  json record = goodRecord();
  fileOf(record, "fragment shader")["path"] = "link.frag";
  const RunResult run =
      runProgram({"render", "--from-image", imageWith(record).string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("--allow-outside-paths"), std::string::npos) << run.output;
}

TEST_F(RecordTrust, CompilerMessagesAboutARecordsFilesQuoteNothing) {
  PS_REQUIRE_GL_CONTEXT();
  std::ofstream(dir_ / "bad.frag") << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(" << kSecret
                                            << "); }\n";
  json record = goodRecord();
  fileOf(record, "fragment shader")["path"] = "bad.frag";
  const RunResult run =
      runProgram({"render", "--from-image", imageWith(record).string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("bad.frag:3"), std::string::npos) << "the error still names the file and line:\n"
                                                              << run.output;
  EXPECT_EQ(run.output.find(kSecret), std::string::npos) << run.output;
}

TEST_F(RecordTrust, HostileNumbersAreRefused) {
  PS_REQUIRE_GL_CONTEXT();
  json record = goodRecord();
  record["samples"] = -3;
  const RunResult run =
      runProgram({"render", "--from-image", imageWith(record).string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("samples -3"), std::string::npos) << run.output;
}

}  // namespace
