// Presets (live/preset.h): JSON files of uniform values, written atomically,
// read back with one message per problem; and `--set name=values`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "uniforms/preset.h"

namespace {

using namespace ps::live;
namespace fs = std::filesystem;

// isArray: what GL says for `float w[1]` (its name is reflected as "w[0]"),
// which arraySize alone cannot tell from a plain float.
ReflectedUniform U(const std::string& name, GLenum type, int arraySize = 1, bool isArray = false) {
  ReflectedUniform u;
  u.name = name;
  u.type = type;
  u.arraySize = arraySize;
  u.isArray = isArray || arraySize > 1;
  if (isSampler(type)) u.textureUnits.assign(std::size_t(arraySize), 0);
  return u;
}

UniformTable sampleTable() {
  UniformTable t;
  t.update({U("materialDiffuse", GL_FLOAT_VEC3), U("shininess", GL_FLOAT), U("count", GL_INT),
            U("flag", GL_BOOL), U("mask", GL_BOOL_VEC2), U("offsets", GL_FLOAT_VEC2, 2), U("m", GL_FLOAT_MAT2),
            U("big", GL_UNSIGNED_INT), U("time", GL_FLOAT), U("mvp", GL_FLOAT_MAT4)},
           {});
  return t;
}

class PresetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("ps-preset-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::string problems(const PresetLoad& l) {
    std::string out;
    for (const auto& p : l.problems) out += p + "\n";
    return out;
  }

  fs::path dir_;
};

TEST_F(PresetTest, RoundTrip) {
  auto t = sampleTable();
  ASSERT_TRUE(t.set("materialDiffuse", {0.1, 0.25, 1}));
  ASSERT_TRUE(t.set("shininess", {64.5}));
  ASSERT_TRUE(t.set("count", {-3}));
  ASSERT_TRUE(t.set("flag", {1}));
  ASSERT_TRUE(t.set("mask", {0, 1}));
  ASSERT_TRUE(t.set("offsets", {1, 2, 3, 4}));
  ASSERT_TRUE(t.set("m", {1, 2, 3, 4}));
  ASSERT_TRUE(t.set("big", {4000000000.0}));
  const auto path = dir_ / "phong.frag.preset.json";
  ASSERT_TRUE(savePreset(path, t));

  const std::string text = read(path);
  EXPECT_NE(text.find("\"materialDiffuse\": [\n    0.1,"), std::string::npos) << text;
  EXPECT_NE(text.find("\"flag\": true"), std::string::npos) << text;
  EXPECT_NE(text.find("\"count\": -3"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"time\""), std::string::npos) << "app-fed uniforms are not saved\n" << text;
  EXPECT_EQ(text.find("\"mvp\""), std::string::npos) << text;

  auto fresh = sampleTable();
  const auto load = loadPreset(path, fresh);
  EXPECT_TRUE(load.ok()) << problems(load);
  EXPECT_EQ(load.applied.size(), 8u);
  for (const auto& e : t.entries()) {
    EXPECT_EQ(fresh.find(e.name)->value, e.value) << e.name;
  }
}

// A one-element array is an array in the file too, so that the file says
// what the shader declares and loads back into it.
TEST_F(PresetTest, AOneElementArrayStaysAnArray) {
  UniformTable t;
  t.update({U("weights", GL_FLOAT, 1, true), U("single", GL_FLOAT)}, {});
  ASSERT_TRUE(t.set("weights", {0.5}));
  ASSERT_TRUE(t.set("single", {0.25}));
  const std::string text = presetJson(t);
  EXPECT_NE(text.find("\"weights\": [\n    0.5\n  ]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"single\": 0.25"), std::string::npos) << text;
  UniformTable fresh;
  fresh.update({U("weights", GL_FLOAT, 1, true), U("single", GL_FLOAT)}, {});
  const auto load = applyPresetJson(text, "test", fresh);
  EXPECT_TRUE(load.ok()) << problems(load);
  EXPECT_EQ(fresh.find("weights")->value, std::vector<double>{0.5});
}

