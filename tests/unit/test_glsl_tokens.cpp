// GLSL highlighting: the kinds of words, numbers, comments and preprocessor
// lines, block comments carried from line to line, and the highlighter
// lexing only what an edit changed (counted in lines, not timed) while
// agreeing with a lexing of the whole text from scratch.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "editor/editor.h"
#include "editor/glsl_tokens.h"

namespace {

using ps::editor::Editor;
using ps::editor::LexState;
using ps::editor::Pos;
using ps::editor::TokenKind;
using ps::editor::tokenizeLine;

// "text:kind" for each token that is not Plain, for short expectations.
std::vector<std::string> shown(std::string_view line, LexState start = LexState::Code) {
  std::vector<std::string> out;
  for (const auto& t : tokenizeLine(line, start).tokens) {
    if (t.kind == TokenKind::Plain) continue;
    out.push_back(std::string(line.substr(std::size_t(t.begin), std::size_t(t.end - t.begin))) + ":" +
                  std::to_string(int(t.kind)));
  }
  return out;
}

std::string k(const char* text, TokenKind kind) { return std::string(text) + ":" + std::to_string(int(kind)); }

TEST(GlslTokens, WordsByKind) {
  EXPECT_TRUE(ps::editor::glslWordListsAreSorted());
  EXPECT_EQ(shown("uniform vec3 lightPos;"),
            (std::vector<std::string>{k("uniform", TokenKind::Keyword), k("vec3", TokenKind::Type),
                                      k(";", TokenKind::Punctuation)}));
  const auto call = shown("x = mix(a, gl_FragCoord.x, 1);");
  ASSERT_EQ(call.size(), 8u);
  EXPECT_EQ(call[0], k("mix", TokenKind::Function));
  EXPECT_EQ(call[3], k("gl_FragCoord", TokenKind::Variable));
  EXPECT_EQ(call[5], k("1", TokenKind::Number));
  EXPECT_EQ(shown("mixer vec30"), std::vector<std::string>{}) << "only whole words";
}

TEST(GlslTokens, Numbers) {
  for (const char* n : {"12", "0x1Fu", "1.5e-3", ".5", "2.0f", "3u", "1.0lf", "4E+2"}) {
    const auto s = shown(n);
    ASSERT_EQ(s.size(), 1u) << n;
    EXPECT_EQ(s[0], k(n, TokenKind::Number));
  }
  EXPECT_TRUE(shown("v2 a1").empty()) << "a name with a digit is no number";
}

TEST(GlslTokens, CommentsAndPreprocessor) {
  EXPECT_EQ(shown("a; // if vec3"), (std::vector<std::string>{k(";", TokenKind::Punctuation), k("// if vec3", TokenKind::Comment)}));
  EXPECT_EQ(shown("#version 330 core // why"),
            (std::vector<std::string>{k("#version 330 core ", TokenKind::Preprocessor), k("// why", TokenKind::Comment)}));
  EXPECT_EQ(shown("  #define X 1 \\").front(), k("  #define X 1 \\", TokenKind::Preprocessor));
  EXPECT_EQ(tokenizeLine("#define X 1 \\", LexState::Code).end, LexState::Preprocessor);
  EXPECT_EQ(shown("  + 2", LexState::Preprocessor).front(), k("  + 2", TokenKind::Preprocessor));

  const auto open = tokenizeLine("int a; /* one", LexState::Code);
  EXPECT_EQ(open.end, LexState::BlockComment);
  EXPECT_EQ(shown("still vec3", LexState::BlockComment), (std::vector<std::string>{k("still vec3", TokenKind::Comment)}));
  EXPECT_EQ(tokenizeLine("end */ float", LexState::BlockComment).end, LexState::Code);
  EXPECT_EQ(shown("end */ float", LexState::BlockComment),
            (std::vector<std::string>{k("end */", TokenKind::Comment), k("float", TokenKind::Type)}));
  EXPECT_EQ(shown("a /* b */ c"), (std::vector<std::string>{k("/* b */", TokenKind::Comment)}));
}

std::string longShader(int lines) {
  std::string text;
  for (int i = 0; i < lines; ++i) text += "    vec3 v" + std::to_string(i) + " = mix(a, b, 0.5); // line\n";
  return text;
}

TEST(GlslHighlighter, AKeystrokeInALongFileLexesAFewLines) {
  Editor e;
  e.setText(longShader(5000));
  auto& h = e.highlighter();
  for (int line = 0; line < e.document().lineCount(); ++line) h.tokens(e.document(), line);
  const long full = h.linesLexed();
  EXPECT_EQ(full, 5001);
  e.setCursor({2500, 4});
  for (char c : std::string("float x;")) {
    e.type(std::string(1, c));
    for (int line = 2480; line < 2530; ++line) h.tokens(e.document(), line);  // what a view shows
    h.tokens(e.document(), 4999);
  }
  e.newline();
  h.tokens(e.document(), 5000);
  EXPECT_LE(h.linesLexed() - full, 9 * 2) << "each key lexes its own line and at most one more";
}

TEST(GlslHighlighter, OpeningACommentLexesOnlyWhatIsAskedFor) {
  Editor e;
  e.setText(longShader(5000));
  auto& h = e.highlighter();
  for (int line = 0; line < 60; ++line) h.tokens(e.document(), line);
  const long before = h.linesLexed();
  e.setCursor({0, 0});
  e.type("/*");
  for (int line = 0; line < 60; ++line) EXPECT_EQ(h.tokens(e.document(), line).end, LexState::BlockComment);
  EXPECT_LE(h.linesLexed() - before, 61);
  EXPECT_EQ(h.tokens(e.document(), 4000).tokens.front().kind, TokenKind::Comment) << "and later lines when asked";
}

// After random edits, the highlighter's tokens are those of a lexing from scratch.
TEST(GlslHighlighter, AgreesWithAFreshLexingAfterEdits) {
  std::mt19937 random(7);
  const std::vector<std::string> pieces = {"/*", "*/", "\n", "x", "// c", "#if 1\\", " ", "\n\n", "}"};
  Editor e;
  e.setText(longShader(40));
  auto& h = e.highlighter();
  for (int round = 0; round < 300; ++round) {
    const int line = int(random() % unsigned(e.document().lineCount()));
    e.setCursor({line, int(random() % 12)});
    if (random() % 4 == 0) e.backspace();
    else e.type(pieces[random() % pieces.size()]);
    const int look = int(random() % unsigned(e.document().lineCount()));
    h.tokens(e.document(), look);
    if (round % 10 != 0) continue;
    LexState state = LexState::Code;
    for (int l = 0; l < e.document().lineCount(); ++l) {
      const auto fresh = tokenizeLine(e.document().line(l), state);
      ASSERT_EQ(h.tokens(e.document(), l).tokens, fresh.tokens) << "round " << round << " line " << l;
      state = fresh.end;
    }
  }
}

}  // namespace
