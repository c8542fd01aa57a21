// The editor and the disk agree, in a real window (1600x1000 on llvmpipe,
// so frames are slow) driven by xdotool, with the editor focused and not:
// - a buffer without unsaved text follows an outside edit (sed -i), and the
//   next typing and Ctrl+S build on the outside text;
// - a buffer with unsaved text shows the conflict bar instead, Ctrl+S then
//   writes nothing, and Overwrite, Reload from disk and Show the difference
//   each do what they say;
// - a file deleted while open keeps its unsaved text, and Ctrl+S writes it
//   again;
// - a click on a Log row, and --edit FILE:LINE:COL at start, put the cursor
//   at that line and column (what is typed next lands there).
// Buttons are found by their labels in the program's item map (PS_UI_MAP).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gui_test.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

// For what leaves no trace to wait on (a save that must not happen).
void settle() { std::this_thread::sleep_for(std::chrono::milliseconds(2500)); }

// One field ("dirty", "conflict", "revision", "line", "column") of the
// editor tab's state in the item map, or -1.
int tabField(const GuiSession& app, const std::string& field) {
  const auto state = app.state("tab phong.frag");
  if (!state) return -1;
  const auto at = state->find(field + "=");
  return at == std::string::npos ? -1 : std::atoi(state->c_str() + at + field.size() + 1);
}

bool waitForTab(const GuiSession& app, const std::string& field, int value) {
  return waitFor([&] { return tabField(app, field) == value; }, std::chrono::seconds(30));
}

// Line n (1-based) of text, without its newline.
std::string lineOf(const std::string& text, int n) {
  std::stringstream in(text);
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) {
  }
  return line;
}

class EditorDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-editor-disk-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "shaders");
    const fs::path src(PS_SOURCE_DIR);
    fs::copy_file(src / "shaders/default.vert", dir_ / "shaders/default.vert");
    fs::copy_file(src / "shaders/phong.frag", dir_ / "shaders/phong.frag");
    frag_ = dir_ / "shaders/phong.frag";
    original_ = readFile(frag_);
    ASSERT_NE(original_.find("Phong reflection"), std::string::npos);
    outside_ = original_;
    outside_.replace(outside_.find("Phong reflection"), 16, "PHONG REFLECTION");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_, ec);
  }

  std::unique_ptr<GuiSession> start(std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--window-size", "1600x1000"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"shaders/default.vert", "shaders/phong.frag"});
    // The real fonts: these tests find what they click in the item map.
    auto app = std::make_unique<GuiSession>(dir_, args, GuiSession::Environment{{"PS_FONT", ""}});
    if (!app->hasWindow()) return app;
    // The first frames and builds, and the first item map.
    waitFor([&] { return app->findWindow("Editor/##code").has_value(); }, std::chrono::seconds(30));
    return app;
  }
  // A click into the code, which gives the editor the keyboard.
  void clickCode(GuiSession& app) {
    const auto code = app.findWindow("Editor/##code");
    ASSERT_TRUE(code.has_value()) << "the item map has no code editor; log:\n" << app.log();
    app.moveMouse(code->centreX(), code->centreY());
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    app.drag(1, code->centreX(), code->centreY(), code->centreX(), code->centreY());
  }
  // A click on the Log's empty space, which takes the keyboard from the editor.
  void clickAway(GuiSession& app) {
    const auto log = app.findWindow("Log");
    ASSERT_TRUE(log.has_value());
    const int x = log->centreX(), y = int(log->y1) - 20;
    app.moveMouse(x, y);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    app.drag(1, x, y, x, y);
  }
  void outsideEdit() {
    const std::string cmd = "sed -i 's/Phong reflection/PHONG REFLECTION/' '" + frag_.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    ASSERT_EQ(readFile(frag_), outside_);
  }
  // Types a line at the top of the file.
  void typeAtTop(GuiSession& app, const std::string& text) {
    app.key("ctrl+Home");
    ASSERT_TRUE(waitForTab(app, "line", 1)) << "Ctrl+Home did not reach the editor: " << app.state("tab phong.frag").value_or("?");
    ASSERT_EQ(tabField(app, "column"), 1);
    app.typeBurst({text, "@Return"}, 20);
  }
  bool savedAs(const std::string& want) {
    return waitFor([&] { return readFile(frag_) == want; }, std::chrono::seconds(20));
  }

  void cleanBufferFollows(bool focused);
  void dirtyBufferConflicts(bool focused);

  fs::path dir_, frag_;
  std::string original_, outside_;
};

