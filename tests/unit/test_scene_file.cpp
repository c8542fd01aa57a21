// The scene-file parser (app/scene): a file of several objects reads into
// values with paths relative to the file, writes back to the same scene, and
// every bad file is refused in words naming the file and the JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/vec4.hpp>

#include "scene/scene_file.h"
#include "temp_dir.h"

namespace ps::scene {
namespace {

const char* kTwoObjects = R"({
  "camera": {"target": [0, 0.5, 0], "distance": 5, "yaw": 10, "pitch": 30, "fov": 40},
  "light": {"position": [1, 3, 2]},
  "environment": {"probe": "../images/lightprobe.jpg"},
  "objects": [
    {"name": "ball", "mesh": "sphere", "vert": "../shaders/default.vert", "frag": "../shaders/phong.frag",
     "transform": {"translate": [-1, 0, 0], "rotate": [0, 90, 0], "scale": 0.5},
     "uniforms": {"shininess": 64, "materialDiffuse": [1, 0, 0]}},
    {"name": "boat", "mesh": "meshes/boat.obj", "fit": false, "vert": "v.vert", "frag": "f.frag",
     "normalMap": "flat.png", "textures": {"wood": "wood.png"}}
  ]
})";

std::string errorOf(const std::string& text) {
  auto parsed = parseSceneFile(text, "/s/a.json");
  return parsed ? std::string("(parsed)") : parsed.error();
}

