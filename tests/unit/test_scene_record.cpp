// The scene record (export/scene_record.h): the JSON an exported image
// carries so that `render --from-image` can make it again.
#include "export/scene_record.h"

#include <gtest/gtest.h>

#include <functional>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "watch/content_hash.h"
#include "render/camera.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace ps::exporting;
using json = nlohmann::ordered_json;

std::uint32_t bits(float f) { return std::bit_cast<std::uint32_t>(f); }

// A yaw as the viewer leaves it: many small drags, each wrapped.
float yawAfterManyOrbits() {
  ps::render::OrbitCamera camera;
  for (int i = 0; i < 5000; ++i) camera.orbit(0.0137f + float(i % 7) * 1e-4f, 0.0f);
  return camera.pose().yaw;
}

SceneRecord sampleRecord() {
  SceneRecord r;
  r.program = "ProgrammableShading 0.1.0";
  r.files = {{"vertex shader", "/abs/shaders/phong.vert", "fnv1a64:0123456789abcdef"},
             {"fragment shader", "/abs/shaders/phong.frag", "fnv1a64:fedcba9876543210"},
             {"include", "/abs/shaders/lib/light \"quoted\" \xc3\xa9.glsl", ""},
             {"light probe", "/abs/images/probe.exr", "fnv1a64:00000000000000ff"}};
  r.uniforms = "{\n  \"shininess\": 32,\n  \"materialDiffuse\": [\n    0.1,\n    0.3,\n    0.8\n  ]\n}";
  r.scene.camera.target = {0.1f, -1e-7f, 3.4e38f};
  r.scene.camera.distance = 1.0f / 3.0f;
  r.scene.camera.yaw = yawAfterManyOrbits();
  r.scene.camera.pitch = -0.611f;
  r.scene.lens.fovY = 0.9f;
  r.scene.lens.nearPlane = 1e-7f;
  r.scene.lens.farPlane = 3.4e38f;
  r.scene.mesh = ps::live::MeshKind::Teapot;
  r.scene.planeQuads = 17;
  r.scene.time = 12345.678f;
  r.output.width = 1920;
  r.output.height = 1080;
  r.output.samples = 8;
  r.output.supersample = 4;
  r.output.transparent = true;
  return r;
}

json sampleJson() { return json::parse(toJson(sampleRecord())); }

std::string errorFor(const json& j) {
  auto r = sceneRecordFromJson(j.dump());
  return r.ok() ? std::string("(accepted)") : r.error();
}

// A record is a stranger's text: nesting 100,000 deep fails in words,
// without running out of stack.
TEST(SceneRecordJson, NestingAHundredThousandDeepFailsInWords) {
  const std::string deep = "{\"format\": 2, \"files\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  auto r = sceneRecordFromJson(deep);
  ASSERT_FALSE(r);
  EXPECT_FALSE(r.error().empty());
}

TEST(SceneRecord, JsonRoundTripKeepsEveryField) {
  const SceneRecord a = sampleRecord();
  auto parsed = sceneRecordFromJson(toJson(a));
  ASSERT_TRUE(parsed.ok()) << parsed.error();
  const SceneRecord& b = *parsed;
  EXPECT_EQ(b.format, a.format);
  EXPECT_EQ(b.program, a.program);
  ASSERT_EQ(b.files.size(), a.files.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    EXPECT_EQ(b.files[i].role, a.files[i].role) << i;
    EXPECT_EQ(b.files[i].path, a.files[i].path) << i;
    EXPECT_EQ(b.files[i].hash, a.files[i].hash) << i;
  }
  EXPECT_EQ(b.uniforms, a.uniforms);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(bits(b.scene.camera.target[c]), bits(a.scene.camera.target[c])) << c;
  EXPECT_EQ(bits(b.scene.camera.distance), bits(a.scene.camera.distance));
  EXPECT_EQ(bits(b.scene.camera.yaw), bits(a.scene.camera.yaw));
  EXPECT_EQ(bits(b.scene.camera.pitch), bits(a.scene.camera.pitch));
  EXPECT_EQ(bits(b.scene.lens.fovY), bits(a.scene.lens.fovY));
  EXPECT_EQ(bits(b.scene.lens.nearPlane), bits(a.scene.lens.nearPlane));
  EXPECT_EQ(bits(b.scene.lens.farPlane), bits(a.scene.lens.farPlane));
  EXPECT_EQ(b.scene.mesh, a.scene.mesh);
  EXPECT_EQ(b.scene.planeQuads, a.scene.planeQuads);
  EXPECT_EQ(bits(b.scene.time), bits(a.scene.time));
  EXPECT_EQ(b.output.width, a.output.width);
  EXPECT_EQ(b.output.height, a.output.height);
  EXPECT_EQ(b.output.samples, a.output.samples);
  EXPECT_EQ(b.output.supersample, a.output.supersample);
  EXPECT_EQ(b.output.transparent, a.output.transparent);
}

