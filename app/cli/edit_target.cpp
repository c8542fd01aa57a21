#include "cli/edit_target.h"

#include <charconv>

namespace ps::cli {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// A whole decimal number from 0 up; nullopt for anything else.
std::optional<int> number(std::string_view s) {
  if (s.empty() || s.size() > 9) return std::nullopt;
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

// Splits "head:N" into head and N when the part after the last colon is a number.
std::optional<int> takeTrailingNumber(std::string_view& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const auto n = number(text.substr(colon + 1));
  if (!n) return std::nullopt;
  text = text.substr(0, colon);
  return n;
}

}  // namespace

std::optional<LineColumn> parseLineColumn(std::string_view text) {
  text = trim(text);
  const auto colon = text.find(':');
  const auto line = number(trim(text.substr(0, colon)));
  if (!line || *line < 1) return std::nullopt;
  if (colon == std::string_view::npos) return LineColumn{*line, 0};
  const auto column = number(trim(text.substr(colon + 1)));
  if (!column || *column < 1) return std::nullopt;
  return LineColumn{*line, *column};
}

Result<TextLocation> parseTextLocation(std::string_view text) {
  const std::string whole(text);
  std::string_view rest = text;
  std::optional<int> line, column;
  if (auto last = takeTrailingNumber(rest)) {
    line = last;
    if (auto before = takeTrailingNumber(rest)) {
      line = before;
      column = last;
    }
  }
  if (rest.empty()) return fail("--edit " + whole + ": no file named before the line number");
  if ((line && *line < 1) || (column && *column < 1)) return fail("--edit " + whole + ": lines and columns count from 1");
  return TextLocation{std::string(rest), line.value_or(0), column.value_or(0)};
}

}  // namespace ps::cli
