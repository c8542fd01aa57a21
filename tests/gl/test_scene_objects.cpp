// A scene file's objects in one process (live::SceneObjects): each object
// builds on its own, so a broken shader in one keeps that object on its last
// good program while the other draws on with its own; a fixed file builds
// again. Frames are drawn the way render --scene draws them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/scene_objects.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/water_waves.h"
#include "scene/scene_file.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

constexpr int kWidth = 128, kHeight = 64;

std::string solid(const char* rgb) {
  return std::string("#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(") + rgb + ", 1); }\n";
}

// The scene's objects, with the shipped probe and normal map where the scene
// names none, and the scene's values applied; nullopt, with a failure
// recorded, when they do not load or a value does not apply.
std::optional<live::SceneObjects> loadObjects(const scene::SceneFile& scene) {
  live::SceneConfig shared;
  shared.files.lightProbe = test::sourcePath("images/lightprobe.jpg");
  shared.files.normalMap = test::sourcePath("images/normalmap.png");
  auto objects = live::SceneObjects::load(scene, shared, io::loadImage);
  if (!objects) {
    ADD_FAILURE() << objects.error();
    return std::nullopt;
  }
  const auto problems = objects->applySceneValues();
  EXPECT_TRUE(problems.empty()) << problems.front();
  return std::move(*objects);
}

class SceneObjectsTest : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    dir_ = fs::temp_directory_path() / ("ps_scene_objects_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    write("left.frag", solid("1, 0, 0"));
    write("right.frag", solid("0, 0, 1"));
    const std::string vert = test::sourcePath("shaders/default.vert").string();
    const std::string text = R"({
      "camera": {"distance": 6, "yaw": 0, "pitch": 0, "fov": 45},
      "objects": [
        {"name": "left", "mesh": "cube", "vert": ")" + vert + R"(", "frag": "left.frag",
         "transform": {"translate": [-1.5, 0, 0], "scale": 0.5}},
        {"name": "right", "mesh": "sphere", "vert": ")" + vert + R"(", "frag": "right.frag",
         "transform": {"translate": [1.5, 0, 0], "scale": 0.5}}
      ]})";
    auto scene = scene::parseSceneFile(text, dir_ / "scene.json");
    ASSERT_TRUE(scene) << scene.error();
    objects_ = loadObjects(*scene);
    ASSERT_TRUE(objects_.has_value());
    camera_ = render::OrbitCamera(scene::cameraPose(scene->camera));
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  // The left and the right object's centre pixels of a frame of every object.
  // after: FrameInputs::afterObject.
  std::pair<glm::dvec4, glm::dvec4> draw(std::function<void(std::size_t)> after = {}) {
    auto& objects = objects_->objects();
    std::vector<render::ObjectDraw> more;
    for (std::size_t i = 1; i < objects.size(); ++i) {
      const live::SceneSession& s = objects[i]->session;
      more.push_back({s.shaders().program(), s.mesh(objects[i]->mesh), s.textures(), objects[i]->model});
    }
    const live::SceneSession& first = objects[0]->session;
    render::FrameInputs in{first.shaders().program(), first.mesh(objects[0]->mesh), camera_, params_, first.textures()};
    in.model = objects[0]->model;
    in.more = more;
    in.afterObject = std::move(after);
    auto target = render::RenderTarget::create(kWidth, kHeight, 0);
    EXPECT_TRUE(target) << target.error();
    render::drawFrame(in, *target);
    const ps::Image image = target->readPixels();
    // The camera looks straight on from 6 away: x = -1.5 and 1.5 land 0.3 of
    // the half-width (64 pixels) either side of the middle.
    return {test::pixel(image, kWidth / 2 - 19, kHeight / 2), test::pixel(image, kWidth / 2 + 19, kHeight / 2)};
  }

  fs::path dir_;
  std::optional<live::SceneObjects> objects_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
};