TEST(SceneRecord, AwkwardFloatsComeBackBitForBit) {
  const float values[] = {0.1f,     1e-7f,   3.4e38f,  FLT_MAX,  FLT_MIN,  FLT_TRUE_MIN, -0.0f,
                          1.0f / 3, 16777217.0f, std::nextafter(1.0f, 2.0f), 0.3f, yawAfterManyOrbits()};
  for (float v : values) {
    SceneRecord r;
    r.output.width = 64;
    r.output.height = 64;
    r.scene.time = v;
    r.scene.camera.yaw = -v;
    auto back = sceneRecordFromJson(toJson(r));
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(bits(back->scene.time), bits(v)) << v;
    EXPECT_EQ(bits(back->scene.camera.yaw), bits(-v)) << v;
  }
}

TEST(SceneRecord, FloatsAreWrittenShort) {
  SceneRecord r;
  r.scene.time = 0.1f;
  const json j = json::parse(toJson(r));
  EXPECT_EQ(j["time"].dump(), "0.1");  // not 0.10000000149011612
}

TEST(SceneRecord, MeshIsWrittenByName) {
  SceneRecord r;
  r.scene.mesh = ps::live::MeshKind::Plane;
  EXPECT_EQ(json::parse(toJson(r))["mesh"], "plane");
  r.scene.mesh = ps::live::MeshKind::Teapot;
  EXPECT_EQ(json::parse(toJson(r))["mesh"], "teapot");
  json j = sampleJson();
  j["mesh"] = "cone";
  EXPECT_NE(errorFor(j).find("mesh 'cone'"), std::string::npos) << errorFor(j);
}

TEST(SceneRecord, EveryMeshReadsBackAndOnlyAnObjSaysWhetherItIsFitted) {
  for (ps::MeshKind kind : {ps::MeshKind::Quad, ps::MeshKind::Sphere, ps::MeshKind::Cube, ps::MeshKind::Torus}) {
    SceneRecord r;
    r.scene.mesh = kind;
    const json j = json::parse(toJson(r));
    EXPECT_FALSE(j.contains("fitMesh"));
    json sample = sampleJson();
    sample["mesh"] = j["mesh"];
    auto back = sceneRecordFromJson(sample.dump());
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(back->scene.mesh, kind);
  }
  json j = sampleJson();
  j["mesh"] = "obj";
  j["fitMesh"] = false;
  auto back = sceneRecordFromJson(j.dump());
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->scene.mesh, ps::MeshKind::Obj);
  EXPECT_FALSE(back->scene.fitMesh);
  EXPECT_EQ(json::parse(toJson(*back))["fitMesh"], false);
  j["fitMesh"] = "no";
  EXPECT_NE(errorFor(j).find("fitMesh"), std::string::npos) << errorFor(j);
}

