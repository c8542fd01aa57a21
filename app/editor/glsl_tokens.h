#pragma once
// GLSL lexing for highlighting, one line at a time. What a line leaves open
// (a block comment, a preprocessor line continued with '\') is the state the
// next line starts in, so a line can be lexed again alone once the line
// above it is known.
#include <cstdint>
#include <string_view>
#include <vector>

namespace ps::editor {

enum class TokenKind : std::uint8_t {
  Plain,         // names of the user's, operators, whitespace
  Keyword,       // if, uniform, layout, ...
  Type,          // vec3, mat4, sampler2D, ...
  Function,      // built-in functions: texture, mix, ...
  Variable,      // built-in variables: gl_*
  Number,
  Comment,
  Preprocessor,  // the whole line from '#'
  Punctuation,   // brackets and separators
};

// Bytes [begin, end) of the line.
struct Token {
  int begin = 0;
  int end = 0;
  TokenKind kind = TokenKind::Plain;
  bool operator==(const Token&) const = default;
};

enum class LexState : std::uint8_t { Code, BlockComment, Preprocessor };

struct LineTokens {
  std::vector<Token> tokens;
  LexState end = LexState::Code;
};

LineTokens tokenizeLine(std::string_view line, LexState start);

// The kind of a whole word: Keyword, Type, Function, Variable or Plain.
TokenKind wordKind(std::string_view word);
// The word lists are sorted (wordKind searches them by halves).
bool glslWordListsAreSorted();

}  // namespace ps::editor
