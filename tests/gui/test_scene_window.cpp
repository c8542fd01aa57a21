// A scene file of several objects in the real window (issue 11): every
// object is drawn with its own shaders and values, as `render --scene`
// draws them; one object's broken shader leaves the others, and itself on
// its last good program; the Shaders panel's object list selects whose
// shaders the panels show; and File > Save scene writes the scene back.
//
// With PS_CAPTURE_DIR set, a capture of the window with the broken mirror
// is copied there, to look at.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "file_helpers.h"
#include "gui_test.h"
#include "image_helpers.h"
#include "slow_shaders.h"
#include "io/image_io.h"
#include "scene/scene_file.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::readFile;
using ps::test::waitFor;
using ps::test::writeFile;

namespace {

class SceneWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-scene-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path src(PS_SOURCE_DIR);
    for (const char* folder : {"scenes", "shaders", "images"})
      fs::copy(src / folder, dir_ / folder, fs::copy_options::recursive);
    scene_ = dir_ / "scenes/materials.json";
    mirror_ = dir_ / "shaders/lightprobe.frag";
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // "phong:ok,normal-mapped:ok,mirror:ok" and the selected row's index.
  static std::string rows(const GuiSession& app) {
    const std::string state = app.state("objects").value_or("");
    const auto at = state.find("rows=");
    return at == std::string::npos ? "" : state.substr(at + 5);
  }
  fs::path dir_, scene_, mirror_;
};

