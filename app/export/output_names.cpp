#include "export/output_names.h"

#include <cstdio>
#include <system_error>

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

// "shot.png" -> "shot_%04d.png", keeping any directory: what the user most
// likely meant by a sequence name without a frame number.
std::string suggestedPattern(const std::string& pattern) {
  const fs::path p(pattern);
  return (p.parent_path() / (p.stem().string() + "_%04d" + p.extension().string())).string();
}

}  // namespace

Result<FramePattern> FramePattern::parse(const std::string& pattern) {
  FramePattern out;
  out.text_ = pattern;
  bool haveNumber = false;
  std::string* literal = &out.before_;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      *literal += pattern[i];
      continue;
    }
    const std::size_t start = i;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      *literal += '%';
      ++i;
      continue;
    }
    // %d, or %0Nd with one digit N from 1 to 9.
    int width = -1;
    if (i + 1 < pattern.size() && pattern[i + 1] == 'd') {
      width = 0;
      i += 1;
    } else if (i + 3 < pattern.size() && pattern[i + 1] == '0' && pattern[i + 2] >= '1' && pattern[i + 2] <= '9' &&
               pattern[i + 3] == 'd') {
      width = pattern[i + 2] - '0';
      i += 3;
    }
    if (width < 0) {
      // Show the conversion as far as it goes: up to its letter, if any.
      std::size_t end = start + 1;
      while (end < pattern.size() && (pattern[end] >= '0' && pattern[end] <= '9')) ++end;
      if (end < pattern.size()) ++end;
      const std::string what = pattern.substr(start, end - start);
      if (what == "%") {
        return fail(pattern + " ends in a lone %: use %d or %04d for the frame number, %% for a % sign");
      }
      return fail(what + " in " + pattern +
                  " is not a frame number: use %d or %04d (padding of 1 to 9 digits), and %% for a % sign");
    }
    if (haveNumber) {
      return fail(pattern + " has more than one frame number: keep one %d or %04d, and write %% for a % sign");
    }
    haveNumber = true;
    out.width_ = width;
    literal = &out.after_;
  }
  if (!haveNumber) {
    return fail(pattern + " has no frame number: use %d or %04d, e.g. " + suggestedPattern(pattern));
  }
  return out;
}

fs::path FramePattern::format(int frame) const {
  // The same digits printf gives for %0Nd, negative numbers included.
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*d", width_, frame);
  return fs::path(before_ + digits + after_);
}

bool looksLikePattern(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') continue;
    if (i + 1 < text.size() && text[i + 1] == '%') {
      ++i;
      continue;
    }
    return true;
  }
  return false;
}

fs::path nextFreeName(const fs::path& wanted) {
  // symlink_status, so that a dangling link counts as taken: writing
  // through it would land somewhere else.
  auto taken = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(fs::symlink_status(p, ec));
  };
  if (!taken(wanted)) return wanted;
  const std::string stem = wanted.stem().string();
  const std::string ext = wanted.extension().string();
  for (int n = 1;; ++n) {
    char number[16];
    std::snprintf(number, sizeof number, "_%04d", n);
    fs::path candidate = wanted.parent_path() / (stem + number + ext);
    if (!taken(candidate)) return candidate;
  }
}

}  // namespace ps::exporting
