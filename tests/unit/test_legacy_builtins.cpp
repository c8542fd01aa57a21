// Course shaders' fixed-function built-ins (shader/legacy_builtins.h): each
// use is a warning at its file, line and column with the contract's
// replacement; comments, longer identifiers and the built-ins that need no
// state (gl_FragColor, gl_Position) say nothing; an included file's use is
// placed in that file.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "shader/legacy_builtins.h"
#include "shader/shader_source.h"

namespace {

using namespace ps;
using namespace ps::live;

ExpandedSource expand(const std::string& text, const std::map<std::string, std::string>& includes = {}) {
  auto e = expandIncludesInText(text, "course.vert", [&](const std::filesystem::path& p) -> Result<std::string> {
    const auto it = includes.find(p.filename().string());
    if (it == includes.end()) return fail("no such file");
    return it->second;
  });
  EXPECT_TRUE(e) << e.error();
  return e ? *e : ExpandedSource{};
}

TEST(LegacyBuiltins, EachUseIsAWarningAtItsLineAndColumnWithTheReplacement) {
  const auto warnings = legacyBuiltinWarnings(expand(
      "#version 120\n"
      "varying vec3 n;\n"
      "void main() {\n"
      "    n = gl_NormalMatrix * gl_Normal;\n"
      "    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
      "    vec4 c = gl_FrontMaterial.diffuse * gl_LightSource[0].diffuse;\n"
      "}\n"));
  ASSERT_EQ(warnings.size(), 6u);
  EXPECT_EQ(warnings[0].file, "course.vert");
  EXPECT_EQ(warnings[0].line, 4);
  EXPECT_EQ(warnings[0].column, 9);
  EXPECT_EQ(warnings[0].severity, Severity::Warning);
  EXPECT_NE(warnings[0].message.find("gl_NormalMatrix is fixed-function OpenGL state"), std::string::npos);
  EXPECT_NE(warnings[0].message.find("normalMatrix (shaders/README.md)"), std::string::npos) << warnings[0].message;
  EXPECT_EQ(warnings[1].column, 27);
  EXPECT_NE(warnings[1].message.find("the attribute normal (location 1)"), std::string::npos);
  EXPECT_EQ(warnings[2].line, 5);
  EXPECT_NE(warnings[2].message.find("mvp"), std::string::npos);
  EXPECT_NE(warnings[3].message.find("gl_Vertex"), std::string::npos);
  EXPECT_EQ(warnings[4].line, 6);
  EXPECT_NE(warnings[4].message.find("materialDiffuse"), std::string::npos);
  EXPECT_NE(warnings[5].message.find("lightPosition (world space)"), std::string::npos);
}

TEST(LegacyBuiltins, CommentsLongerNamesAndStatelessBuiltinsSayNothing) {
  const auto warnings = legacyBuiltinWarnings(expand(
      "#version 120\n"
      "// gl_ModelViewMatrix in a comment\n"
      "/* and gl_Vertex\n"
      "   over lines gl_Normal */\n"
      "uniform mat4 my_gl_Vertex;\n"
      "void main() { gl_FragColor = vec4(1.0); gl_FragData[0] = vec4(0.0); }\n"));
  EXPECT_TRUE(warnings.empty()) << warnings.front().message;
}

TEST(LegacyBuiltins, OneWarningPerLineAndNameAndIncludedFilesAreNamed) {
  const auto warnings = legacyBuiltinWarnings(expand(
      "#version 120\n"
      "#include \"lighting.glsl\"\n"
      "void main() { gl_Position = gl_ModelViewMatrixInverseTranspose * gl_Vertex + gl_Vertex; }\n",
      {{"lighting.glsl", "vec3 f() {\n  return gl_MultiTexCoord3.xyz;\n}\n"}}));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].file, "lighting.glsl");
  EXPECT_EQ(warnings[0].line, 2);
  EXPECT_NE(warnings[0].message.find("gl_MultiTexCoord3"), std::string::npos);
  EXPECT_EQ(warnings[1].file, "course.vert");
  EXPECT_EQ(warnings[1].line, 3);
  EXPECT_NE(warnings[1].message.find("gl_ModelViewMatrixInverseTranspose"), std::string::npos);
  EXPECT_NE(warnings[2].message.find("gl_Vertex"), std::string::npos);
}

}  // namespace