TEST_F(SceneWindow, DrawsEveryObjectKeepsABrokenOneAndSavesTheScene) {
  const std::string render = "cd '" + dir_.string() + "' && '" + PS_BINARY +
                             "' render --scene scenes/materials.json --size 1024x768 --out ref.png";
  ASSERT_EQ(std::system(render.c_str()), 0) << render;
  const ps::Image reference = ps::test::loadPicture(dir_ / "ref.png");

  GuiSession app(dir_, {"scenes/materials.json"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(30)))
      << rows(app) << "\n" << app.log();
  EXPECT_EQ(app.state("objects").value_or("").rfind("selected=0 ", 0), 0u);

  // The screenshot goes through the export path with every object, each
  // with the scene's light and its own values, and the file's camera.
  ASSERT_TRUE(app.screenshot(dir_ / "whole.jpg")) << app.log();
  EXPECT_LT(ps::test::meanDifference(ps::test::loadPicture(dir_ / "whole.jpg"), reference), 0.01) << "the window's scene is not render --scene's";

  // The mirror's shader alone breaks: it keeps its last good program, and
  // the spheres that use phong.frag are not rebuilt at all.
  const std::string good = readFile(mirror_);
  writeFile(mirror_, good + "\nthis is not GLSL\n");
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:failed"; }, std::chrono::seconds(30)))
      << rows(app) << "\n" << app.log();
  // The Log shows the selected object's build, and says the other one failed.
  EXPECT_TRUE(waitFor(
      [&] {
        return app.state("log messages").value_or("").find("object: 'mirror' failed to build") != std::string::npos;
      },
      std::chrono::seconds(20)))
      << app.state("log messages").value_or("");
  if (app.capture(dir_ / "broken.png")) ps::test::keepCapture(dir_ / "broken.png", "scene_window_");
  ASSERT_TRUE(app.screenshot(dir_ / "broken.jpg")) << app.log();
  EXPECT_LT(ps::test::meanDifference(ps::test::loadPicture(dir_ / "broken.jpg"), reference), 0.01)
      << "a broken object did not keep its last good program, or took the others with it";

  // Selecting the mirror shows its shader in the editor and its build.
  ASSERT_TRUE(app.clickItem("mirror", "Shaders")) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("objects").value_or("").rfind("selected=2 ", 0) == 0; },
                      std::chrono::seconds(20)))
      << app.state("objects").value_or("");
  EXPECT_TRUE(waitFor([&] { return app.state("tab lightprobe.frag").has_value(); }, std::chrono::seconds(20)));
  EXPECT_NE(app.state("shaders").value_or("").find("ok=0"), std::string::npos) << app.state("shaders").value_or("");

  writeFile(mirror_, good);
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(30)))
      << rows(app);

  // `t` over the viewport turns the selected object's sphere into the
  // plane; Save scene writes that, the values and the camera back.
  const auto viewport = app.findWindow("Viewport");
  ASSERT_TRUE(viewport.has_value());
  app.moveMouse(viewport->centreX(), viewport->centreY());
  app.drag(1, viewport->centreX(), viewport->centreY(), viewport->centreX(), viewport->centreY());
  app.key("t");
  ASSERT_TRUE(waitFor([&] { return app.state("mesh").value_or("").rfind("kind=plane", 0) == 0; },
                      std::chrono::seconds(20)))
      << app.state("mesh").value_or("");
  const std::string before = readFile(scene_);
  ASSERT_TRUE(app.clickItem("File")) << app.log();
  ASSERT_TRUE(app.clickItem("Save scene")) << app.log();
  ASSERT_TRUE(waitFor([&] { return readFile(scene_) != before; }, std::chrono::seconds(20))) << app.log();
  // The window's own save is no outside edit: it does not open the scene
  // again (which would select the first object).
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_EQ(app.state("objects").value_or("").rfind("selected=2 ", 0), 0u) << app.state("objects").value_or("");
  auto saved = ps::scene::loadSceneFile(scene_);
  ASSERT_TRUE(saved.ok()) << saved.error() << "\n" << readFile(scene_);
  ASSERT_EQ(saved->objects.size(), 3u);
  EXPECT_EQ(saved->objects[2].name, "mirror");
  EXPECT_EQ(saved->objects[2].mesh, ps::MeshKind::Plane) << readFile(scene_);
  EXPECT_EQ(saved->objects[0].mesh, ps::MeshKind::Sphere);
  EXPECT_EQ(saved->objects[2].fragment, fs::weakly_canonical(mirror_));
  EXPECT_NEAR(saved->camera.distance, 4.2f, 1e-4f);
  const auto uniforms = nlohmann::json::parse(saved->objects[0].uniforms);
  ASSERT_TRUE(uniforms.contains("materialDiffuse")) << uniforms.dump();
  EXPECT_NEAR(uniforms["materialDiffuse"][0].get<double>(), 0.8, 1e-6) << uniforms.dump();
  // The light's values stay the light's, not copied into each object.
  EXPECT_FALSE(uniforms.contains("lightPosition")) << uniforms.dump();
}

// The watchdog in a scene of several objects: an outside save makes an
// object that is not selected too slow (tens of thousands of sines a pixel:
// seconds a frame on llvmpipe, over the 1.5 s limit given here). Its program
// is the one dropped, not the selected object's; the Log and the Shaders
// panel say so, and its next good save brings it back.
TEST_F(SceneWindow, TheWatchdogDropsTheSlowObjectNotTheSelectedOne) {
  GuiSession app(dir_, {"scenes/materials.json", "--watchdog-ms", "1500", "--viewport-quality", "full"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(30)))
      << rows(app) << "\n" << app.log();
  const std::string good = readFile(mirror_);
  writeFile(mirror_, ps::test::slowToDraw(15000));
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:dropped"; }, std::chrono::seconds(120)))
      << rows(app) << "\n" << app.log();
  EXPECT_EQ(app.state("objects").value_or("").rfind("selected=0 ", 0), 0u) << app.state("objects").value_or("");
  EXPECT_NE(app.state("shaders").value_or("").find("fallback=0"), std::string::npos)
      << "the selected object's program was dropped: " << app.state("shaders").value_or("");
  EXPECT_TRUE(waitFor(
      [&] {
        return app.state("log messages").value_or("").find("'mirror' was too slow for the watchdog") !=
               std::string::npos;
      },
      std::chrono::seconds(20)))
      << app.state("log messages").value_or("");
  // The fallback's stripes take the mirror's place on screen, with no input.
  const int stripes = ps::test::waitForFallbackPixels(app, dir_ / "dropped.png", 200);
  ps::test::keepCapture(dir_ / "dropped.png", "scene_window_");
  EXPECT_GE(stripes, 200) << "the fallback does not draw the dropped object";
  writeFile(mirror_, good);
  EXPECT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(60)))
      << rows(app) << "\n" << app.log();
}

