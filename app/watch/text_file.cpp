#include "watch/text_file.h"

#include "watch/stream_read.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ps::live {

namespace {

// The length of the UTF-8 sequence that starts at `at`, 1..4, when the bytes
// that are there are well formed (no overlong form, no surrogate, nothing
// past U+10FFFF), even if the text ends before the sequence does; 0 when
// they are not.
std::size_t utf8SequenceLength(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // UTF-16 surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // past U+10FFFF
  } else {
    return 0;  // a continuation byte, an overlong lead (C0, C1) or F5..FF
  }
  for (std::size_t i = 1; i < length; ++i) {
    if (at + i >= text.size()) break;
    const unsigned char c = byte(at + i);
    if (i == 1 ? (c < low || c > high) : (c < 0x80 || c > 0xBF)) return 0;
  }
  return length;
}

}  // namespace

std::string whyNotText(std::string_view bytes) {
  const std::string_view head = bytes.substr(0, std::min(bytes.size(), kTextSniffBytes));
  if (head.find('\0') != std::string_view::npos) return "it holds NUL bytes";
  for (std::size_t at = 0; at < head.size();) {
    const std::size_t length = utf8SequenceLength(head, at);
    const bool cutOff = at + length > head.size();
    // A character cut by the limit may well continue in the file.
    if (cutOff && head.size() < bytes.size()) break;
    if (length == 0 || cutOff) return "it is not UTF-8 (byte " + std::to_string(at + 1) + ")";
    at += length;
  }
  return {};
}

Result<std::string> readTextFileAs(const std::filesystem::path& path, std::string_view kind) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return fail("cannot read " + path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return fail("cannot read " + path.string() + ": it is a directory");
  // A FIFO with no writer would block this thread (the window's) for ever;
  // the command line copies pipes it is given (stream_read.h) before this.
  if (isStream(path))
    return fail("cannot read " + path.string() + ": it is a pipe or a device, not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail("cannot read " + path.string() + ": read error");
  std::string contents = std::move(text).str();
  if (const std::string why = whyNotText(contents); !why.empty())
    return fail(path.string() + " is not " + std::string(kind) + " (" + why + ")");
  return contents;
}

Result<std::string> readTextFile(const std::filesystem::path& path) { return readTextFileAs(path, "text"); }

}  // namespace ps::live
