#pragma once
// The uniform declarations in GLSL text, found well enough for annotations:
// comments are taken out (a `//` comment kept aside for its @annotations),
// preprocessor lines skipped, and every `uniform` statement's names, type
// and array size listed with the line they are on. Not a GLSL parser: it
// needs only what a declaration looks like. Part of the annotation scanner
// (uniform_annotations.h); no GL.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ps::live::glsl {

// One line of a scanned unit, with where it came from.
struct LineRef {
  std::string file;
  int line = 0;
  std::string_view text;
};

// A line with its comments taken out: `code` is what the compiler sees
// (comments become spaces, preprocessor lines become empty), `comment` the
// text after `//`, which starts at 1-based column `commentColumn`.
struct CleanLine {
  std::string code;
  std::string comment;
  int commentColumn = 0;
};

struct Token {
  std::string_view text;
  std::size_t line = 0;  // index into the unit's lines
};

// One uniform a statement declares; `uniform float a, b;` declares two.
struct Declaration {
  std::string name;
  std::string type;
  int arraySize = 1;
  std::size_t line = 0;
};

bool isIdentStart(char c);
bool isIdentChar(char c);
std::string_view trim(std::string_view s);

// The text as lines, numbered from 1, each named after `file`.
std::vector<LineRef> splitLines(const std::string& file, std::string_view text);

// The lines without comments; a /* */ comment may run across lines.
std::vector<CleanLine> stripComments(const std::vector<LineRef>& lines);

// The code's tokens: identifiers, numbers and single punctuation marks.
std::vector<Token> tokenize(const std::vector<CleanLine>& lines);

// Every uniform the tokens declare (an interface block declares none here).
std::vector<Declaration> findDeclarations(const std::vector<Token>& tokens);

}  // namespace ps::live::glsl