// At start every object builds at once, so which came last says nothing:
// the first object is the slow one here, and the objects are timed one by
// one, so it is the one dropped, and the others keep their programs.
TEST_F(SceneWindow, TheWatchdogTimesTheObjectsOneByOne) {
  writeFile(dir_ / "shaders/slow.frag", ps::test::slowToDraw(15000));
  std::string scene = readFile(scene_);
  const std::string phong = "\"frag\": \"../shaders/phong.frag\"";
  const auto at = scene.find(phong);
  ASSERT_NE(at, std::string::npos) << scene;
  scene.replace(at, phong.size(), "\"frag\": \"../shaders/slow.frag\"");
  writeFile(scene_, scene);
  GuiSession app(dir_, {"scenes/materials.json", "--watchdog-ms", "1500", "--viewport-quality", "full"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  EXPECT_TRUE(waitFor([&] { return rows(app) == "phong:dropped,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(120)))
      << rows(app) << "\n" << app.log();
  // And it stays so: the frames with the fallback are fast, so nothing else goes.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  EXPECT_EQ(rows(app), "phong:dropped,normal-mapped:ok,mirror:ok") << app.log();
  EXPECT_NE(app.state("shaders").value_or("").find("fallback=1"), std::string::npos) << app.state("shaders").value_or("");
}

// Opening another scene waits, as quitting does, for a build in progress
// (the driver's compile cannot be stopped), and the window it keeps says so
// in its banner until the scene opens.
TEST_F(SceneWindow, OpeningASceneDuringALongBuildSaysWhyItWaits) {
  GuiSession app(dir_, {"--build-thread", "on", "shaders/default.vert", "shaders/phong.frag"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.state("shaders").value_or("").starts_with("builds=1 ok=1"); },
                      std::chrono::seconds(60)))
      << app.log();
  writeFile(dir_ / "shaders/phong.frag", ps::test::slowToCompile(1500));
  ASSERT_TRUE(waitFor([&] { return app.state("shaders").value_or("").find("building=1") != std::string::npos; },
                      std::chrono::seconds(30)))
      << app.state("shaders").value_or("") << "\n" << app.log();
  ASSERT_TRUE(app.clickItem("File")) << app.log();
  ASSERT_TRUE(app.clickItem("Examples")) << app.log();
  ASSERT_TRUE(app.clickItem("materials")) << app.log();
  EXPECT_TRUE(waitFor(
      [&] {
        return app.state("banner").value_or("").find("Opening materials.json once the shader build in progress ends") !=
               std::string::npos;
      },
      std::chrono::seconds(5)))
      << app.state("banner").value_or("") << "\n" << app.log();
  // Otherwise the build was over before the click, and the banner was never due.
  EXPECT_NE(app.state("shaders").value_or("").find("building=1"), std::string::npos) << app.state("shaders").value_or("");
  if (app.capture(dir_ / "waiting.png")) ps::test::keepCapture(dir_ / "waiting.png", "scene_window_");
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(90)))
      << rows(app) << "\n" << app.log();
  EXPECT_EQ(app.state("banner").value_or("x"), "") << "the note stayed after the scene opened";
}

// File > Examples opens a shipped scene in the same window, in one click;
// with unsaved edits it asks first, and "Save all and open" saves them.
TEST_F(SceneWindow, ExamplesOpenAShippedSceneAndUnsavedEditsAreSavedFirst) {
  GuiSession app(dir_, {"--window-size", "1600x1000", "shaders/default.vert", "shaders/phong.frag"},
                 GuiSession::Environment{{"PS_FONT", ""}});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  std::optional<ps::test::ScreenRect> code;
  ASSERT_TRUE(waitFor([&] { return (code = app.findWindow("Editor/##code")).has_value(); }, std::chrono::seconds(30)));
  app.moveMouse(code->centreX(), code->centreY());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.drag(1, code->centreX(), code->centreY(), code->centreX(), code->centreY());
  app.key("ctrl+Home");
  app.typeBurst({"// kept\n"}, 20);
  ASSERT_TRUE(waitFor([&] { return app.state("tab phong.frag").value_or("").find("dirty=1") != std::string::npos; },
                      std::chrono::seconds(30)))
      << app.state("tab phong.frag").value_or("");

  ASSERT_TRUE(app.clickItem("File")) << app.log();
  ASSERT_TRUE(app.clickItem("Examples")) << app.log();
  ASSERT_TRUE(app.clickItem("materials")) << app.log();
  ASSERT_TRUE(app.clickItem("Save all and open")) << "no question about the unsaved edit; log:\n" << app.log();
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(60)))
      << rows(app) << "\n" << app.log();
  EXPECT_NE(readFile(dir_ / "shaders/phong.frag").find("// kept"), std::string::npos)
      << "the edit was not saved first:\n" << readFile(dir_ / "shaders/phong.frag").substr(0, 120);
  EXPECT_TRUE(app.hasWindow());
}

