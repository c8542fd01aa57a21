// A scene file's objects in one process (live::SceneObjects): each object
// builds on its own, so a broken shader in one keeps that object on its last
// good program while the other draws on with its own; a fixed file builds
// again. Frames are drawn the way render --scene draws them.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/scene_objects.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/scene_file.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

constexpr int kWidth = 128, kHeight = 64;

std::string solid(const char* rgb) {
  return std::string("#version 330 core\nout vec4 fragColor;\nvoid main() { fragColor = vec4(") + rgb + ", 1); }\n";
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
    live::SceneConfig shared;
    shared.files.lightProbe = test::sourcePath("images/lightprobe.jpg");
    shared.files.normalMap = test::sourcePath("images/normalmap.png");
    auto objects = live::SceneObjects::load(*scene, shared, io::loadImage);
    ASSERT_TRUE(objects) << objects.error();
    objects_.emplace(std::move(*objects));
    EXPECT_TRUE(objects_->applySceneValues().empty());
    camera_ = render::OrbitCamera(scene::cameraPose(scene->camera));
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }

  // The left and the right object's centre pixels of a frame of every object.
  std::pair<glm::dvec4, glm::dvec4> draw() {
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

}  // namespace
