#include "cli/frame_range.h"

#include <charconv>

namespace ps::cli {

namespace {

std::optional<int> wholeNumber(std::string_view s) {
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<FrameRange> parseFrameRange(std::string_view text, std::string* error) {
  const auto say = [&](std::string why) -> std::optional<FrameRange> {
    if (error != nullptr) *error = std::move(why);
    return std::nullopt;
  };
  const std::string quoted = "'" + std::string(text) + "'";
  const auto dash = text.find('-');
  if (dash == std::string_view::npos)
    return say("expected FIRST-LAST, two frame numbers from 0 (as the file names count), got " + quoted);
  const auto first = wholeNumber(text.substr(0, dash)), last = wholeNumber(text.substr(dash + 1));
  if (!first || !last || *first < 0 || *last < 0)
    return say("expected FIRST-LAST, two frame numbers from 0 (as the file names count), got " + quoted);
  if (*first > *last) return say("the first frame comes after the last in " + quoted);
  return FrameRange{*first, *last};
}

}  // namespace ps::cli