TEST_F(SceneObjectsTest, OneBrokenShaderKeepsOnlyThatObjectOnItsLastGoodProgram) {
  auto [left, right] = draw();
  EXPECT_EQ(left, glm::dvec4(1, 0, 0, 1));
  EXPECT_EQ(right, glm::dvec4(0, 0, 1, 1));

  write("left.frag", "#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(0, 1, 0, 1) }\n");
  auto& leftShaders = objects_->objects()[0]->session.shaders();
  auto& rightShaders = objects_->objects()[1]->session.shaders();
  EXPECT_FALSE(leftShaders.reload("left.frag", live::Clock::now(), live::BuildCause::Edit).ok);
  EXPECT_EQ(leftShaders.state(), live::ProgramState::StaleAfterError);
  EXPECT_EQ(rightShaders.state(), live::ProgramState::Good);
  std::tie(left, right) = draw();
  EXPECT_EQ(left, glm::dvec4(1, 0, 0, 1)) << "the broken object draws with its last good program";
  EXPECT_EQ(right, glm::dvec4(0, 0, 1, 1)) << "the other object is untouched";

  write("left.frag", solid("0, 1, 0"));
  EXPECT_TRUE(leftShaders.reload("left.frag", live::Clock::now(), live::BuildCause::Edit).ok);
  std::tie(left, right) = draw();
  EXPECT_EQ(left, glm::dvec4(0, 1, 0, 1));
  EXPECT_EQ(right, glm::dvec4(0, 0, 1, 1));
  EXPECT_EQ(rightShaders.buildCount(), 1u) << "only the edited object was built again";
}

// The watchdog times a scene's objects one by one (ui/ide_slow_shaders.cpp)
// through FrameInputs::afterObject: called once after each object, in draw
// order, and the frame is the same picture with it.
TEST_F(SceneObjectsTest, AfterObjectIsCalledAfterEachObjectInOrder) {
  std::vector<std::size_t> seen;
  auto [left, right] = draw([&seen](std::size_t i) { seen.push_back(i); });
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(left, glm::dvec4(1, 0, 0, 1));
  EXPECT_EQ(right, glm::dvec4(0, 0, 1, 1));
}

}  // namespace

namespace {

// An object that floats on another's water (scene::SceneObject::floatOn)
// follows the waves water.vert draws, taken from that object's values: its
// model matrix at a time is render::floatingModel's with the same settings.
// On displacement.vert's water, which has other waves, it stays put.
TEST(SceneFloating, AFloatingObjectRidesTheWavesOfItsWatersValues) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path dir = fs::temp_directory_path() / ("ps_scene_floating_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto shader = [](const char* name) { return test::sourcePath(std::string("shaders/") + name).string(); };
  const std::string text = R"({
    "objects": [
      {"name": "sea", "mesh": "plane", "vert": ")" + shader("water.vert") + R"(", "frag": ")" + shader("water.frag") + R"(",
       "uniforms": {"heightAmplitude": 0.1, "heightFrequency": 3, "windAngle": 10, "choppiness": 0.7}},
      {"name": "pond", "mesh": "plane", "vert": ")" + shader("displacement.vert") + R"(", "frag": ")" + shader("phong.frag") + R"(",
       "transform": {"translate": [0, -1, 0]}},
      {"name": "boat", "mesh": "cube", "vert": ")" + shader("default.vert") + R"(", "frag": ")" + shader("phong.frag") + R"(",
       "transform": {"translate": [0.3, 0.05, -0.2], "scale": 0.2}, "floatOn": "sea"},
      {"name": "raft", "mesh": "cube", "vert": ")" + shader("default.vert") + R"(", "frag": ")" + shader("phong.frag") + R"(",
       "transform": {"translate": [0.3, -0.95, -0.2], "scale": 0.2}, "floatOn": "pond"}
    ]})";
  auto scene = scene::parseSceneFile(text, dir / "scene.json");
  ASSERT_TRUE(scene) << scene.error();
  auto objects = loadObjects(*scene);
  ASSERT_TRUE(objects.has_value());

  const render::WaterSettings sea{0.1, 3.0, 0.0, 10.0, 0.7};
  double lowest = 1e9, highest = -1e9;
  for (const float time : {0.0f, 0.7f, 1.9f}) {
    render::WaterSettings s = sea;
    s.time = time;
    // The cube's scale 0.2 on water of scale 1: a footprint of 0.8 * 0.2.
    const glm::dmat4 expected =
        render::floatingModel(glm::dmat4(objects->objects()[2]->model), glm::dmat4(1.0), s, 0.16);
    const glm::mat4 got = objects->modelAt(2, time);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], expected[c][r], 1e-5) << "time " << time;
    lowest = std::min(lowest, double(got[3].y));
    highest = std::max(highest, double(got[3].y));
    EXPECT_EQ(objects->modelAt(3, time), objects->objects()[3]->model) << "displacement.vert has no such waves";
    EXPECT_EQ(objects->modelAt(0, time), objects->objects()[0]->model);
  }
  EXPECT_GT(highest - lowest, 0.01) << "the boat should go up and down with the waves";
  std::error_code ec;
  fs::remove_all(dir, ec);
}

}  // namespace

