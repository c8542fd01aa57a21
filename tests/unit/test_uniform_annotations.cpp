// The uniform annotation parser (live/uniform_annotations.h): every
// annotation, combinations, arrays, several uniforms per declaration,
// comments, and malformed input, which is a warning with file and line and
// never a failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "shader/shader_source.h"
#include "watch/text_file.h"
#include "uniforms/uniform_annotations.h"

namespace {

using namespace ps::live;

AnnotationScan scan(const std::string& text, const std::string& file = "test.frag") {
  return scanAnnotations({{file, text}});
}

std::string warningsText(const AnnotationScan& s) {
  std::string out;
  for (const auto& w : s.warnings) out += formatDiagnostic(w) + "\n";
  return out;
}

const UniformAnnotation& only(const AnnotationScan& s, const std::string& name) {
  static const UniformAnnotation none;
  const auto* a = s.find(name);
  EXPECT_NE(a, nullptr) << name << " not found";
  return a ? *a : none;
}

TEST(AnnotationScan, RangeDefaultLog) {
  auto s = scan("#version 330 core\nuniform float shininess; // @range(1, 256) @default(32) @log\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  const auto& a = only(s, "shininess");
  ASSERT_TRUE(a.range);
  EXPECT_DOUBLE_EQ(a.range->first, 1.0);
  EXPECT_DOUBLE_EQ(a.range->second, 256.0);
  EXPECT_EQ(a.defaultValue, std::vector<double>{32.0});
  EXPECT_TRUE(a.log);
  EXPECT_FALSE(a.color);
  EXPECT_EQ(a.file, "test.frag");
  EXPECT_EQ(a.line, 2);
  EXPECT_EQ(a.declaredType, "float");
  EXPECT_EQ(a.arraySize, 1);
  EXPECT_TRUE(a.annotated());
}

TEST(AnnotationScan, ColorWithDefault) {
  auto s = scan("uniform vec3 materialDiffuse; // @color @default(0.1, 0.3, 0.8)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  const auto& a = only(s, "materialDiffuse");
  EXPECT_TRUE(a.color);
  EXPECT_EQ(a.defaultValue, (std::vector<double>{0.1, 0.3, 0.8}));
}

TEST(AnnotationScan, GroupAndLabelTakeText) {
  auto s = scan("uniform float heightAmplitude; // @range(0, 0.2) @group(Height field) @label(Amplitude)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  const auto& a = only(s, "heightAmplitude");
  EXPECT_EQ(a.group, "Height field");
  EXPECT_EQ(a.label, "Amplitude");
  ASSERT_TRUE(a.range);
  EXPECT_DOUBLE_EQ(a.range->second, 0.2);
}

TEST(AnnotationScan, StepHiddenDrag) {
  auto s = scan(
      "uniform float speed; // @step(0.01) @drag\n"
      "uniform int secret;  // @hidden\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  ASSERT_TRUE(only(s, "speed").step);
  EXPECT_DOUBLE_EQ(*only(s, "speed").step, 0.01);
  EXPECT_TRUE(only(s, "speed").drag);
  EXPECT_TRUE(only(s, "secret").hidden);
  EXPECT_EQ(only(s, "secret").declaredType, "int");
}

TEST(AnnotationScan, NumbersInEveryForm) {
  auto s = scan("uniform vec4 v; // @default(-1, +2.5, 1e-3, .5)\nuniform bool b; // @default(true)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(only(s, "v").defaultValue, (std::vector<double>{-1, 2.5, 1e-3, 0.5}));
  EXPECT_EQ(only(s, "b").defaultValue, std::vector<double>{1.0});
}

TEST(AnnotationScan, UnannotatedUniformsAreRecordedWithTheirDeclaration) {
  auto s = scan("#version 330 core\n\nuniform mat4 mvp;\nuniform sampler2D normalMap;\nin vec3 vNormal;\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  ASSERT_EQ(s.byName.size(), 2u);
  EXPECT_EQ(only(s, "mvp").line, 3);
  EXPECT_EQ(only(s, "mvp").declaredType, "mat4");
  EXPECT_FALSE(only(s, "mvp").annotated());
  EXPECT_EQ(only(s, "normalMap").line, 4);
  EXPECT_EQ(s.find("vNormal"), nullptr);
  EXPECT_LT(only(s, "mvp").order, only(s, "normalMap").order);
}

TEST(AnnotationScan, Arrays) {
  auto s = scan(
      "uniform vec3 lights[4]; // @color @default(1, 0, 0)\n"
      "uniform float[3] weights; // @default(0.1, 0.2, 0.3)\n"
      "uniform float sized[N];\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(only(s, "lights").arraySize, 4);
  EXPECT_EQ(only(s, "lights").declaredType, "vec3");
  EXPECT_TRUE(only(s, "lights").color);
  EXPECT_EQ(only(s, "weights").arraySize, 3);
  EXPECT_EQ(only(s, "weights").defaultValue.size(), 3u);
  EXPECT_EQ(only(s, "sized").arraySize, 0);  // not a plain number
}

TEST(AnnotationScan, ArrayDefaultMayGiveEveryElement) {
  auto s = scan("uniform vec2 offsets[2]; // @default(1, 2, 3, 4)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(only(s, "offsets").defaultValue.size(), 4u);
}

TEST(AnnotationScan, SeveralUniformsInOneDeclarationShareTheAnnotations) {
  auto s = scan("uniform float a, b[2], c = 1.0, d; // @range(0, 1)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  for (const char* n : {"a", "b", "c", "d"}) {
    ASSERT_NE(s.find(n), nullptr) << n;
    EXPECT_TRUE(s.find(n)->range) << n;
  }
  EXPECT_EQ(only(s, "b").arraySize, 2);
}

TEST(AnnotationScan, DeclarationSpanningLinesTakesTheCommentOnTheNamesLine) {
  auto s = scan(
      "uniform vec3 tint,   // @color\n"
      "             gain;   // @range(0, 4)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_TRUE(only(s, "tint").color);
  EXPECT_FALSE(only(s, "tint").range);
  EXPECT_TRUE(only(s, "gain").range);
  EXPECT_EQ(only(s, "gain").line, 2);
}

TEST(AnnotationScan, QualifiersAndLayouts) {
  auto s = scan(
      "layout(location = 3) uniform highp float a; // @range(0, 1)\n"
      "uniform lowp vec2 b;\n"
      "void f() { } uniform float c; // @step(2)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_TRUE(only(s, "a").range);
  EXPECT_EQ(only(s, "b").declaredType, "vec2");
  EXPECT_TRUE(only(s, "c").step);
}

TEST(AnnotationScan, UniformBlocksAndNonUniformsAreNotUniforms) {
  auto s = scan(
      "uniform Lights { vec3 position; float power; } lights;\n"
      "in vec3 position;\n"
      "const float k = 1.0;\n"
      "struct S { float x; };\n"
      "uniform S s;\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(s.find("position"), nullptr);
  EXPECT_EQ(s.find("power"), nullptr);
  EXPECT_EQ(s.find("lights"), nullptr);
  EXPECT_EQ(s.find("k"), nullptr);
  ASSERT_NE(s.find("s"), nullptr);
  EXPECT_EQ(only(s, "s").declaredType, "S");
}

TEST(AnnotationScan, BlockCommentsHideDeclarationsAndDoNotCarryAnnotations) {
  auto s = scan(
      "/* uniform float gone; // @range(0, 1)\n"
      "   still a comment */ uniform float after; // @range(0, 2)\n"
      "uniform float inline_ /* @range(5, 6) */; // @step(1)\n"
      "// uniform float commentedOut;\n");
  EXPECT_EQ(s.find("gone"), nullptr);
  EXPECT_EQ(s.find("commentedOut"), nullptr);
  ASSERT_NE(s.find("after"), nullptr);
  EXPECT_DOUBLE_EQ(only(s, "after").range->second, 2.0);
  EXPECT_FALSE(only(s, "inline_").range);  // annotations live in // comments only
  EXPECT_TRUE(only(s, "inline_").step);
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
}

TEST(AnnotationScan, PreprocessorLinesAreSkipped) {
  auto s = scan(
      "#version 330 core\n"
      "#define N 4\n"
      "#include \"common.glsl\"\n"
      "uniform float x; // @range(0, 1)\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(only(s, "x").line, 4);
  EXPECT_EQ(s.byName.size(), 1u);
}

TEST(AnnotationScan, CrlfLineEndings) {
  auto s = scan("uniform float x; // @range(0, 1) @label(X)\r\nuniform float y;\r\n");
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  EXPECT_EQ(only(s, "x").label, "X");
  EXPECT_EQ(only(s, "y").line, 2);
}

// Malformed input: a warning naming file, line and column, the rest still counts.

TEST(AnnotationScan, UnknownAnnotationListsTheKnownOnes) {
  std::string text;
  for (int i = 1; i < 12; ++i) text += "\n";
  text += "uniform float shininess; // @rnage(1, 256) @default(32)\n";
  auto s = scan(text, "phong.frag");
  ASSERT_EQ(s.warnings.size(), 1u) << warningsText(s);
  const auto& w = s.warnings[0];
  EXPECT_EQ(w.severity, Severity::Warning);
  EXPECT_EQ(w.file, "phong.frag");
  EXPECT_EQ(w.line, 12);
  EXPECT_EQ(w.column, 29);
  EXPECT_EQ(w.message,
            "unknown annotation @rnage; known: @range @default @step @log @color @drag @hidden @group @label @texture "
            "@filter @wrap @srgb");
  EXPECT_EQ(formatDiagnostic(w).rfind("phong.frag:12:29: warning: unknown annotation @rnage", 0), 0u);
  EXPECT_FALSE(only(s, "shininess").range);
  EXPECT_EQ(only(s, "shininess").defaultValue, std::vector<double>{32.0});
}

TEST(AnnotationScan, UnclosedParenthesis) {
  auto s = scan("uniform float a; // @label(Size @range(0, 1)\nuniform float b; // @range(0, 1\n");
  ASSERT_EQ(s.warnings.size(), 2u) << warningsText(s);
  EXPECT_EQ(s.warnings[0].line, 1);
  EXPECT_NE(s.warnings[0].message.find("no closing ')'"), std::string::npos) << warningsText(s);
  EXPECT_EQ(s.warnings[1].line, 2);
  EXPECT_NE(s.warnings[1].message.find("@range(0, 1 has no closing ')'"), std::string::npos) << warningsText(s);
  EXPECT_FALSE(only(s, "b").range);
  EXPECT_TRUE(only(s, "a").label.empty());
}

TEST(AnnotationScan, WrongArgumentCounts) {
  auto s = scan(
      "uniform float a; // @range(1)\n"
      "uniform float b; // @range(1, 2, 3)\n"
      "uniform float c; // @step(1, 2)\n"
      "uniform vec3 d;  // @default(1, 2)\n"
      "uniform float e; // @range\n"
      "uniform float f; // @group()\n"
      "uniform float g; // @log(2) @range(1, 10)\n");
  const std::string all = warningsText(s);
  ASSERT_EQ(s.warnings.size(), 7u) << all;
  EXPECT_NE(s.warnings[0].message.find("@range takes 2 numbers (min, max), got 1"), std::string::npos) << all;
  EXPECT_NE(s.warnings[1].message.find("@range takes 2 numbers (min, max), got 3"), std::string::npos) << all;
  EXPECT_NE(s.warnings[2].message.find("@step takes 1 number, got 2"), std::string::npos) << all;
  EXPECT_NE(s.warnings[3].message.find("@default for vec3 d takes 1 or 3 values, got 2"), std::string::npos) << all;
  EXPECT_NE(s.warnings[4].message.find("@range needs values in parentheses"), std::string::npos) << all;
  EXPECT_NE(s.warnings[5].message.find("@group needs a text"), std::string::npos) << all;
  EXPECT_NE(s.warnings[6].message.find("@log takes no arguments"), std::string::npos) << all;
  for (int i = 0; i < 7; ++i) EXPECT_EQ(s.warnings[std::size_t(i)].line, i + 1) << all;
  EXPECT_FALSE(only(s, "a").range);
  EXPECT_TRUE(only(s, "d").defaultValue.empty());
  EXPECT_TRUE(only(s, "g").log);  // the flag still counts
}

TEST(AnnotationScan, NonNumbers) {
  auto s = scan("uniform float a; // @range(zero, 1)\nuniform float b; // @default(1,,2)\n");
  ASSERT_EQ(s.warnings.size(), 2u) << warningsText(s);
  EXPECT_NE(s.warnings[0].message.find("'zero' is not a number"), std::string::npos) << warningsText(s);
  EXPECT_NE(s.warnings[1].message.find("a value is missing"), std::string::npos) << warningsText(s);
  EXPECT_FALSE(only(s, "a").range);
}

// The edges of each numeric annotation: a zero span is no range, the
// smallest positive step is a step.
TEST(AnnotationScan, BoundaryValues) {
  auto s = scan(
      "uniform float a; // @range(1, 1)\n"
      "uniform float b; // @range(0, 1e-30)\n"
      "uniform float c; // @step(1e-30)\n"
      "uniform float d; // @step(-0)\n"
      "uniform float e; // @log @range(1e-30, 1)\n");
  const std::string all = warningsText(s);
  ASSERT_EQ(s.warnings.size(), 2u) << all;
  EXPECT_NE(s.warnings[0].message.find("@range(1, 1): min must be less than max"), std::string::npos) << all;
  EXPECT_NE(s.warnings[1].message.find("@step(-0) must be positive"), std::string::npos) << all;
}

TEST(AnnotationScan, BadValues) {
  auto s = scan(
      "uniform float a; // @range(5, 1)\n"
      "uniform float b; // @step(0)\n"
      "uniform float c; // @log @range(0, 1)\n"
      "uniform float d; // @log\n"
      "uniform float e; // @color\n");
  const std::string all = warningsText(s);
  ASSERT_EQ(s.warnings.size(), 5u) << all;
  EXPECT_NE(s.warnings[0].message.find("min must be less than max"), std::string::npos) << all;
  EXPECT_NE(s.warnings[1].message.find("must be positive"), std::string::npos) << all;
  EXPECT_NE(s.warnings[2].message.find("@log needs a @range with min > 0"), std::string::npos) << all;
  EXPECT_NE(s.warnings[3].message.find("@log needs a @range(min, max)"), std::string::npos) << all;
  EXPECT_NE(s.warnings[4].message.find("@color needs a vec3 or vec4; e is float"), std::string::npos) << all;
  EXPECT_FALSE(only(s, "c").log);
  EXPECT_TRUE(only(s, "c").range);
  EXPECT_FALSE(only(s, "e").color);
}

TEST(AnnotationScan, RepeatedAnnotationLastWins) {
  auto s = scan("uniform float a; // @range(0, 1) @range(0, 2)\n");
  ASSERT_EQ(s.warnings.size(), 1u) << warningsText(s);
  EXPECT_NE(s.warnings[0].message.find("more than once"), std::string::npos);
  EXPECT_DOUBLE_EQ(only(s, "a").range->second, 2.0);
}

TEST(AnnotationScan, AnnotationOnALineWithoutAUniform) {
  auto s = scan(
      "// @range(0, 1)\n"
      "uniform float a;\n"
      "in vec3 n; // @color\n"
      "// TODO ask @alice about this\n");
  ASSERT_EQ(s.warnings.size(), 2u) << warningsText(s);
  EXPECT_EQ(s.warnings[0].line, 1);
  EXPECT_NE(s.warnings[0].message.find("@range belongs on the line that declares a uniform"), std::string::npos);
  EXPECT_EQ(s.warnings[1].line, 3);
  EXPECT_EQ(s.warnings[1].column, 15);
  EXPECT_FALSE(only(s, "a").annotated());
}

TEST(AnnotationScan, NothingFailsOnGarbage) {
  const std::vector<std::string> inputs = {"",        "uniform",       "uniform float",  "uniform ;",
                                           "@@@@",    "uniform x; //@", "uniform float a // @range(0,",
                                           "uniform float a[; // @default(", "/* unterminated",
                                           "uniform float a = (1; // @range(0, 1)"};
  for (const auto& text : inputs) {
    auto s = scan(text);
    (void)s;
  }
  SUCCEED();
}

TEST(AnnotationScan, NothingFailsOnRandomInput) {
  const std::vector<std::string> pieces = {"uniform", " ", "float", "vec3", "a", "b", "[", "]", "4", ";", ",", "=",
                                           "(",       ")", "{",     "}",    "//", "/*", "*/", "\n", "@range", "@default",
                                           "@color",  "@group", "@x", "1", "-", "e", "#", "\r", "layout", "\t"};
  std::mt19937 rng(148);
  for (int round = 0; round < 2000; ++round) {
    std::string text;
    const int n = int(rng() % 40);
    for (int i = 0; i < n; ++i) {
      std::string p = pieces[rng() % pieces.size()];
      text += p;
    }
    auto s = scan(text);
    for (const auto& w : s.warnings) {
      EXPECT_EQ(w.file, "test.frag");
      EXPECT_GE(w.line, 1);
    }
    for (const auto& [name, a] : s.byName) EXPECT_FALSE(name.empty());
  }
}

TEST(AnnotationScan, ScanFilesReadsEachFile) {
  const auto read = [](const std::filesystem::path& p) -> ps::Result<std::string> {
    if (p == "a.frag") return std::string("uniform float k; // @range(0, 1)\n");
    return ps::fail("cannot read " + p.string() + ": no such file");
  };
  auto s = scanFiles({"a.frag", "gone.glsl"}, read);
  EXPECT_TRUE(only(s, "k").range);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].file, "gone.glsl");
  EXPECT_NE(s.warnings[0].message.find("no such file"), std::string::npos);
}

TEST(AnnotationScan, EachFileIsScannedOnItsOwnAndTheFirstDeclarationWins) {
  auto s = scanAnnotations({{"a.vert", "uniform float time;\nuniform float k; // @range(0, 1)\n"},
                            {"b.frag", "/* open comment in another file does not leak\n*/\n"
                                       "uniform float time; // @hidden\nuniform float k; // @range(0, 5)\n"}});
  EXPECT_EQ(only(s, "time").file, "a.vert");
  EXPECT_EQ(only(s, "time").line, 1);
  EXPECT_TRUE(only(s, "time").hidden);  // the first annotated declaration's hints
  EXPECT_DOUBLE_EQ(only(s, "k").range->second, 1.0);
  ASSERT_EQ(s.warnings.size(), 1u) << warningsText(s);
  EXPECT_EQ(s.warnings[0].file, "b.frag");
  EXPECT_EQ(s.warnings[0].line, 4);
  EXPECT_NE(s.warnings[0].message.find("annotated differently in a.vert:2"), std::string::npos) << warningsText(s);
}

TEST(AnnotationScan, ExpandedSourceNamesEachLinesFile) {
  const auto files = [](const std::filesystem::path& p) -> ps::Result<std::string> {
    if (p.filename() == "common.glsl") return std::string("// shared\nuniform float gain; // @rnage(0, 1)\n");
    return ps::fail("no " + p.string());
  };
  auto e = expandIncludesInText(
      "#version 330 core\n#include \"common.glsl\"\nuniform vec3 tint; // @color\nout vec4 c;\n", "dir/main.frag",
      files);
  ASSERT_TRUE(e) << e.error();
  auto s = scanExpandedSource(*e);
  EXPECT_EQ(only(s, "gain").file, "dir/common.glsl");
  EXPECT_EQ(only(s, "gain").line, 2);
  EXPECT_EQ(only(s, "tint").file, "dir/main.frag");
  EXPECT_EQ(only(s, "tint").line, 3);
  EXPECT_TRUE(only(s, "tint").color);
  ASSERT_EQ(s.warnings.size(), 1u) << warningsText(s);
  EXPECT_EQ(s.warnings[0].file, "dir/common.glsl");
  EXPECT_EQ(s.warnings[0].line, 2);
}

// A reload scans the text each stage was built from; an include both
// stages share is in both, and its warnings must not show twice.
TEST(AnnotationScan, MergedStagesSharingAnIncludeWarnOnce) {
  const auto files = [](const std::filesystem::path& p) -> ps::Result<std::string> {
    if (p.filename() == "common.glsl") return std::string("uniform float gain; // @rnage(0, 1)\n");
    return ps::fail("no " + p.string());
  };
  auto vertex = expandIncludesInText("#version 330 core\n#include \"common.glsl\"\nuniform float k; // @step(0)\n",
                                     "s.vert", files);
  auto fragment = expandIncludesInText("#version 330 core\n#include \"common.glsl\"\nuniform float k; // @step(0)\n",
                                       "s.frag", files);
  ASSERT_TRUE(vertex) << vertex.error();
  ASSERT_TRUE(fragment) << fragment.error();
  auto s = scanExpandedSource(*vertex);
  mergeScans(s, scanExpandedSource(*fragment));
  ASSERT_EQ(s.warnings.size(), 3u) << warningsText(s);  // @rnage once, @step(0) in each stage's own file
  EXPECT_EQ(s.warnings[0].file, "common.glsl");
  EXPECT_EQ(s.warnings[1].file, "s.vert");
  EXPECT_EQ(s.warnings[2].file, "s.frag");
  EXPECT_EQ(only(s, "gain").file, "common.glsl");
}

TEST(AnnotationScan, MergeScansOfTwoStages) {
  auto vertex = scan("uniform float heightAmplitude; // @range(0, 0.2)\n", "d.vert");
  auto fragment = scan("uniform vec3 materialDiffuse; // @rnage\n", "p.frag");
  mergeScans(vertex, fragment);
  EXPECT_NE(vertex.find("heightAmplitude"), nullptr);
  EXPECT_NE(vertex.find("materialDiffuse"), nullptr);
  EXPECT_EQ(vertex.warnings.size(), 1u);
  EXPECT_LT(only(vertex, "heightAmplitude").order, only(vertex, "materialDiffuse").order);
}

TEST(AnnotationScan, ShippedShadersScanWithoutWarnings) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(PS_SOURCE_DIR) / "shaders")) {
    const auto ext = entry.path().extension();
    if (ext == ".vert" || ext == ".frag" || ext == ".glsl") files.push_back(entry.path());
  }
  ASSERT_FALSE(files.empty());
  auto s = scanFiles(files, readTextFile);
  EXPECT_TRUE(s.warnings.empty()) << warningsText(s);
  ASSERT_NE(s.find("materialDiffuse"), nullptr);
  EXPECT_EQ(s.find("materialDiffuse")->declaredType, "vec3");
  ASSERT_NE(s.find("heightAmplitude"), nullptr);
}

TEST(AnnotationHelpers, ComponentsOfTypeName) {
  EXPECT_EQ(componentsOfTypeName("float"), 1);
  EXPECT_EQ(componentsOfTypeName("vec3"), 3);
  EXPECT_EQ(componentsOfTypeName("ivec4"), 4);
  EXPECT_EQ(componentsOfTypeName("bvec2"), 2);
  EXPECT_EQ(componentsOfTypeName("mat3"), 9);
  EXPECT_EQ(componentsOfTypeName("mat2x4"), 8);
  EXPECT_EQ(componentsOfTypeName("samplerCube"), 1);
  EXPECT_EQ(componentsOfTypeName("Light"), 0);
  EXPECT_EQ(componentsOfTypeName("vec5"), 0);
}

TEST(AnnotationHelpers, ParseNumber) {
  EXPECT_EQ(parseNumber("1"), 1.0);
  EXPECT_EQ(parseNumber(" -2.5 "), -2.5);
  EXPECT_EQ(parseNumber("+3"), 3.0);
  EXPECT_EQ(parseNumber("1e3"), 1000.0);
  EXPECT_EQ(parseNumber("true"), 1.0);
  EXPECT_EQ(parseNumber("false"), 0.0);
  EXPECT_FALSE(parseNumber(""));
  EXPECT_FALSE(parseNumber("abc"));
  EXPECT_FALSE(parseNumber("1.0f"));
  EXPECT_FALSE(parseNumber("++1"));
  EXPECT_FALSE(parseNumber("inf"));
  EXPECT_FALSE(parseNumber("nan"));
  EXPECT_FALSE(parseNumber("1 2"));
}

}  // namespace