// The scene file is watched: another editor's save opens the scene again;
// a save that does not parse, or names an image that is not there, is a
// Log warning and the window stays on the scene it had.
TEST_F(SceneWindow, AnOutsideEditOfTheSceneFileOpensItAgain) {
  GuiSession app(dir_, {"scenes/materials.json"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,mirror:ok"; }, std::chrono::seconds(30)))
      << rows(app) << "\n" << app.log();
  const std::string original = readFile(scene_);
  const auto save = [&](const std::string& text) {
    writeFile(dir_ / "scenes/materials.json.tmp", text);
    fs::rename(dir_ / "scenes/materials.json.tmp", scene_);
  };
  std::string renamed = original;
  renamed.replace(renamed.find("\"mirror\""), 8, "\"chrome\"");
  save(renamed);
  ASSERT_TRUE(waitFor([&] { return rows(app) == "phong:ok,normal-mapped:ok,chrome:ok"; }, std::chrono::seconds(60)))
      << rows(app) << "\n" << app.log();
  save("{\"format\": 1, \"objects\": [");
  ASSERT_TRUE(waitFor(
      [&] { return app.state("log messages").value_or("").find("not valid JSON") != std::string::npos; },
      std::chrono::seconds(30)))
      << app.state("log messages").value_or("") << "\n" << app.log();
  EXPECT_EQ(rows(app), "phong:ok,normal-mapped:ok,chrome:ok");
  EXPECT_TRUE(app.hasWindow());

  // A save that parses but does not load (its probe is not there): the
  // window shows the scene it had, and the Log says why.
  std::string missing = renamed;
  const std::string probe = "../images/lightprobe.jpg";
  missing.replace(missing.find(probe), probe.size(), "../images/nowhere.jpg");
  save(missing);
  ASSERT_TRUE(waitFor(
      [&] {
        return app.state("log messages").value_or("").find("cannot open materials.json") != std::string::npos;
      },
      std::chrono::seconds(60)))
      << app.state("log messages").value_or("") << "\n" << app.log();
  EXPECT_NE(app.state("log messages").value_or("").find("nowhere.jpg"), std::string::npos)
      << app.state("log messages").value_or("");
  EXPECT_EQ(rows(app), "phong:ok,normal-mapped:ok,chrome:ok");
  EXPECT_TRUE(app.hasWindow());
}

}  // namespace