void EditorDisk::cleanBufferFollows(bool focused) {
  auto app = start();
  ASSERT_TRUE(app->hasWindow()) << app->log();
  clickCode(*app);
  if (!focused) clickAway(*app);
  const int revision = tabField(*app, "revision");
  outsideEdit();
  ASSERT_TRUE(waitFor([&] { return tabField(*app, "revision") > revision; }, std::chrono::seconds(30)))
      << "the tab never took the outside edit; log:\n" << app->log();
  EXPECT_EQ(tabField(*app, "dirty"), 0);
  EXPECT_EQ(tabField(*app, "conflict"), 0);
  if (!focused) clickCode(*app);
  typeAtTop(*app, "// after the outside edit");
  app->key("ctrl+s");
  const std::string want = "// after the outside edit\n" + outside_;
  EXPECT_TRUE(savedAs(want)) << "the editor did not take the outside edit; the file holds:\n"
                             << readFile(frag_).substr(0, 200) << "\nlog:\n" << app->log();
}

TEST_F(EditorDisk, CleanFocusedBufferFollowsTheDisk) { cleanBufferFollows(true); }
TEST_F(EditorDisk, CleanUnfocusedBufferFollowsTheDisk) { cleanBufferFollows(false); }

void EditorDisk::dirtyBufferConflicts(bool focused) {
  auto app = start();
  ASSERT_TRUE(app->hasWindow()) << app->log();
  clickCode(*app);
  typeAtTop(*app, "// mine");
  // Until the keys are in the buffer it is clean, and a clean buffer
  // rightly follows the disk: the outside edit must come after them.
  ASSERT_TRUE(waitForTab(*app, "dirty", 1)) << app->log();
  if (!focused) clickAway(*app);
  outsideEdit();
  ASSERT_TRUE(waitForTab(*app, "conflict", 1)) << "no conflict; log:\n" << app->log();
  ASSERT_TRUE(waitFor([&] { return app->findItem("Overwrite", "Editor").has_value(); }, std::chrono::seconds(20)))
      << "no conflict bar; log:\n" << app->log();
  if (focused) {
    app->key("ctrl+s");
    settle();
    EXPECT_EQ(readFile(frag_), outside_) << "Ctrl+S wrote over the outside edit without asking";
    // Show the difference, then overwrite from there.
    ASSERT_TRUE(app->clickItem("Show the difference", "Editor"));
    ASSERT_TRUE(waitFor([&] { return app->findWindow("Difference").has_value(); }, std::chrono::seconds(20)));
    if (const char* out = std::getenv("PS_SCREENSHOT_OUT")) app->capture(out);
    ASSERT_TRUE(app->clickItem("Overwrite with mine", "Difference"));
    const bool overwritten = savedAs("// mine\n" + original_);
    if (!overwritten) app->capture(dir_ / "not-overwritten.png");
    EXPECT_TRUE(overwritten) << "see " << (dir_ / "not-overwritten.png") << "; the file holds:\n"
                             << readFile(frag_).substr(0, 200);
    EXPECT_TRUE(waitFor([&] { return !app->findWindow("Difference").has_value(); }, std::chrono::seconds(10)));
    EXPECT_FALSE(app->findItem("Overwrite", "Editor").has_value()) << "the conflict bar stayed after Overwrite";
  } else {
    EXPECT_EQ(readFile(frag_), outside_);
    ASSERT_TRUE(app->clickItem("Reload from disk", "Editor"));
    ASSERT_TRUE(waitForTab(*app, "conflict", 0));
    EXPECT_EQ(tabField(*app, "dirty"), 0);
    EXPECT_EQ(readFile(frag_), outside_) << "Reload from disk must not write";
    clickCode(*app);
    typeAtTop(*app, "// after reload");
    app->key("ctrl+s");
    EXPECT_TRUE(savedAs("// after reload\n" + outside_)) << "the editor did not take the disk's text on Reload:\n"
                                                         << readFile(frag_).substr(0, 200);
  }
}

TEST_F(EditorDisk, DirtyFocusedBufferConflictsAndSaveAsks) { dirtyBufferConflicts(true); }
TEST_F(EditorDisk, DirtyUnfocusedBufferConflictsAndReloadTakesTheDisk) { dirtyBufferConflicts(false); }

