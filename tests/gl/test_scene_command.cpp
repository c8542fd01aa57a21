// Scene files through the real program (issue 11, scenes of several
// objects): `render --scene` draws every object with its own shader, model
// matrix and uniform values; a broken shader in one object is exit 2 naming
// it, with no image; --from-image of a scene's picture draws it again.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "render/camera.h"
#include "run_program.h"
#include "scene/scene_file.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::runProgram;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h
constexpr int kWidth = 256, kHeight = 128;

const char* const kRed = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1, 0, 0, 1); }\n";
const char* const kColour =
    "#version 330 core\nuniform vec3 colour;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(colour, 1); }\n";
const char* const kBroken = "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(1, 0, 0, 1) }\n";

// Two cubes of half-size 0.5 (the built-in cube spans -1..1), left and right
// of the origin, seen straight on from +z.
std::string twoCubes(const std::string& leftFrag, const std::string& rightFrag, const std::string& rightMove) {
  const std::string vert = test::sourcePath("shaders/default.vert").string();
  return R"({
  "camera": {"target": [0, 0, 0], "distance": 6, "yaw": 0, "pitch": 0, "fov": 45},
  "objects": [
    {"name": "left", "mesh": "cube", "vert": ")" + vert + R"(", "frag": ")" + leftFrag + R"(",
     "transform": {"translate": [-1.5, 0, 0], "scale": 0.5}},
    {"name": "right", "mesh": "cube", "vert": ")" + vert + R"(", "frag": ")" + rightFrag + R"(",
     "transform": {"translate": )" + rightMove + R"(, "scale": 0.5}, "uniforms": {"colour": [0, 0, 1]}}
  ]
})";
}

class SceneCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << PS_APP_BINARY;
    dir_ = fs::temp_directory_path() / ("ps_scene_command_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
    std::ofstream(dir_ / "red.frag") << kRed;
    std::ofstream(dir_ / "colour.frag") << kColour;
    std::ofstream(dir_ / "broken.frag") << kBroken;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path writeScene(const std::string& text) {
    std::ofstream(dir_ / "scene.json") << text;
    return dir_ / "scene.json";
  }
  test::RunResult render(const fs::path& scene, const fs::path& out) {
    return runProgram({"render", "--scene", scene.string(), "--out", out.string(), "--size",
                       std::to_string(kWidth) + "x" + std::to_string(kHeight), "--samples", "0", "--quiet"});
  }
  ps::Image load(const fs::path& file) {
    auto image = io::loadImage(file);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(*image) : ps::Image();
  }
  fs::path dir_;
};

glm::vec3 pixel(const ps::Image& image, int x, int y) {
  EXPECT_TRUE(x >= 0 && y >= 0 && x < image.width && y < image.height) << x << "," << y << " is outside the image";
  if (!(x >= 0 && y >= 0 && x < image.width && y < image.height)) return glm::vec3(-1.0f);
  const float* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

// Where a world point lands in the picture, as the scene's camera projects it.
glm::ivec2 projected(const fs::path& sceneFile, glm::vec3 world) {
  auto scene = scene::loadSceneFile(sceneFile);
  EXPECT_TRUE(scene) << scene.error();
  render::OrbitCamera camera(scene::cameraPose(scene->camera));
  camera.fovY = scene::lensOf(scene->camera).fovY;
  const glm::vec4 clip = camera.projection(float(kWidth) / kHeight) * camera.view() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {int((ndc.x + 1.0f) * 0.5f * kWidth), int((1.0f - ndc.y) * 0.5f * kHeight)};
}

TEST_F(SceneCommandTest, EachObjectDrawsWithItsOwnShaderAndValues) {
  const fs::path scene = writeScene(twoCubes(dir_ / "red.frag", dir_ / "colour.frag", "[1.5, 0, 0]"));
  const auto run = render(scene, dir_ / "two.png");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const ps::Image image = load(dir_ / "two.png");
  ASSERT_EQ(image.width, kWidth);
  const glm::ivec2 left = projected(scene, {-1.5f, 0, 0}), right = projected(scene, {1.5f, 0, 0});
  EXPECT_EQ(pixel(image, left.x, left.y), glm::vec3(1, 0, 0));
  // The right cube's colour is the scene file's uniform value, not the shader's 0.
  EXPECT_EQ(pixel(image, right.x, right.y), glm::vec3(0, 0, 1));
  EXPECT_EQ(pixel(image, kWidth / 2, kHeight / 2), glm::vec3(0, 0, 0));
}

TEST_F(SceneCommandTest, TransformsLandWhereTheMatrixSays) {
  const fs::path scene = writeScene(twoCubes(dir_ / "red.frag", dir_ / "colour.frag", "[1.2, 0.9, 0]"));
  const auto run = render(scene, dir_ / "moved.png");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const ps::Image image = load(dir_ / "moved.png");
  const glm::ivec2 moved = projected(scene, {1.2f, 0.9f, 0}), unmoved = projected(scene, {1.5f, -0.7f, 0});
  EXPECT_EQ(pixel(image, moved.x, moved.y), glm::vec3(0, 0, 1));
  // Where the cube would be without the move up, and past its scaled edge.
  EXPECT_EQ(pixel(image, unmoved.x, unmoved.y), glm::vec3(0, 0, 0));
  const glm::ivec2 pastEdge = projected(scene, {1.2f, 0.9f + 0.8f, 0});
  EXPECT_EQ(pixel(image, pastEdge.x, pastEdge.y), glm::vec3(0, 0, 0));
}

TEST_F(SceneCommandTest, OneBrokenShaderIsExitTwoNamingTheObject) {
  const fs::path scene = writeScene(twoCubes(dir_ / "red.frag", dir_ / "broken.frag", "[1.5, 0, 0]"));
  const auto run = render(scene, dir_ / "none.png");
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("objects[1] 'right'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("do not build; no image written"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("objects[0] 'left'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "none.png"));
}

