// The loop guard's rewriting (shader/loop_guard.h), as text: where guards
// go, what is left alone, and that the user's line numbers survive. The GL
// tests (tests/gl/test_loop_guard.cpp) compile and run the result.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "shader/loop_guard.h"
#include "shader/shader_source.h"

namespace {

using namespace ps::live;

ExpandedSource expand(const std::string& text) {
  auto e = expandIncludesInText(text, "a.frag", [](const std::filesystem::path& p) -> ps::Result<std::string> {
    if (p == "common.glsl") return std::string("float f(int n) { float s = 0.0; for (int i = 0; i < n; ++i) s += 1.0; return s; }\n");
    return ps::fail("no such file");
  });
  EXPECT_TRUE(e) << e.error();
  return e ? *e : ExpandedSource{};
}

std::string joined(const GuardedSource& g) {
  std::string out;
  for (const auto& s : g.strings) out += s;
  return out;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

LoopGuardOptions options(int max = 100) {
  LoopGuardOptions o;
  o.maxIterations = max;
  o.report = true;
  return o;
}

TEST(LoopGuard, EachKindOfLoopGetsOneGuard) {
  const auto g = guardLoops(expand("#version 330 core\n"
                                   "out vec4 c;\n"
                                   "void main() {\n"
                                   "  float s = 0.0;\n"
                                   "  for (int i = 0; i < 4; ++i) { s += 1.0; }\n"
                                   "  while (s > 0.0) s -= 1.0;\n"
                                   "  do { s += 2.0; } while (s < 8.0);\n"
                                   "  for (;;) for (;;) break;\n"
                                   "  for (int k = 0; k < 2; ++k) if (s > 1.0) s -= 1.0; else s += 1.0;\n"
                                   "  while (s > 9.0) if (s > 10.0) s -= 2.0; else s -= 1.0;\n"
                                   "  for (;;) if (s > 3.0) s -= 1.0; else if (s < 1.0) s += 1.0; else while (s < 2.0) "
                                   "if (s < 1.5) s += 0.5; else s += 0.25;\n"
                                   "  do if (s > 1.0) s -= 1.0; else s += 1.0; while (s > 5.0);\n"
                                   "  c = vec4(s);\n"
                                   "}\n"),
                            options());
  ASSERT_TRUE(g.guarded) << g.why;
  const std::string text = joined(g);
  EXPECT_EQ(count(text, "if (++psLoopGuard_ > 100)"), 10) << text;
  ASSERT_EQ(g.loops.size(), 10u);
  const int lines[] = {5, 6, 7, 8, 8, 9, 10, 11, 11, 12};
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(g.loops[i].file, "a.frag");
    EXPECT_EQ(g.loops[i].line, lines[i]) << "loop " << i;
  }
  // The single statements got braces around them and their guard.
  EXPECT_NE(text.find("while (s > 0.0) { if (++psLoopGuard_ > 100) { psLoopGuardHit_(1); break; } s -= 1.0;}"),
            std::string::npos)
      << text;
  // The do's own while is not a loop of its own.
  EXPECT_NE(text.find("} while (s < 8.0);"), std::string::npos) << text;
  EXPECT_NE(text.find("psLoopGuardHit_(4); break; } break;}}"), std::string::npos) << text;
  // A body that is one if ... else statement: its braces close after the
  // else's statement, or the else would be left outside, without its if.
  EXPECT_NE(text.find("psLoopGuardHit_(5); break; } if (s > 1.0) s -= 1.0; else s += 1.0;}\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("psLoopGuardHit_(6); break; } if (s > 10.0) s -= 2.0; else s -= 1.0;}\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("for (;;) { if (++psLoopGuard_ > 100) { psLoopGuardHit_(7); break; } if (s > 3.0) s -= 1.0; "
                      "else if (s < 1.0) s += 1.0; else while (s < 2.0) { if (++psLoopGuard_ > 100) { "
                      "psLoopGuardHit_(8); break; } if (s < 1.5) s += 0.5; else s += 0.25;}}\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("do { if (++psLoopGuard_ > 100) { psLoopGuardHit_(9); break; } if (s > 1.0) s -= 1.0; "
                      "else s += 1.0;} while (s > 5.0);\n"),
            std::string::npos)
      << text;
}

TEST(LoopGuard, DeclarationsGoBeforeTheFirstDeclarationWithTheLineRestored) {
  const auto g = guardLoops(expand("#version 330 core\n"
                                   "// a comment\n"
                                   "uniform int n;\n"
                                   "void main() { for (int i = 0; i < n; ++i) {} }\n"),
                            options());
  ASSERT_TRUE(g.guarded) << g.why;
  const std::string text = joined(g);
  // GLSL 3.30: the line after "#line 3 0" is line 3.
  EXPECT_NE(text.find("void psLoopGuardHit_(int id) { atomicAdd(psLoopGuardHits_[id], 1u); }\n#line 3 0\nuniform int n;"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("#version 330 core\n#extension GL_ARB_shader_storage_buffer_object : require\n#line 2 0\n// a comment"),
            std::string::npos)
      << text;
}

TEST(LoopGuard, WordsCommentsAndDirectivesAreNotLoops) {
  const auto g = guardLoops(expand("#version 330 core\n"
                                   "#define for_each(x) x\n"
                                   "uniform float format;\n"
                                   "float whileish(float dowel) { return dowel; }\n"
                                   "// for (;;) {}\n"
                                   "/* while (true) {} */\n"
                                   "out vec4 c;\n"
                                   "void main() { c = vec4(whileish(format)); }\n"),
                            options());
  EXPECT_FALSE(g.guarded);
  EXPECT_EQ(g.why, "no loop to guard");
  EXPECT_TRUE(g.loops.empty());
}

TEST(LoopGuard, IncludedLoopsAreNamedByTheirFile) {
  const auto g = guardLoops(expand("#version 330 core\n"
                                   "#include \"common.glsl\"\n"
                                   "out vec4 c;\n"
                                   "void main() { for (int i = 0; i < 2; ++i) c += vec4(f(i)); }\n"),
                            options());
  ASSERT_TRUE(g.guarded) << g.why;
  ASSERT_EQ(g.loops.size(), 2u);
  EXPECT_EQ(g.loops[0].file, "common.glsl");
  EXPECT_EQ(g.loops[0].line, 1);
  EXPECT_EQ(g.loops[1].file, "a.frag");
  EXPECT_EQ(g.loops[1].line, 4);
}

TEST(LoopGuard, OldAndEsShadersAreLeftAlone) {
  for (const char* version : {"#version 120\n", "#version 300 es\n", ""}) {
    const auto g = guardLoops(expand(std::string(version) + "void main() { for (int i = 0; i < 2; ++i) {} }\n"),
                              options());
    EXPECT_FALSE(g.guarded) << version;
    EXPECT_EQ(g.why, "the loop guard needs desktop GLSL 1.30 or later") << version;
  }
}

TEST(LoopGuard, WithoutReportingNoStorageBufferIsDeclared) {
  LoopGuardOptions o = options();
  o.report = false;
  const auto g = guardLoops(expand("#version 330 core\nvoid main() { while (true) {} }\n"), o);
  ASSERT_TRUE(g.guarded) << g.why;
  const std::string text = joined(g);
  EXPECT_EQ(text.find("buffer"), std::string::npos) << text;
  EXPECT_EQ(text.find("#extension"), std::string::npos) << text;
  EXPECT_NE(text.find("void psLoopGuardHit_(int id) {}"), std::string::npos) << text;
}

TEST(LoopGuard, UnclosedLoopsAreLeftForTheCompilerToReport) {
  const auto g = guardLoops(expand("#version 330 core\nvoid main() { for (int i = 0; i < 2; ++i) { \n"), options());
  EXPECT_FALSE(g.guarded);
}

TEST(LoopGuard, KnowsWhichLinesHoldGuards) {
  const auto g = guardLoops(expand("#version 330 core\nvoid main() {\n  for (;;) { }\n  float x;\n  while (true) x += 1.0;\n}\n"),
                            options());
  ASSERT_TRUE(g.guarded) << g.why;
  EXPECT_TRUE(hasGuardOnLine(g, 3));
  EXPECT_FALSE(hasGuardOnLine(g, 4));
  EXPECT_TRUE(hasGuardOnLine(g, 5));
  EXPECT_FALSE(hasGuardOnLine(g, 2));
}

}  // namespace
