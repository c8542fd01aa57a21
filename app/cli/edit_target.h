#pragma once
// Places in text files as people and tools write them: "FILE:LINE:COL", the
// form compilers print and terminals link (our Log prints it too), for
// --edit; and "LINE" or "LINE:COL" for the editor's Go to line.
#include <optional>
#include <string>
#include <string_view>

#include "base/result.h"

namespace ps::cli {

struct TextLocation {
  std::string file;
  int line = 0;    // 1-based; 0: not given
  int column = 0;  // 1-based; 0: not given
};

struct LineColumn {
  int line = 0;
  int column = 0;  // 0: not given
};

// "LINE" or "LINE:COL", numbers from 1, spaces around them ignored;
// nullopt for anything else.
std::optional<LineColumn> parseLineColumn(std::string_view text);

// "FILE", "FILE:LINE" or "FILE:LINE:COL". Only trailing parts that are
// numbers count as a place, so a file name with a colon in it still works
// ("a:b.frag"); a place with no file, or a 0 line or column, is an error.
Result<TextLocation> parseTextLocation(std::string_view text);

}  // namespace ps::cli
