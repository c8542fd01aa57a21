#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "base/result.h"

namespace ps::live {

// How much of a file is looked at to decide whether it is text at all.
inline constexpr std::size_t kTextSniffBytes = 8192;

// Why `bytes` is not text, or "" when it is. The rule: the first
// kTextSniffBytes hold no NUL byte and are well-formed UTF-8 (ASCII is), a
// multi-byte character cut off by that limit being no fault. GLSL 4.20 and
// later define shader source as UTF-8, and every image, archive or object
// file has a NUL or a stray high byte within its first few bytes, so a
// binary file given by mistake is named as such instead of failing to parse
// at 1:1. Returns "it holds NUL bytes" or "it is not UTF-8 (byte N)", N from 1.
std::string whyNotText(std::string_view bytes);

// The whole file as text; the error names the file and says why it failed,
// including a file that fails whyNotText: "<path> is not <kind> (<why>)",
// e.g. "images/normalmap.png is not GLSL text (it holds NUL bytes)".
Result<std::string> readTextFileAs(const std::filesystem::path& path, std::string_view kind);

// readTextFileAs(path, "text"); one name, so it can be passed as a reader.
Result<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace ps::live