TEST(SceneRecord, MissingFieldsAreNamed) {
  for (const char* field : {"program", "files", "uniforms", "camera", "mesh", "time", "width", "transparent"}) {
    json j = sampleJson();
    j.erase(field);
    EXPECT_EQ(errorFor(j), std::string("the scene record has no '") + field + "' field");
  }
  json j = sampleJson();
  j["camera"].erase("yaw");
  EXPECT_EQ(errorFor(j), "the scene record has no 'camera.yaw' field");
  j = sampleJson();
  j["files"][1].erase("hash");
  EXPECT_EQ(errorFor(j), "the scene record has no 'files[1].hash' field");
  j = sampleJson();
  j.erase("format");
  EXPECT_EQ(errorFor(j), "the scene record has no 'format' field");
}

TEST(SceneRecord, WrongTypesAreRefusedInWords) {
  json j = sampleJson();
  j["width"] = "wide";
  EXPECT_EQ(errorFor(j), "the scene record's 'width' is a string, expected a whole number");
  j = sampleJson();
  j["width"] = 1.5;
  EXPECT_EQ(errorFor(j), "the scene record's 'width' is a number, expected a whole number");
  j = sampleJson();
  j["camera"]["target"] = json::array({1, 2});
  EXPECT_EQ(errorFor(j), "the scene record's 'camera.target' is an array, expected an array of 3 numbers");
  j = sampleJson();
  j["transparent"] = 1;
  EXPECT_EQ(errorFor(j), "the scene record's 'transparent' is a whole number, expected true or false");
  j = sampleJson();
  j["files"] = json::object();
  EXPECT_EQ(errorFor(j), "the scene record's 'files' is an object, expected an array");
  j = sampleJson();
  j["time"] = nullptr;
  EXPECT_EQ(errorFor(j), "the scene record's 'time' is null, expected a number");
}

TEST(SceneRecord, NotJsonOrNotAnObject) {
  auto r = sceneRecordFromJson("{\"format\": 1,");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "the scene record is not valid JSON");
  r = sceneRecordFromJson("[1, 2]");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "the scene record is an array, not a JSON object");
  r = sceneRecordFromJson("");
  ASSERT_FALSE(r.ok());
}

TEST(SceneRecord, NewerFormatIsRefusedBeforeItsFields) {
  json j = sampleJson();
  j["format"] = 4;
  j.erase("camera");  // a newer record may be laid out differently
  EXPECT_EQ(errorFor(j),
            "the scene record was made by a newer ProgrammableShading (record format 4); this program reads formats "
            "up to 3");
  j["format"] = 0;
  EXPECT_NE(errorFor(j).find("format 0"), std::string::npos) << errorFor(j);
}

// A scene file's picture (format 3): every object's name and values travel,
// and its files' roles name the object by its index.
TEST(SceneRecord, ObjectsOfASceneFileRoundTrip) {
  SceneRecord r = sampleRecord();
  r.files = {{"scene", "/s/a.json", ""}, {"objects[1] texture wood", "/s/wood.png", ""}};
  r.uniforms = R"({"shininess": 8})";
  r.objects = {{"ball", R"({"shininess": 8})"}, {"boat", R"({"colour": [0, 0, 1]})"}};
  const std::string text = toJson(r);
  EXPECT_NE(text.find("\"format\": 3"), std::string::npos) << text;
  auto back = sceneRecordFromJson(text);
  ASSERT_TRUE(back) << back.error();
  ASSERT_EQ(back->objects.size(), 2u);
  EXPECT_EQ(back->objects[1].name, "boat");
  EXPECT_NE(back->objects[1].uniforms.find("colour"), std::string::npos);
  const auto role = objectRoleOf(back->files[1].role);
  ASSERT_TRUE(role.has_value());
  EXPECT_EQ(role->first, 1u);
  EXPECT_EQ(role->second, "texture wood");
  EXPECT_FALSE(objectRoleOf("texture wood").has_value());
  EXPECT_FALSE(objectRoleOf("objects[x] mesh").has_value());
  // A record of the one mesh keeps format 2, which older programs read.
  r.objects.clear();
  EXPECT_NE(toJson(r).find("\"format\": 2"), std::string::npos);
  json j = json::parse(text);
  j["objects"] = json::array();
  EXPECT_NE(errorFor(j).find("'objects' is not an array of 1 to 64 objects"), std::string::npos) << errorFor(j);
}