// Hostile JSON: nesting 100,000 deep is refused in words, without running
// out of stack while parsing or destroying it.
TEST_F(PresetTest, NestingAHundredThousandDeepIsRefusedInWords) {
  auto t = sampleTable();
  const std::string deep = "{\"shininess\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const auto load = applyPresetJson(deep, "deep.json", t);
  EXPECT_FALSE(load.ok());
  EXPECT_EQ(problems(load),
            "deep.json: shininess: expected a number, true/false or an array of them, got an array holding array\n");
}

TEST_F(PresetTest, FloatsAreWrittenAsTheirShortestText) {
  UniformTable t;
  t.update({U("g", GL_FLOAT)}, {});
  ASSERT_TRUE(t.set("g", {double(0.3f)}));  // what a float slider hands back
  const auto path = dir_ / "p.json";
  ASSERT_TRUE(savePreset(path, t));
  EXPECT_EQ(read(path), "{\n  \"g\": 0.3\n}\n");
}

TEST_F(PresetTest, BadJsonIsOneMessageWithItsPosition) {
  const auto path = write("bad.json", "{\n  \"shininess\": 32,\n  \"materialDiffuse\": [0.1, 0.3 0.8]\n}\n");
  auto t = sampleTable();
  const auto before = t.find("shininess")->value;
  const auto load = loadPreset(path, t);
  EXPECT_FALSE(load.readable);
  ASSERT_EQ(load.problems.size(), 1u) << problems(load);
  const std::string& m = load.problems[0];
  EXPECT_EQ(m.rfind(path.string() + ":3:", 0), 0u) << m;
  EXPECT_NE(m.find("not valid JSON: syntax error"), std::string::npos) << m;
  EXPECT_EQ(m.find("[json.exception"), std::string::npos) << m;
  EXPECT_EQ(t.find("shininess")->value, before);  // nothing applied
}

TEST_F(PresetTest, EmptyFileAndNonObject) {
  auto t = sampleTable();
  auto load = loadPreset(write("empty.json", ""), t);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_NE(load.problems[0].find("not valid JSON"), std::string::npos) << load.problems[0];
  load = loadPreset(write("array.json", "[1, 2]"), t);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_NE(load.problems[0].find("a preset is a JSON object of uniform name -> value, but this file holds an array"),
            std::string::npos)
      << load.problems[0];
  EXPECT_FALSE(load.readable);
}

TEST_F(PresetTest, MissingFile) {
  auto t = sampleTable();
  const auto load = loadPreset(dir_ / "none.json", t);
  EXPECT_FALSE(load.readable);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_NE(load.problems[0].find("none.json"), std::string::npos) << load.problems[0];
}

