// The lines the fragment stage gets so that gl_FragCoord counts from the
// whole image's corner in every tile (shader/tile_origin.h): where they go,
// that the next line keeps its number, and which shaders are left alone.
#include "shader/tile_origin.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using ps::live::ExpandedSource;
using ps::live::withTileOrigin;

ExpandedSource source(std::vector<std::string> strings, int version = 330) {
  ExpandedSource e;
  e.strings = std::move(strings);
  e.glslVersion = version;
  return e;
}

const std::string kAdded =
    "#define gl_FragCoord (gl_FragCoord + vec4(ps_tileOrigin, 0.0, 0.0))\nuniform vec2 ps_tileOrigin;\n";

TEST(TileOrigin, GoesAfterTheVersionAndExtensionLinesAndKeepsTheNextLinesNumber) {
  const std::string head = "#version 330 core\n// a comment\n#extension GL_ARB_foo : enable\n\n";
  const std::string body = "out vec4 c;\nvoid main() { c = gl_FragCoord; }\n";
  const auto out = withTileOrigin(source({head + body}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], head + kAdded + "#line 5 0\n" + body);
  // Before 3.30 a #line names the line before the next one.
  const auto old = withTileOrigin(source({"#version 150\n" + body}, 150));
  EXPECT_EQ(old[0], "#version 150\n" + kAdded + "#line 1 0\n" + body);
  // Without #version at all, first.
  EXPECT_EQ(withTileOrigin(source({body}, 110))[0], kAdded + "#line 0 0\n" + body);
}

TEST(TileOrigin, AnIncludedFileThatReadsItCountsAndOnlyTheRootChanges) {
  const std::vector<std::string> strings = {"#version 330 core\nuniform vec2 resolution;\n\n",
                                            "#line 3 1\nvec2 at() { return gl_FragCoord.xy; }\n"};
  const auto out = withTileOrigin(source(strings));
  EXPECT_EQ(out[0], "#version 330 core\n" + kAdded + "#line 2 0\nuniform vec2 resolution;\n\n");
  EXPECT_EQ(out[1], strings[1]);
}

TEST(TileOrigin, ShadersThatDoNotReadItOrRedeclareItAreLeftAlone) {
  const std::vector<std::string> plain = {"#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"};
  EXPECT_EQ(withTileOrigin(source(plain)), plain);
  const std::vector<std::string> redeclared = {
      "#version 330 core\nlayout(origin_upper_left) in vec4 gl_FragCoord;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n"};
  EXPECT_EQ(withTileOrigin(source(redeclared)), redeclared);
}

TEST(TileOrigin, EsShadersGetAHighPrecisionUniform) {
  ExpandedSource e = source({"#version 300 es\nprecision mediump float;\nout vec4 c;\nvoid main() { c = gl_FragCoord; }\n"}, 300);
  e.glslEs = true;
  EXPECT_NE(withTileOrigin(e)[0].find("uniform highp vec2 ps_tileOrigin;\n#line 2 0\nprecision"), std::string::npos);
}

}  // namespace
