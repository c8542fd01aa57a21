#include "editor/utf8.h"

#include <algorithm>

namespace ps::editor {

namespace {

bool continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

int codePoints(std::string_view text) {
  return int(std::count_if(text.begin(), text.end(), [](char c) { return !continuation(c); }));
}

std::size_t byteOf(std::string_view text, int column) {
  std::size_t byte = 0;
  for (int c = 0; c < column && byte < text.size(); ++c) {
    ++byte;
    while (byte < text.size() && continuation(text[byte])) ++byte;
  }
  return byte;
}

int columnOf(std::string_view text, std::size_t byte) {
  return codePoints(text.substr(0, std::min(byte, text.size())));
}

std::string encode(char32_t c) {
  std::string out;
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
  return out;
}

bool isWordByte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || u == '_' || (u >= '0' && u <= '9') || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z');
}

char byteAtColumn(std::string_view text, int column) {
  const std::size_t byte = byteOf(text, column);
  return byte < text.size() ? text[byte] : '\0';
}

}  // namespace ps::editor