TEST_F(SceneCommandTest, BadSceneFilesAreRefusedInWords) {
  const fs::path scene = writeScene(R"({"objects": [{"name": "a", "mesh": "boat", "vert": "a", "frag": "b"}]})");
  const auto run = render(scene, dir_ / "none.png");
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("scene.json: objects[0].mesh: 'boat' is no built-in mesh"), std::string::npos)
      << run.output;
  const auto missing = render(dir_ / "nowhere.json", dir_ / "none.png");
  EXPECT_EQ(missing.exitCode, kExitInput) << missing.output;
  EXPECT_FALSE(fs::exists(dir_ / "none.png"));
  const auto both = runProgram({"render", "--scene", scene.string(), "--mesh", "cube", "--out", "x.png"});
  EXPECT_NE(both.exitCode, 0);
  EXPECT_NE(both.output.find("excludes"), std::string::npos) << both.output;
}

TEST_F(SceneCommandTest, FromImageDrawsTheScenePictureAgain) {
  const fs::path scene = writeScene(twoCubes(dir_ / "red.frag", dir_ / "colour.frag", "[1.5, 0.3, 0]"));
  ASSERT_EQ(render(scene, dir_ / "first.png").exitCode, 0);
  // The file's colour changes after the picture: the record's values win,
  // and the change is said.
  std::string changed = twoCubes(dir_ / "red.frag", dir_ / "colour.frag", "[1.5, 0.3, 0]");
  changed.replace(changed.find("[0, 0, 1]"), 9, "[0, 1, 0]");
  writeScene(changed);
  // The shipped vertex shader and images lie outside the image's folder
  // (and ctest's current folder), which a record may name only when trusted.
  const auto again = runProgram({"render", "--from-image", (dir_ / "first.png").string(), "--out",
                                 (dir_ / "again.png").string(), "--quiet", "--allow-outside-paths"});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("scene.json has changed since the image was made"), std::string::npos) << again.output;
  const ps::Image a = load(dir_ / "first.png"), b = load(dir_ / "again.png");
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_EQ(a.pixels, b.pixels);
  const glm::ivec2 right = projected(scene, {1.5f, 0.3f, 0});
  EXPECT_EQ(pixel(b, right.x, right.y), glm::vec3(0, 0, 1));
}

// The window reads the scene file before it opens, so a file that is not
// there or not a scene is refused in words with no display needed (the
// window itself is tested in tests/gui/test_scene_window.cpp).
TEST_F(SceneCommandTest, TheWindowRefusesABadSceneFileBeforeItOpens) {
  const auto missing = runProgram({(dir_ / "nowhere.json").string()});
  EXPECT_EQ(missing.exitCode, kExitInput) << missing.output;
  EXPECT_NE(missing.output.find("nowhere.json"), std::string::npos) << missing.output;
  std::ofstream(dir_ / "bad.json") << "{\"format\": 1, \"objects\": [{\"name\": x}]}";
  const auto bad = runProgram({(dir_ / "bad.json").string()});
  EXPECT_EQ(bad.exitCode, kExitInput) << bad.output;
  EXPECT_NE(bad.output.find("bad.json:1:"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("not valid JSON"), std::string::npos) << bad.output;
}

// The shipped scenes render; each sphere of the materials row shows at its
// place, with dark background between them, and the three look different.
TEST_F(SceneCommandTest, ShippedMaterialsSceneDrawsARowOfThreeSpheres) {
  const fs::path scene = test::sourcePath("scenes/materials.json");
  const auto run = render(scene, dir_ / "materials.png");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const ps::Image image = load(dir_ / "materials.png");
  std::vector<glm::vec3> centres;
  for (float x : {-1.3f, 0.0f, 1.3f}) {
    const glm::ivec2 at = projected(scene, {x, 0, 0});
    centres.push_back(pixel(image, at.x, at.y));
    EXPECT_GT(centres.back().r + centres.back().g + centres.back().b, 0.1f) << "sphere at x=" << x;
  }
  EXPECT_NE(centres[0], centres[1]);
  EXPECT_NE(centres[1], centres[2]);
  const glm::ivec2 gap = projected(scene, {0.65f, 0, 0});
  EXPECT_EQ(pixel(image, gap.x, gap.y), glm::vec3(0, 0, 0));
}

TEST_F(SceneCommandTest, ShippedBoatSceneDrawsTheBoatOnTheWater) {
  const fs::path scene = test::sourcePath("scenes/boat.json");
  const auto run = render(scene, dir_ / "boat.png");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
  const ps::Image image = load(dir_ / "boat.png");
  // The deck's middle is the boat's brown (red over blue); the water near
  // the plane's corner is blue over red.
  const glm::vec3 deck = [&] {
    const glm::ivec2 at = projected(scene, {0, 0.08f + 0.55f * 0.15f, 0});
    return pixel(image, at.x, at.y);
  }();
  EXPECT_GT(deck.r, deck.b) << deck.r << " " << deck.g << " " << deck.b;
  const glm::ivec2 waterAt = projected(scene, {0.6f, 0, -0.6f});
  const glm::vec3 water = pixel(image, waterAt.x, waterAt.y);
  EXPECT_GT(water.b, water.r) << water.r << " " << water.g << " " << water.b;
}

}  // namespace