namespace {

// What File > Save scene writes (SceneObjects::currentFile): each object's
// values, mesh and files as they are now, and the camera; written and read
// back, the scene loads to the same values. A light uniform that still has
// the light's value is left to the light.
TEST(SceneSaving, TheSceneAsItIsNowReadsBackToTheSameValues) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path path = test::sourcePath("scenes/materials.json");
  auto file = scene::loadSceneFile(path);
  ASSERT_TRUE(file) << file.error();
  auto objects = loadObjects(*file);
  ASSERT_TRUE(objects.has_value());
  auto& blue = objects->objects()[1]->session.shaders().uniforms();
  ASSERT_TRUE(blue.set("shininess", {7.0}));
  ASSERT_TRUE(blue.set("lightDiffuse", {0.5, 0.5, 0.5}));  // this object's own light colour
  objects->objects()[2]->mesh = MeshKind::Cube;
  scene::SceneCamera camera = file->camera;
  camera.distance = 9.0f;

  const scene::SceneFile now = objects->currentFile(camera);
  auto back = scene::parseSceneFile(scene::sceneFileJson(now), path);
  ASSERT_TRUE(back) << back.error();
  EXPECT_FLOAT_EQ(back->camera.distance, 9.0f);
  ASSERT_EQ(back->objects.size(), 3u);
  EXPECT_EQ(back->objects[2].mesh, MeshKind::Cube);
  EXPECT_EQ(back->objects[0].mesh, MeshKind::Sphere);
  EXPECT_EQ(back->objects[0].normalMap, file->objects[0].normalMap);
  EXPECT_EQ(back->objects[1].fragment, file->objects[1].fragment);
  EXPECT_EQ(back->objects[1].uniforms.find("lightPosition"), std::string::npos) << back->objects[1].uniforms;

  auto again = loadObjects(*back);
  ASSERT_TRUE(again.has_value());
  const auto value = [&](std::size_t i, const char* name) {
    const live::UniformEntry* e = again->objects()[i]->session.shaders().uniforms().find(name);
    return e == nullptr ? std::vector<double>{} : e->value;
  };
  EXPECT_EQ(value(1, "shininess"), std::vector<double>{7.0});
  EXPECT_EQ(value(1, "lightDiffuse"), (std::vector<double>{0.5, 0.5, 0.5}));
  EXPECT_EQ(value(1, "lightPosition"), (std::vector<double>{1.5, 2.5, 2.5})) << "the light's, from the light";
  EXPECT_EQ(value(0, "shininess"), std::vector<double>{48.0});
  EXPECT_EQ(value(0, "lightDiffuse"), (std::vector<double>{1.0, 1.0, 1.0}));
}

}  // namespace
