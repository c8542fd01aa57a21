// The meshes of issue 11 in the real window: the Mesh menu switches to a
// built-in mesh and the screenshot is the headless render of it; a fragment
// shader alone opens on the quad, and its `mouse` follows the left button
// over the viewport.
//
// With PS_CAPTURE_DIR set, captures of the open Mesh menu and of the held
// button are copied there, to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gui_test.h"
#include "image_helpers.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

// Red and green: where the left button is, over the image; blue: held.
const char* const kMouseShader = R"glsl(#version 330 core
uniform vec2 resolution;
uniform vec4 mouse;
out vec4 fragColor;
void main() { fragColor = vec4(mouse.xy / resolution, mouse.z > 0.0 ? 1.0 : 0.0, 1.0); }
)glsl";

class MeshWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-mesh-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  void renderReference(const std::string& args, const fs::path& out) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + PS_BINARY + "' render " + args +
                            " --size 1024x768 --out '" + out.string() + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  fs::path dir_;
};

TEST_F(MeshWindow, TheMeshMenuSwitchesToTheTorus) {
  renderReference("--mesh torus", dir_ / "ref_torus.png");
  renderReference("--mesh plane", dir_ / "ref_plane.png");
  GuiSession app(dir_, {});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  ASSERT_TRUE(app.clickItem("Mesh")) << app.log();
  ASSERT_TRUE(waitFor([&] { return app.findItem("Open OBJ...").has_value(); }, std::chrono::seconds(20))) << app.log();
  if (app.capture(dir_ / "menu.png")) ps::test::keepCapture(dir_ / "menu.png", "mesh_window_");
  ASSERT_TRUE(app.clickItem("Torus")) << app.log();
  ASSERT_TRUE(app.screenshot(dir_ / "torus.jpg")) << app.log();
  const ps::Image shot = ps::test::loadPicture(dir_ / "torus.jpg");
  EXPECT_LT(ps::test::meanDifference(shot, ps::test::loadPicture(dir_ / "ref_torus.png")), 0.01) << "the screenshot is not the torus";
  EXPECT_GT(ps::test::meanDifference(shot, ps::test::loadPicture(dir_ / "ref_plane.png")), 0.02) << "the menu did not change the mesh";
}

TEST_F(MeshWindow, AFragmentShaderAloneSeesTheMouseOverTheViewport) {
  std::ofstream(dir_ / "mouse.frag") << kMouseShader;
  GuiSession app(dir_, {(dir_ / "mouse.frag").string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  std::optional<ps::test::ScreenRect> viewport;
  ASSERT_TRUE(waitFor([&] { return (viewport = app.findWindow("Viewport")).has_value(); }, std::chrono::seconds(20)));
  // Hold the left button a quarter of the way in from the viewport's
  // bottom-left corner, and look at the viewport while it is held.
  const int x = int(viewport->x0 + 0.25f * (viewport->x1 - viewport->x0));
  const int y = int(viewport->y1 - 0.25f * (viewport->y1 - viewport->y0));
  app.moveMouse(x, y);
  app.mouseDown(1);
  const fs::path png = dir_ / "held.png";
  const auto middle = [&](const ps::Image& image) {
    return image.at(viewport->centreX(), viewport->centreY() + 20);
  };
  ps::Image held;
  const bool seen = waitFor(
      [&] {
        if (!app.capture(png)) return false;
        held = ps::test::loadPicture(png);
        return !held.empty() && middle(held)[2] > 0.9f;
      },
      std::chrono::seconds(20));
  app.mouseUp(1);
  ps::test::keepCapture(png, "mesh_window_");
  ASSERT_TRUE(seen) << "the shader never saw the button held; log:\n" << app.log();
  // The whole quad shows one colour: the cursor's place over the image.
  EXPECT_NEAR(middle(held)[0], 0.25f, 0.05f);
  EXPECT_NEAR(middle(held)[1], 0.25f, 0.05f);
}

// An OBJ file from the command line is watched: a save draws the new mesh, a
// save that does not load keeps it (the item map's "mesh" state says the
// load failed, and the picture stays).
TEST_F(MeshWindow, AnObjMeshReloadsWhenSavedAndABrokenSaveKeepsIt) {
  const fs::path obj = dir_ / "shape.obj";
  const auto save = [&](const std::string& text) {
    std::ofstream(dir_ / "shape.obj.tmp") << text;
    fs::rename(dir_ / "shape.obj.tmp", obj);
  };
  save("v -1 0 1\nv 1 0 1\nv 0 0 -1\nvt 0 0\nvt 1 0\nvt 0.5 1\nf 1/1 2/2 3/3\n");
  GuiSession app(dir_, {"--mesh", obj.string()});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  const auto state = [&] { return app.state("mesh").value_or(""); };
  ASSERT_TRUE(waitFor([&] { return state().find("kind=obj revision=1 failed=0") == 0; }, std::chrono::seconds(20)))
      << state();
  ASSERT_TRUE(app.screenshot(dir_ / "triangle.jpg")) << app.log();

  // A square where the triangle was.
  save("v -1 0 1\nv 1 0 1\nv 1 0 -1\nv -1 0 -1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
  ASSERT_TRUE(waitFor([&] { return state().find("revision=2 failed=0") != std::string::npos; }, std::chrono::seconds(20)))
      << state();
  ASSERT_TRUE(app.screenshot(dir_ / "square.jpg")) << app.log();
  const ps::Image triangle = ps::test::loadPicture(dir_ / "triangle.jpg"), square = ps::test::loadPicture(dir_ / "square.jpg");
  EXPECT_GT(ps::test::meanDifference(triangle, square), 0.01) << "the saved mesh is not drawn";

  save("v 0 0 0\nf 1 2 3\n");
  ASSERT_TRUE(waitFor([&] { return state().find("revision=2 failed=1") != std::string::npos; }, std::chrono::seconds(20)))
      << state();
  ASSERT_TRUE(app.screenshot(dir_ / "kept.jpg")) << app.log();
  EXPECT_LT(ps::test::meanDifference(ps::test::loadPicture(dir_ / "kept.jpg"), square), 0.005) << "a broken save changed the picture";
}

}  // namespace