TEST_F(PresetTest, EachProblemIsReportedAndTheOtherValuesApply) {
  const auto path = write("mixed.json",
                          "{\n"
                          "  \"shinyness\": 10,\n"
                          "  \"materialDiffuse\": [1, 0],\n"
                          "  \"shininess\": 99,\n"
                          "  \"count\": \"many\",\n"
                          "  \"time\": 3,\n"
                          "  \"offsets\": [[1, 2], [3, 4]],\n"
                          "  \"flag\": true\n"
                          "}\n");
  auto t = sampleTable();
  const auto load = loadPreset(path, t);
  EXPECT_TRUE(load.readable);
  EXPECT_FALSE(load.ok());
  const std::string where = path.string() + ": ";
  ASSERT_EQ(load.problems.size(), 4u) << problems(load);
  EXPECT_EQ(load.problems[0], where + "no uniform named 'shinyness' in this shader; did you mean 'shininess'?");
  EXPECT_EQ(load.problems[1], where + "materialDiffuse takes 3 values, got 2");
  EXPECT_EQ(load.problems[2], where + "count: expected a number, true/false or an array of them, got string");
  EXPECT_EQ(load.problems[3], where + "time is set by the app every frame and cannot be set here");
  EXPECT_EQ(load.applied, (std::vector<std::string>{"shininess", "offsets", "flag"}));
  EXPECT_EQ(t.find("shininess")->value, std::vector<double>{99});
  EXPECT_EQ(t.find("offsets")->value, (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(t.find("flag")->value, std::vector<double>{1});
  EXPECT_EQ(t.find("materialDiffuse")->value, t.find("materialDiffuse")->defaultValue);
}

TEST_F(PresetTest, NumbersAFloatCannotHoldAreRefused) {
  auto t = sampleTable();
  const double before = t.find("shininess")->value.at(0);
  // 1e300 is a double, not a float: refused by name, the rest applies.
  auto load = applyPresetJson("{\"shininess\": 1e300, \"materialDiffuse\": [1, -1e39, 0], \"flag\": false}", "rec", t);
  ASSERT_EQ(load.problems.size(), 2u) << problems(load);
  EXPECT_NE(load.problems[0].find("shininess: "), std::string::npos) << load.problems[0];
  EXPECT_NE(load.problems[0].find("is not a finite number a float can hold"), std::string::npos) << load.problems[0];
  EXPECT_NE(load.problems[1].find("materialDiffuse"), std::string::npos) << load.problems[1];
  EXPECT_EQ(t.find("shininess")->value.at(0), before);
  EXPECT_EQ(load.applied, std::vector<std::string>{"flag"});
  // 1e999 is not even a double: the JSON parser throws out_of_range, which
  // is a message too, not the end of the program.
  load = applyPresetJson("{\"shininess\": 1e999}", "rec", t);
  ASSERT_EQ(load.problems.size(), 1u) << problems(load);
  EXPECT_NE(load.problems[0].find("1e999"), std::string::npos) << load.problems[0];
}

TEST_F(PresetTest, AtomicWriteLeavesNoTemporaryFile) {
  auto t = sampleTable();
  const auto path = dir_ / "a.preset.json";
  ASSERT_TRUE(savePreset(path, t));
  ASSERT_TRUE(t.set("shininess", {7}));
  ASSERT_TRUE(savePreset(path, t));  // over an existing one
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir_)) files.push_back(entry.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"a.preset.json"});
  EXPECT_NE(read(path).find("\"shininess\": 7"), std::string::npos);
}

TEST_F(PresetTest, SaveIntoAMissingDirectoryFailsAndWritesNothing) {
  auto t = sampleTable();
  const auto status = savePreset(dir_ / "no" / "such" / "p.json", t);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().find("p.json"), std::string::npos) << status.error();
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(PresetTest, PresetJsonIsWhatTheFileHolds) {
  auto t = sampleTable();
  ASSERT_TRUE(t.set("shininess", {12.5}));
  ASSERT_TRUE(t.set("flag", {1}));
  const std::string text = presetJson(t);
  const auto path = dir_ / "p.json";
  ASSERT_TRUE(savePreset(path, t));
  EXPECT_EQ(read(path), text + "\n");
  EXPECT_EQ(text.front(), '{');
  EXPECT_NE(text.find("\"shininess\": 12.5"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"mvp\""), std::string::npos) << text;
}

TEST_F(PresetTest, PresetJsonFollowsTheValues) {
  auto t = sampleTable();
  const std::string before = presetJson(t);
  ASSERT_TRUE(t.set("count", {41}));
  const std::string after = presetJson(t);
  EXPECT_NE(before, after);
  EXPECT_NE(after.find("\"count\": 41"), std::string::npos) << after;
}

TEST_F(PresetTest, ApplyPresetJsonRoundTripsWithoutAFile) {
  auto t = sampleTable();
  ASSERT_TRUE(t.set("materialDiffuse", {0.1, 0.7, 0.3}));
  ASSERT_TRUE(t.set("offsets", {5, 6, 7, 8}));
  ASSERT_TRUE(t.set("big", {3000000000.0}));
  auto fresh = sampleTable();
  const auto load = applyPresetJson(presetJson(t), "scene record in a.png", fresh);
  EXPECT_TRUE(load.ok()) << problems(load);
  for (const auto& e : t.entries()) EXPECT_EQ(fresh.find(e.name)->value, e.value) << e.name;
  EXPECT_EQ(fs::directory_iterator(dir_), fs::directory_iterator());  // nothing written
}

