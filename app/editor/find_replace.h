#pragma once
// Finding text in a document, line by line (a query holds no newline), from
// a place forwards or backwards, wrapping round at either end.
#include <optional>
#include <string_view>
#include <vector>

#include "editor/document.h"

namespace ps::editor {

struct FindOptions {
  bool caseSensitive = false;
  bool wholeWord = false;  // no word character just before or after the match
};

// The first match starting at or after `from` (forwards), or the last one
// ending at or before it (backwards); wraps. None for an empty query.
std::optional<Range> findNext(const Document& doc, std::string_view query, Pos from, const FindOptions& options);
std::optional<Range> findPrevious(const Document& doc, std::string_view query, Pos from, const FindOptions& options);
// Every match, in order, none overlapping.
std::vector<Range> findAll(const Document& doc, std::string_view query, const FindOptions& options);
// The range holds exactly a match (Replace replaces the selection only then).
bool isMatch(const Document& doc, Range r, std::string_view query, const FindOptions& options);

}  // namespace ps::editor