TEST(SceneRecord, FindReturnsTheFirstFileWithTheRole) {
  SceneRecord r;
  r.files = {{"vertex shader", "/a.vert", ""}, {"include", "/x.glsl", ""}, {"include", "/y.glsl", ""}};
  ASSERT_NE(r.find("include"), nullptr);
  EXPECT_EQ(r.find("include"), &r.files[1]);
  EXPECT_EQ(r.find("vertex shader")->path, "/a.vert");
  EXPECT_EQ(r.find("normal map"), nullptr);
}

TEST(SceneRecordHash, MatchesPublishedFnv1aVectors) {
  EXPECT_EQ(hashText(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(hashText("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(hashText("foobar"), "fnv1a64:85944171f73967e8");
}

TEST(SceneRecordHash, IsContentHashInLowercaseHex) {
  const std::string text = "#version 330\nvoid main() {}\n";
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(ps::live::contentHash(text)));
  EXPECT_EQ(hashText(text), std::string("fnv1a64:") + expected);
  EXPECT_EQ(hashText(text).size(), 8u + 16u);
}

TEST(SceneRecordFiles, RecordFileIsAbsoluteAndHashesTheBytes) {
  ps::test::TempDir dir("ps_scene_record");
  const fs::path file = dir.write("shaders", "phong.frag", "void main() {}\n");
  const fs::path roundabout = dir.path() / "shaders" / "." / "sub" / ".." / "phong.frag";
  const FileRecord r = recordFile("fragment shader", roundabout);
  EXPECT_EQ(r.role, "fragment shader");
  EXPECT_EQ(r.path, file.lexically_normal().string());
  EXPECT_TRUE(fs::path(r.path).is_absolute());
  EXPECT_EQ(r.hash, hashText("void main() {}\n"));
  EXPECT_EQ(recordFile("include", dir / "none.glsl").hash, "");
}

TEST(SceneRecordFiles, ChangedSourcesNamesEditedAndMissingFilesOnly) {
  ps::test::TempDir dir("ps_scene_record");
  const fs::path vert = dir.write("s", "a.vert", "vertex\n");
  const fs::path frag = dir.write("s", "a.frag", "fragment\n");
  const fs::path inc = dir.write("s", "lib.glsl", "include\n");
  SceneRecord r;
  r.files = {recordFile("vertex shader", vert), recordFile("fragment shader", frag), recordFile("include", inc)};
  EXPECT_TRUE(changedSources(r).empty());

  std::ofstream(frag) << "fragment, edited\n";
  fs::remove(inc);
  const std::vector<std::string> expected = {
      "fragment shader " + frag.string() + " has changed since the image was made",
      "include " + inc.string() + " is missing"};
  EXPECT_EQ(changedSources(r), expected);

  std::ofstream(frag) << "fragment\n";  // the same bytes again: not a change
  EXPECT_EQ(changedSources(r), std::vector<std::string>{expected[1]});
}

// Images exported before the record held a SceneState and an OutputSpec
// carry this text; the record is still format 1, laid out as it was, so
// they still render again with --from-image.
TEST(SceneRecord, AFormatOneRecordFromBeforeReadsIntoSceneAndOutput) {
  const char* old = R"({
  "format": 1,
  "program": "ProgrammableShading 0.1.0",
  "files": [{"role": "vertex shader", "path": "/a/default.vert", "hash": "fnv1a64:0123456789abcdef"}],
  "uniforms": {"shininess": 12},
  "camera": {"target": [0.5, 0, -1], "distance": 4.5, "yaw": 0.25, "pitch": -0.5, "fovY": 0.7, "near": 0.1,
             "far": 50},
  "mesh": "teapot",
  "planeQuads": 64,
  "time": 2.5,
  "width": 320,
  "height": 200,
  "samples": 2,
  "supersample": 4,
  "transparent": true
})";
  auto r = sceneRecordFromJson(old);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->format, 1);
  EXPECT_EQ(r->scene.camera.target, glm::vec3(0.5f, 0.0f, -1.0f));
  EXPECT_FLOAT_EQ(r->scene.camera.distance, 4.5f);
  EXPECT_FLOAT_EQ(r->scene.camera.yaw, 0.25f);
  EXPECT_FLOAT_EQ(r->scene.camera.pitch, -0.5f);
  EXPECT_FLOAT_EQ(r->scene.lens.fovY, 0.7f);
  EXPECT_FLOAT_EQ(r->scene.lens.nearPlane, 0.1f);
  EXPECT_FLOAT_EQ(r->scene.lens.farPlane, 50.0f);
  EXPECT_EQ(r->scene.mesh, ps::MeshKind::Teapot);
  EXPECT_EQ(r->scene.planeQuads, 64);
  EXPECT_FLOAT_EQ(r->scene.time, 2.5f);
  EXPECT_EQ(r->output.width, 320);
  EXPECT_EQ(r->output.height, 200);
  EXPECT_EQ(r->output.samples, 2);
  EXPECT_EQ(r->output.supersample, 4);
  EXPECT_TRUE(r->output.transparent);
  EXPECT_NE(r->uniforms.find("shininess"), std::string::npos);
}

