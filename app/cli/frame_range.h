#pragma once
// `--frame-range A-B`: frames A to B (inclusive, numbered from 0 as the
// file names are) of a `--frames N` sequence, so that N frames can be split
// over many processes or machines that together write one sequence.
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace ps::cli {

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
};

// "A-B" with 0 <= A <= B, or nullopt; *error (when given) says why in words.
std::optional<FrameRange> parseFrameRange(std::string_view text, std::string* error = nullptr);

}  // namespace ps::cli
