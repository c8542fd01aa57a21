#pragma once
// File names for exports: numbered frames of a sequence from a printf-style
// pattern, and the next free name for a still, so that nothing existing is
// overwritten unless the user asks.
#include <filesystem>
#include <string>

#include "base/result.h"

namespace ps::exporting {

class FramePattern {
 public:
  // The pattern holds exactly one frame number: %d or %0Nd (N 1..9); %%
  // stands for a literal %. Anything else after a % is an error, in words:
  //   "frame_%04d.png" -> frame_0000.png, frame_0001.png, ...
  static Result<FramePattern> parse(const std::string& pattern);
  std::filesystem::path format(int frame) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::string before_, after_;  // with %% already turned into %
  int width_ = 0;               // 0: no padding
};

// True when the text holds a % conversion at all (a sequence pattern),
// valid or not, so that parse() can say what is wrong with it; a text whose
// only % signs are %% pairs is a plain name.
bool looksLikePattern(const std::string& text);

// `wanted` when nothing is there yet; else the first of stem_0001.ext,
// stem_0002.ext, ... that does not exist. A name can still be taken between
// this check and the write: writers use io::WriteOptions::overwrite = false
// and ask again when the write says it exists.
std::filesystem::path nextFreeName(const std::filesystem::path& wanted);

}  // namespace ps::exporting
