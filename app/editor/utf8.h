#pragma once
// The few UTF-8 facts the editor needs: a line is bytes, a column is a code
// point, and a word is letters, digits, '_' and anything outside ASCII.
#include <cstddef>
#include <string>
#include <string_view>

namespace ps::editor {

// Code points in text.
int codePoints(std::string_view text);
// The byte where column starts (text.size() past the end).
std::size_t byteOf(std::string_view text, int column);
// The column of the code point that holds byte.
int columnOf(std::string_view text, std::size_t byte);
// The UTF-8 bytes of one code point.
std::string encode(char32_t c);
// The code point's first byte belongs to a word.
bool isWordByte(char c);
// The first byte of the code point at column, or '\0' past the end.
char byteAtColumn(std::string_view text, int column);

}  // namespace ps::editor