TEST_F(PresetTest, ApplyPresetJsonStartsMessagesWithWhere) {
  auto t = sampleTable();
  auto load = applyPresetJson("{\"shininess\": 3, \"nosuch\": 1}", "scene record in a.png", t);
  EXPECT_TRUE(load.readable);
  ASSERT_EQ(load.problems.size(), 1u) << problems(load);
  EXPECT_EQ(load.problems[0].rfind("scene record in a.png: no uniform named 'nosuch'", 0), 0u) << load.problems[0];
  EXPECT_EQ(load.applied, std::vector<std::string>{"shininess"});
  EXPECT_EQ(t.find("shininess")->value, std::vector<double>{3});

  load = applyPresetJson("{\n  \"a\": 1,\n  oops\n}", "here", t);
  EXPECT_FALSE(load.readable);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_EQ(load.problems[0].rfind("here:3:3: not valid JSON: ", 0), 0u) << load.problems[0];

  load = applyPresetJson("42", "there", t);
  EXPECT_FALSE(load.readable);
  ASSERT_EQ(load.problems.size(), 1u);
  EXPECT_EQ(load.problems[0], "there: a preset is a JSON object of uniform name -> value, but this file holds a number");
}

TEST(PresetPath, NextToTheFragmentShader) {
  EXPECT_EQ(presetPathFor("phong.frag"), fs::path("phong.frag.preset.json"));
  EXPECT_EQ(presetPathFor("shaders/lightprobe.frag"), fs::path("shaders/lightprobe.frag.preset.json"));
  EXPECT_EQ(presetPathFor("/abs/dir/x.glsl"), fs::path("/abs/dir/x.glsl.preset.json"));
}

TEST(SetArgument, ParsesNamesAndValues) {
  auto r = parseSetArgument("shininess=64");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->first, "shininess");
  EXPECT_EQ(r->second, std::vector<double>{64});

  r = parseSetArgument("materialDiffuse=0.2,0.4,1");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->second, (std::vector<double>{0.2, 0.4, 1}));

  r = parseSetArgument(" lights[1] = 0, -1.5e1 , +2 ");
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->first, "lights[1]");
  EXPECT_EQ(r->second, (std::vector<double>{0, -15, 2}));

  r = parseSetArgument("flag=true");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->second, std::vector<double>{1});
  r = parseSetArgument("mask=FALSE,True,0,1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->second, (std::vector<double>{0, 1, 0, 1}));
}

TEST(SetArgument, ClearErrors) {
  EXPECT_EQ(parseSetArgument("shininess").error(),
            "--set shininess: expected name=value[,value...], e.g. --set shininess=64 or --set materialDiffuse=0.2,0.4,1");
  EXPECT_EQ(parseSetArgument("=1").error(), "--set =1: the uniform name before '=' is missing");
  EXPECT_EQ(parseSetArgument("shininess=").error(), "--set shininess=: no value after '='");
  EXPECT_EQ(parseSetArgument("a=1,,2").error(), "--set a=1,,2: value 2 is empty");
  EXPECT_EQ(parseSetArgument("a=1,").error(), "--set a=1,: value 2 is empty");
  EXPECT_EQ(parseSetArgument("shininess=abc").error(), "--set shininess=abc: 'abc' is not a number or true/false");
  EXPECT_EQ(parseSetArgument("a=nan").error(), "--set a=nan: 'nan' is not a number or true/false");
  EXPECT_NE(parseSetArgument("9lives=1").error().find("is not a uniform name"), std::string::npos);
  EXPECT_NE(parseSetArgument("a[x]=1").error().find("is not a uniform name"), std::string::npos);
  EXPECT_NE(parseSetArgument("a b=1").error().find("is not a uniform name"), std::string::npos);
}

TEST(SetArgument, FeedsTheTable) {
  UniformTable t;
  t.update({U("materialDiffuse", GL_FLOAT_VEC3)}, {});
  auto r = parseSetArgument("materialDiffuse=0.2,0.4");
  ASSERT_TRUE(r);
  auto s = t.set(r->first, r->second);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error(), "materialDiffuse takes 3 values, got 2");
}

}  // namespace
