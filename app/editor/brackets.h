#pragma once
// The partner of the bracket at the cursor or just before it: (), [] and {},
// across lines, not counting brackets inside comments.
#include <optional>

#include "editor/document.h"
#include "editor/highlighter.h"

namespace ps::editor {

struct BracketPair {
  Pos at;       // the bracket by the cursor
  Pos partner;  // its match
};

// Looks no further than maxLines lines away, so an unmatched bracket in a
// long file costs a bounded search.
std::optional<BracketPair> matchBracket(const Document& doc, Highlighter& tokens, Pos cursor, int maxLines = 2000);

}  // namespace ps::editor
