// The File menu's and the drop handler's work on a real scene (ui/file_commands.h),
// called as IdeApp calls them after a drop or a menu choice: a dropped
// shader opens in the editor and joins Open Recent, an image dropped on a
// texture field is loaded into that slot, anything else becomes a message;
// Use editor's file as fragment shader switches the scene's stage.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "ui/file_commands.h"
#include "ui/recent_files.h"
#include "ui/workspace.h"
#include "watch/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

class FileCommandsTest : public test::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    dir_ = fs::temp_directory_path() / ("ps-file-commands-" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "config");
    configHome_.emplace("XDG_CONFIG_HOME", (dir_ / "config").string());
    for (const char* f : {"shaders/default.vert", "shaders/phong.frag", "shaders/templates/new.frag",
                          "images/normalmap.png", "images/lightprobe.jpg"})
      fs::copy_file(test::sourcePath(f), dir_ / fs::path(f).filename(), fs::copy_options::overwrite_existing);
    live::SceneFiles files{dir_ / "default.vert", dir_ / "phong.frag", dir_ / "lightprobe.jpg", dir_ / "normalmap.png"};
    auto loaded = live::SceneSession::load({files, 8}, io::loadImage);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    session_.emplace(std::move(*loaded));
    watcher_.emplace(live::WatcherOptions{});
    reloader_.emplace(*session_, *watcher_);
    ws_.emplace(*session_, *reloader_, "test");
  }
  void TearDown() override {
    ws_.reset();
    reloader_.reset();
    watcher_.reset();
    session_.reset();
    configHome_.reset();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  fs::path dir_;
  std::optional<test::ScopedEnv> configHome_;
  std::optional<live::SceneSession> session_;
  std::optional<live::FileWatcher> watcher_;
  std::optional<live::LiveReloader> reloader_;
  std::optional<ui::Workspace> ws_;
};

TEST_F(FileCommandsTest, DroppedShaderOpensImageOnAFieldLoadsAndTheRestIsAMessage) {
  ui::FileCommands commands;
  EXPECT_TRUE(commands.messages().empty());
  fs::copy_file(dir_ / "normalmap.png", dir_ / "other.png");
  std::ofstream(dir_ / "notes.txt") << "not a shader";
  ui::DropTargets targets;
  targets.textureFields[0] = ui::ScreenRect{100, 200, 300, 260};
  commands.queueDrop({dir_ / "new.frag", dir_ / "other.png", dir_ / "notes.txt"}, 150, 230);
  ASSERT_TRUE(commands.dropsQueued());
  commands.handleDrops(*ws_, targets);
  EXPECT_FALSE(commands.dropsQueued());

  ASSERT_EQ(ws_->tabs.size(), 1u);
  EXPECT_EQ(ws_->tabs[0].buffer.path(), dir_ / "new.frag");
  EXPECT_EQ(ws_->textureFields[0].text, (dir_ / "other.png").string());
  EXPECT_TRUE(ws_->textureFields[0].error.empty()) << ws_->textureFields[0].error;
  EXPECT_EQ(session_->texturePath(live::TextureSlot::NormalMap), dir_ / "other.png");
  ASSERT_EQ(commands.messages().size(), 1u);
  EXPECT_NE(commands.messages()[0].find("notes.txt"), std::string::npos) << commands.messages()[0];

  // The opened shader is first in Open Recent, on disk too.
  ASSERT_FALSE(commands.recent().files().empty());
  EXPECT_EQ(commands.recent().files()[0], dir_ / "new.frag");
  std::string why;
  const auto kept = ui::RecentFiles::load(dir_ / "config" / "ProgrammableShading" / "recent.json", &why);
  EXPECT_TRUE(why.empty()) << why;
  EXPECT_EQ(kept.files(), commands.recent().files());
}

TEST_F(FileCommandsTest, AnImageDroppedAwayFromTheFieldsChangesNothing) {
  ui::FileCommands commands;
  const fs::path before = session_->texturePath(live::TextureSlot::LightProbe);
  commands.queueDrop({dir_ / "lightprobe.jpg"}, 10, 10);
  commands.handleDrops(*ws_, ui::DropTargets{});
  EXPECT_EQ(session_->texturePath(live::TextureSlot::LightProbe), before);
  ASSERT_EQ(commands.messages().size(), 1u);
  EXPECT_NE(commands.messages()[0].find("normal map or light probe"), std::string::npos) << commands.messages()[0];
}

TEST_F(FileCommandsTest, UseEditorsFileAsFragmentShaderSwitchesTheStage) {
  ui::FileCommands commands;
  ASSERT_TRUE(commands.openInEditor(*ws_, dir_ / "new.frag"));
  ws_->activeTab = 0;
  ui::MainMenuView view;
  commands.fillMenuView(*ws_, view);
  EXPECT_TRUE(view.editorHasFile);
  commands.handle({ui::MenuAction::Kind::UseAsFragment, {}, {}}, *ws_);
  EXPECT_EQ(session_->shaders().sources().fragment, dir_ / "new.frag");
  EXPECT_EQ(ws_->stageFields[1].text, (dir_ / "new.frag").string());
  // A recent file that has gone away is a message, not an empty tab, and
  // leaves Open Recent.
  fs::copy_file(dir_ / "new.frag", dir_ / "gone.frag");
  ASSERT_TRUE(commands.openInEditor(*ws_, dir_ / "gone.frag"));
  fs::remove(dir_ / "gone.frag");
  commands.handle({ui::MenuAction::Kind::OpenRecent, dir_ / "gone.frag", {}}, *ws_);
  EXPECT_EQ(ws_->tabs.size(), 2u);
  ASSERT_FALSE(commands.messages().empty());
  EXPECT_NE(commands.messages().back().find("gone.frag"), std::string::npos);
  EXPECT_EQ(commands.recent().files(), std::vector<fs::path>{dir_ / "new.frag"});
}

}  // namespace