TEST(SceneFile, ReadsObjectsWithPathsRelativeToTheFile) {
  auto scene = parseSceneFile(kTwoObjects, "/work/scenes/two.json");
  ASSERT_TRUE(scene) << scene.error();
  ASSERT_EQ(scene->objects.size(), 2u);
  const SceneObject& ball = scene->objects[0];
  EXPECT_EQ(ball.name, "ball");
  EXPECT_EQ(ball.mesh, MeshKind::Sphere);
  EXPECT_EQ(ball.vertex, "/work/shaders/default.vert");
  EXPECT_EQ(ball.transform.scale, glm::vec3(0.5f));
  EXPECT_EQ(ball.transform.rotateDegrees, glm::vec3(0, 90, 0));
  EXPECT_NE(ball.uniforms.find("shininess"), std::string::npos);
  const SceneObject& boat = scene->objects[1];
  EXPECT_EQ(boat.mesh, MeshKind::Obj);
  EXPECT_EQ(boat.meshFile, "/work/scenes/meshes/boat.obj");
  EXPECT_FALSE(boat.fitMesh);
  ASSERT_EQ(boat.textures.size(), 1u);
  EXPECT_EQ(boat.textures[0].uniform, "wood");
  EXPECT_EQ(boat.textures[0].file, "/work/scenes/wood.png");
  EXPECT_EQ(boat.normalMap, "/work/scenes/flat.png");
  EXPECT_TRUE(ball.normalMap.empty());
  EXPECT_EQ(scene->lightProbe, "/work/images/lightprobe.jpg");
  EXPECT_TRUE(scene->normalMap.empty());
  ASSERT_TRUE(scene->light.position.has_value());
  EXPECT_FALSE(scene->light.diffuse.has_value());
  EXPECT_NEAR(cameraPose(scene->camera).pitch, 30.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(lensOf(scene->camera).fovY, 40.0 * M_PI / 180.0, 1e-6);
  EXPECT_EQ(scene->camera.distance, 5.0f);
  // A camera moved in the window is saved in round degrees where it can be.
  const SceneCamera back = sceneCameraOf(cameraPose(scene->camera), lensOf(scene->camera));
  EXPECT_EQ(back.pitchDegrees, 30.0f);
  EXPECT_EQ(back.fovDegrees, 40.0f);
}

TEST(SceneFile, WritesBackToTheSameScene) {
  auto scene = parseSceneFile(kTwoObjects, "/work/scenes/two.json");
  ASSERT_TRUE(scene) << scene.error();
  const std::string text = sceneFileJson(*scene);
  EXPECT_NE(text.find("\"../shaders/phong.frag\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"pitch\": 30"), std::string::npos) << text;
  auto again = parseSceneFile(text, "/work/scenes/two.json");
  ASSERT_TRUE(again) << again.error() << "\n" << text;
  EXPECT_EQ(sceneFileJson(*again), text);
  EXPECT_EQ(again->objects[1].meshFile, scene->objects[1].meshFile);
  EXPECT_EQ(again->camera.pitchDegrees, scene->camera.pitchDegrees);
  EXPECT_EQ(again->objects[0].transform.scale, scene->objects[0].transform.scale);
}

TEST(SceneFile, ModelMatrixScalesThenRotatesXYZThenTranslates) {
  Transform t;
  t.translate = {1, 2, 3};
  t.rotateDegrees = {90, 90, 0};
  t.scale = {2, 2, 2};
  // +y scaled to 2, turned about X to +z (2), about Y to +x (2), moved by (1,2,3).
  const glm::vec4 p = modelMatrix(t) * glm::vec4(0, 1, 0, 1);
  EXPECT_NEAR(p.x, 3.0f, 1e-5);
  EXPECT_NEAR(p.y, 2.0f, 1e-5);
  EXPECT_NEAR(p.z, 3.0f, 1e-5);
}

void expectMoves(const Transform& t, glm::vec3 from, glm::vec3 to) {
  const glm::vec4 p = modelMatrix(t) * glm::vec4(from, 1.0f);
  EXPECT_NEAR(p.x, to.x, 1e-5) << "x of " << from.x << "," << from.y << "," << from.z;
  EXPECT_NEAR(p.y, to.y, 1e-5) << "y of " << from.x << "," << from.y << "," << from.z;
  EXPECT_NEAR(p.z, to.z, 1e-5) << "z of " << from.x << "," << from.y << "," << from.z;
}

// 90 degrees each, alone: a rotation read as radians (90 rad) would turn
// the axes somewhere else.
TEST(SceneFile, ModelMatrixTurnsEachAxisByItsDegreesAlone) {
  Transform t;
  t.rotateDegrees = {90, 0, 0};
  expectMoves(t, {0, 1, 0}, {0, 0, 1});
  t.rotateDegrees = {0, 90, 0};
  expectMoves(t, {0, 0, 1}, {1, 0, 0});
  t.rotateDegrees = {0, 0, 90};
  expectMoves(t, {1, 0, 0}, {0, 1, 0});
  expectMoves(t, {0, 1, 0}, {-1, 0, 0});
}

// The documented order, worked on the point in doubles with sines and
// cosines of its own rather than through glm.
glm::vec3 scaledTurnedMoved(const Transform& t, glm::vec3 point) {
  double x = double(point.x) * t.scale.x, y = double(point.y) * t.scale.y, z = double(point.z) * t.scale.z;
  const auto turn = [](double degrees, double& a, double& b) {
    const double r = degrees * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
    const double a2 = c * a - s * b;
    b = s * a + c * b;
    a = a2;
  };
  turn(t.rotateDegrees.x, y, z);
  turn(t.rotateDegrees.y, z, x);
  turn(t.rotateDegrees.z, x, y);
  return {float(x + t.translate.x), float(y + t.translate.y), float(z + t.translate.z)};
}

TEST(SceneFile, ModelMatrixMatchesScaleThenXThenYThenZThenTranslate) {
  Transform t;
  t.translate = {0.5f, -1, 2};
  t.rotateDegrees = {20, -35, 70};
  t.scale = {1.5f, 0.5f, 2};
  for (const glm::vec3 point : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(-2, 3, 0.25f)})
    expectMoves(t, point, scaledTurnedMoved(t, point));
}

TEST(SceneFile, BadJsonSaysWhere) {
  const std::string e = errorOf("{\n  \"objects\": [\n    {\"name\": }\n  ]\n}");
  EXPECT_EQ(e.rfind("/s/a.json:3:", 0), 0u) << e;
  EXPECT_NE(e.find("not valid JSON"), std::string::npos) << e;
  EXPECT_NE(errorOf("[1, 2]").find("a scene file is a JSON object, not an array"), std::string::npos);
  EXPECT_NE(errorOf("").find("not valid JSON"), std::string::npos);
}