// A file deleted while it is open with unsaved edits: the tab says so, the
// program on screen stays, and Ctrl+S writes the file again with the edits,
// which then build. Nothing typed is lost.
TEST_F(EditorDisk, AFileDeletedWhileOpenKeepsTheEditsAndSaveWritesItAgain) {
  auto app = start();
  ASSERT_TRUE(app->hasWindow()) << app->log();
  clickCode(*app);
  typeAtTop(*app, "// typed before the file went");
  ASSERT_TRUE(waitForTab(*app, "dirty", 1)) << app->state("tab phong.frag").value_or("?");
  fs::remove(frag_);
  ASSERT_TRUE(waitForTab(*app, "deleted", 1)) << "the tab never said the file is gone: "
                                               << app->state("tab phong.frag").value_or("?");
  EXPECT_EQ(tabField(*app, "dirty"), 1) << "the unsaved edit is gone";
  const std::string shaders = app->state("shaders").value_or("");
  EXPECT_NE(shaders.find("fallback=0"), std::string::npos) << "the program on screen should stay: " << shaders;
  app->key("ctrl+s");
  const std::string want = "// typed before the file went\n" + original_;
  EXPECT_TRUE(savedAs(want)) << "Ctrl+S did not write the file again with the edit; it holds:\n"
                             << readFile(frag_).substr(0, 200) << "\nlog:\n" << app->log();
  EXPECT_TRUE(waitForTab(*app, "deleted", 0));
  EXPECT_TRUE(waitFor([&] { return app->state("shaders").value_or("").find("ok=1") != std::string::npos; },
                      std::chrono::seconds(30)))
      << app->state("shaders").value_or("?");
}

TEST_F(EditorDisk, LogRowPutsTheCursorOnTheLine) {
  std::string broken = original_;
  const auto at = broken.find("void main() {\n");
  ASSERT_NE(at, std::string::npos);
  broken.insert(at + 14, "    vec3 oops = undefinedThing;\n");
  writeFile(frag_, broken);
  auto app = start();
  ASSERT_TRUE(app->hasWindow()) << app->log();
  // Where the driver puts the error: the program prints the build's report
  // at start, "shaders/phong.frag:LINE:COL: error: ...".
  const std::string log = app->log();
  const auto report = log.find("shaders/phong.frag:");
  ASSERT_NE(report, std::string::npos) << log;
  int line = 0, column = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + report, "shaders/phong.frag:%d:%d:", &line, &column), 2) << log;
  ASSERT_GT(column, 0) << log;

  ASSERT_TRUE(app->clickItem("##row", "Log")) << "no Log row; log:\n" << app->log();
  ASSERT_TRUE(waitForTab(*app, "line", line)) << "the cursor never went to line " << line;
  EXPECT_EQ(tabField(*app, "column"), column);
  app->typeBurst({"Q"}, 20);
  app->key("ctrl+s");
  ASSERT_TRUE(waitFor([&] { return readFile(frag_) != broken; }, std::chrono::seconds(20))) << app->log();
  std::string want = lineOf(broken, line);
  want.insert(std::size_t(column - 1), "Q");
  EXPECT_EQ(lineOf(readFile(frag_), line), want) << "the cursor was not at " << line << ":" << column;
  EXPECT_EQ(readFile(frag_).size(), broken.size() + 1);
}

TEST_F(EditorDisk, EditFlagOpensAtLineAndColumn) {
  auto app = start({"--edit", "shaders/phong.frag:3:4"});
  ASSERT_TRUE(app->hasWindow()) << app->log();
  ASSERT_TRUE(waitForTab(*app, "line", 3)) << app->log();
  EXPECT_EQ(tabField(*app, "column"), 4);
  app->typeBurst({"Q"}, 20);
  app->key("ctrl+s");
  ASSERT_TRUE(waitFor([&] { return readFile(frag_) != original_; }, std::chrono::seconds(20))) << app->log();
  std::string want = lineOf(original_, 3);
  ASSERT_GT(want.size(), 4u);
  want.insert(3, "Q");
  EXPECT_EQ(lineOf(readFile(frag_), 3), want);
  EXPECT_EQ(readFile(frag_).size(), original_.size() + 1);
}

}  // namespace
