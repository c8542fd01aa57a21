// Typing into the editor faster than the IDE draws: in a large window (1600x
// 1000) with an animated, multisampled scene, llvmpipe takes longer per frame
// than xdotool between keys (200 of them, 12 ms apart), so several keys (and
// a press and release of the same key) land within one frame. ImGui's input queue must hand every one of
// them to the editor, in order: characters, Return, BackSpace and, at the
// end of the burst, Ctrl+S. The file on disk must then hold exactly the text
// typed. Quitting afterwards writes the window layout under XDG_CONFIG_HOME.
// Then the editor's own keys and bar, in the same window: Tab and Shift+Tab
// with auto-indent, Ctrl+F and Replace all, and Go to line.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gui_test.h"
#include "ide_layout.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

std::string readFile(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class EditorTyping : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-typing-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "shaders");
    const fs::path src(PS_SOURCE_DIR);
    // displacement.vert reads time, so the scene animates and every frame
    // renders it again: the frames stay slow for the whole burst.
    fs::copy_file(src / "shaders/displacement.vert", dir_ / "shaders/displacement.vert");
    fs::copy_file(src / "shaders/phong.frag", dir_ / "shaders/phong.frag");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(EditorTyping, BurstFasterThanTheFrameRateArrivesWhole) {
  const fs::path frag = dir_ / "shaders/phong.frag";
  const std::string original = readFile(frag);
  ASSERT_FALSE(original.empty());
  GuiSession app(dir_, {"--window-size", "1600x1000", "--samples", "8", "shaders/displacement.vert",
                        "shaders/phong.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  std::this_thread::sleep_for(std::chrono::seconds(3));  // the first frames (and their shader builds)

  // Into the editor (it opens on the fragment shader), to the end of the text.
  const ps::ui::PanelRect editor = ps::test::ideLayout(1600, 1000).editor;
  const int x = int(editor.x + editor.width / 2), y = int(editor.y + editor.height * 0.6f);
  app.moveMouse(x, y);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.drag(1, x, y, x, y);
  app.key("ctrl+End");

  // 200 keystrokes and more, 12 ms apart, all inside comments so the shader
  // still builds. Return goes as a key of its own: xdotool types a newline
  // in text as Linefeed, a key GLFW does not know.
  const std::vector<std::string> burst = {
      "@Return", "// burst one the quick brown fox", "@BackSpace", "@BackSpace", "@BackSpace", "cat jumps",
      "@Return", "// line two 0123456789",           "@BackSpace", "@Return", "// three abcdefghijklmnopqrstuvwxyz",
      "@Return", "// four: over the lazy dog, again and again", "@BackSpace", "@BackSpace", "@BackSpace",
      "@BackSpace", "@BackSpace", "and once more", "@Return", "// five ABCDEFGHIJKLMNOPQRSTUVWXYZ 9876543210",
      "@Return", "@ctrl+s"};
  int keys = 0;
  for (const auto& part : burst) keys += part.front() == '@' ? 1 : int(part.size());
  ASSERT_GE(keys, 200);
  app.typeBurst(burst, 12);
  const std::string typed =
      "\n// burst one the quick brown cat jumps"
      "\n// line two 012345678"
      "\n// three abcdefghijklmnopqrstuvwxyz"
      "\n// four: over the lazy dog, again and and once more"
      "\n// five ABCDEFGHIJKLMNOPQRSTUVWXYZ 9876543210\n";
  const bool saved = waitFor([&] { return readFile(frag) != original; }, std::chrono::seconds(60));
  ASSERT_TRUE(saved) << "Ctrl+S at the end of the burst saved nothing; program log:\n" << app.log();
  // The save is one write of the whole buffer; give a slow frame time to finish it.
  waitFor([&] { return readFile(frag).size() == original.size() + typed.size(); }, std::chrono::seconds(10));
  // Ctrl+End aims the burst at the end of the file, but where it lands is
  // not what this test is about (in one run of three, End took effect
  // without its Ctrl, at the clicked line): the file must be the original
  // with exactly the typed text inserted, wherever the first Return went.
  const std::string text = readFile(frag);
  const std::size_t at = text.find("\n// burst one");
  ASSERT_NE(at, std::string::npos) << "the burst's first line is missing:\n" << text;
  EXPECT_EQ(text.substr(at, std::min(typed.size(), text.size() - at)), typed) << "keys were lost or reordered";
  EXPECT_EQ(text, original.substr(0, at) + typed + original.substr(std::min(at, original.size())))
      << "the rest of the file changed";

  // Quit (Escape over the viewport, with nothing unsaved): the layout is
  // written to the XDG config folder the session gave the program, though
  // it did not change.
  const ps::ui::PanelRect viewport = ps::test::ideLayout(1600, 1000).viewport;
  const int vx = int(viewport.x + viewport.width / 2), vy = int(viewport.y + viewport.height / 2);
  app.moveMouse(vx, vy);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.drag(1, vx, vy, vx, vy);
  app.key("Escape");
  ASSERT_TRUE(app.waitForExit(std::chrono::seconds(30))) << "Escape did not quit; program log:\n" << app.log();
  const fs::path layout = app.configDir() / "ProgrammableShading/layout.json";
  ASSERT_TRUE(fs::exists(layout)) << "no layout file at " << layout << "; program log:\n" << app.log();
  EXPECT_NE(readFile(layout).find("\"areas\""), std::string::npos) << readFile(layout);
}

// The tab's cursor line in the item map's state, or -1.
int cursorLine(const GuiSession& app) {
  const auto state = app.state("tab phong.frag");
  const auto at = state ? state->find("line=") : std::string::npos;
  return at == std::string::npos ? -1 : std::atoi(state->c_str() + at + 5);
}

TEST_F(EditorTyping, TabFindReplaceAndGoToLine) {
  const fs::path frag = dir_ / "shaders/phong.frag";
  const std::string original = readFile(frag);
  ASSERT_EQ(original.back(), '\n');
  GuiSession app(dir_, {"--window-size", "1600x1000", "shaders/displacement.vert", "shaders/phong.frag"},
                 GuiSession::Environment{{"PS_FONT", ""}});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(waitFor([&] { return app.findWindow("Editor/##code").has_value(); }, std::chrono::seconds(30)));
  const auto code = app.findWindow("Editor/##code");
  app.moveMouse(code->centreX(), code->centreY());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.drag(1, code->centreX(), code->centreY(), code->centreX(), code->centreY());
  // To the last line (an empty one: the file ends with a newline); a Ctrl
  // that xdotool's chord lost is pressed again.
  const int last = int(std::count(original.begin(), original.end(), '\n')) + 1;
  for (int tries = 0; tries < 3 && cursorLine(app) != last; ++tries) {
    app.key("ctrl+End");
    waitFor([&] { return cursorLine(app) == last; }, std::chrono::seconds(5));
  }
  ASSERT_EQ(cursorLine(app), last) << app.state("tab phong.frag").value_or("?");
  // Tab indents; Return keeps the indent; Shift+Tab takes it off again.
  app.typeBurst({"@Tab", "// tabbed", "@Return", "@shift+Tab", "// back", "@ctrl+s"}, 30);
  const std::string tabbed = original + "    // tabbed\n// back";
  ASSERT_TRUE(waitFor([&] { return readFile(frag) == tabbed; }, std::chrono::seconds(30)))
      << "the file holds:\n" << readFile(frag) << "\nlog:\n" << app.log();

  // Ctrl+F opens the bar with the keyboard in its query; Replace all.
  app.key("ctrl+f");
  ASSERT_TRUE(waitFor([&] { return app.findItem("Replace all", "Editor").has_value(); }, std::chrono::seconds(20)));
  app.typeBurst({"tabbed"}, 30);
  ASSERT_TRUE(app.clickItem("##replace", "Editor"));
  app.typeBurst({"replaced"}, 30);
  ASSERT_TRUE(app.clickItem("Replace all", "Editor"));
  app.key("ctrl+s");
  const std::string replaced = original + "    // replaced\n// back";
  ASSERT_TRUE(waitFor([&] { return readFile(frag) == replaced; }, std::chrono::seconds(30)))
      << "the file holds:\n" << readFile(frag).substr(original.size());
  if (const char* out = std::getenv("PS_SCREENSHOT_OUT")) app.capture(std::string(out) + ".find.png");

  // Go to line 2, and what is typed next lands at its start.
  ASSERT_TRUE(app.clickItem("Go to line", "Editor"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  app.typeBurst({"2", "@Return"}, 30);
  ASSERT_TRUE(waitFor([&] { return cursorLine(app) == 2; }, std::chrono::seconds(20)))
      << app.state("tab phong.frag").value_or("?");
  app.typeBurst({"Q", "@ctrl+s"}, 30);
  std::string want = replaced;
  want.insert(want.find('\n') + 1, "Q");
  EXPECT_TRUE(waitFor([&] { return readFile(frag) == want; }, std::chrono::seconds(30)))
      << "the file begins:\n" << readFile(frag).substr(0, 120);
}

}  // namespace