TEST(SceneRecord, TheJsonKeepsTheFormatOneLayoutAsFormatTwo) {
  std::vector<std::string> top, camera;
  const json j = sampleJson();
  for (const auto& item : j.items()) top.push_back(item.key());
  for (const auto& item : j["camera"].items()) camera.push_back(item.key());
  EXPECT_EQ(j["format"], 2) << "written as the format this program writes, whatever the record read said";
  EXPECT_EQ(top, (std::vector<std::string>{"format", "program", "files", "uniforms", "camera", "mesh", "planeQuads",
                                           "time", "width", "height", "samples", "supersample", "transparent"}));
  EXPECT_EQ(camera, (std::vector<std::string>{"target", "distance", "yaw", "pitch", "fovY", "near", "far"}));
}

TEST(SceneRecord, HostileNumbersAreRefusedInWords) {
  const std::vector<std::pair<std::function<void(json&)>, std::string>> cases = {
      {[](json& j) { j["samples"] = -3; }, "samples -3"},
      {[](json& j) { j["samples"] = 3; }, "samples 3"},
      {[](json& j) { j["width"] = 0; }, "size 0x"},
      {[](json& j) { j["height"] = 100000; }, "x100000"},
      {[](json& j) { j["supersample"] = 8; }, "supersample 8"},
      {[](json& j) { j["planeQuads"] = 0; }, "planeQuads 0"},
      {[](json& j) { j["planeQuads"] = 1000000; }, "planeQuads 1000000"},
      {[](json& j) { j["camera"]["distance"] = -1.0; }, "distance"},
      {[](json& j) { j["camera"]["fovY"] = 4.0; }, "field of view"},
      {[](json& j) { j["camera"]["near"] = 0.0; }, "near"},
      {[](json& j) { j["camera"]["yaw"] = 1e300; }, "not finite"},
      {[](json& j) { j["mesh"] = "spaceship"; }, "spaceship"},
  };
  for (const auto& [edit, words] : cases) {
    json j = sampleJson();
    edit(j);
    EXPECT_NE(errorFor(j).find(words), std::string::npos) << words << ": " << errorFor(j);
  }
  EXPECT_EQ(errorFor(sampleJson()), "(accepted)");
}

}  // namespace