TEST(SceneFile, WrongTypesNameTheJsonPath) {
  const std::string base = R"({"objects": [{"name": "a", "mesh": "sphere", "vert": "a.vert", "frag": "a.frag"}, )";
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": 3, "vert": "b.vert", "frag": "b.frag"}]})"),
            "/s/a.json: objects[1].mesh: expected a string, got a whole number");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "boat", "vert": "b.vert", "frag": "b.frag"}]})"),
            "/s/a.json: objects[1].mesh: 'boat' is no built-in mesh (plane, teapot, quad, sphere, cube, torus) "
            "and no .obj file");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "cube", "frag": "b.frag"}]})"),
            "/s/a.json: objects[1].vert: is missing");
  EXPECT_EQ(errorOf(base + R"({"name": "a", "mesh": "cube", "vert": "b.vert", "frag": "b.frag"}]})"),
            "/s/a.json: objects[1].name: 'a' names an earlier object too; each object's name is its own");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "cube", "vert": "b", "frag": "b",
                               "transform": {"translate": [1, 2]}}]})"),
            "/s/a.json: objects[1].transform.translate: expected an array of 3 numbers within +-1e6, got an array");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "cube", "vert": "b", "frag": "b", "frg": "x"}]})"),
            "/s/a.json: objects[1]: unknown field 'frg' (the fields here are name, mesh, fit, transform, vert, "
            "frag, normalMap, textures, uniforms, floatOn)");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "cube", "vert": "b", "frag": "b", "floatOn": "sea"}]})"),
            "/s/a.json: objects[1].floatOn: 'sea' names no object of the scene");
  EXPECT_EQ(errorOf(base + R"({"name": "b", "mesh": "cube", "vert": "b", "frag": "b", "floatOn": "b"}]})"),
            "/s/a.json: objects[1].floatOn: 'b' is the object itself");
  EXPECT_EQ(errorOf(base + R"("sphere"]})"), "/s/a.json: objects[1]: expected an object, got a string");
  EXPECT_EQ(errorOf(R"({"objects": []})"), "/s/a.json: objects: is empty: a scene has at least one object");
  // nlohmann-json throws out_of_range, not a parse error, for a number past
  // a double (found by fuzz_scene).
  EXPECT_NE(errorOf(R"({"objects": 9e999})").find("/s/a.json: not usable JSON: "), std::string::npos);
  EXPECT_EQ(errorOf(R"({"camera": {"distance": -1}, "objects": [{"name": "a", "mesh": "sphere", "vert": "a",
                        "frag": "a"}]})"),
            "/s/a.json: camera.distance: is -1.000000; it is above 0 and at most 50");
  EXPECT_EQ(errorOf(R"({"format": 2, "objects": []})"),
            "/s/a.json: format: expected a whole number from 1 to 1, got a whole number");
}

TEST(SceneFile, HugeArraysAndStringsAreRefused) {
  std::string objects;
  for (int i = 0; i < 65; ++i)
    objects += std::string(i ? "," : "") + R"({"name": "o)" + std::to_string(i) +
               R"(", "mesh": "cube", "vert": "a", "frag": "b"})";
  EXPECT_EQ(errorOf(R"({"objects": [)" + objects + "]}"),
            "/s/a.json: objects: holds 65 objects; at most 64 are read");
  const std::string longName(5000, 'x');
  EXPECT_EQ(errorOf(R"({"objects": [{"name": ")" + longName + R"(", "mesh": "cube", "vert": "a", "frag": "b"}]})"),
            "/s/a.json: objects[0].name: is 5000 bytes long; at most 4096 are read");
  std::string numbers;
  for (int i = 0; i < 5000; ++i) numbers += std::string(i ? "," : "") + "1";
  const std::string longValue = errorOf(
      R"({"objects": [{"name": "a", "mesh": "cube", "vert": "a", "frag": "b", "uniforms": {"u": [)" + numbers + "]}}]}");
  EXPECT_NE(longValue.find("objects[0].uniforms: the value of a uniform is too long"), std::string::npos) << longValue;
  const std::string big(SceneLimits::kFileBytes + 1, ' ');
  EXPECT_NE(errorOf(big).find("a scene file is at most 1048576"), std::string::npos);
}

TEST(SceneFile, DeepNestingIsRefusedWithoutBuildingIt) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(errorOf(deep), "/s/a.json: the JSON nests deeper than 10 levels");
  const std::string inUniforms = R"({"objects": [{"name": "a", "mesh": "cube", "vert": "a", "frag": "b",
      "uniforms": {"u": [[[[[[[[1]]]]]]]]}}]})";
  EXPECT_EQ(errorOf(inUniforms), "/s/a.json: the JSON nests deeper than 10 levels");
}

TEST(SceneFile, LoadNamesAMissingFile) {
  test::TempDir dir("scene_file");
  auto missing = loadSceneFile(dir / "none.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("none.json: no such scene file"), std::string::npos);
  {
    std::ofstream(dir / "s.json") << kTwoObjects;
  }
  auto loaded = loadSceneFile(dir / "s.json");
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(loaded->objects[1].meshFile, (dir.path() / "meshes/boat.obj").lexically_normal());
}

}  // namespace
}  // namespace ps::scene
