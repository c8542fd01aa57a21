#pragma once
// The difference between two lists of lines, as runs of equal, removed and
// added lines: Myers' O(ND) algorithm ("An O(ND) Difference Algorithm and
// Its Variations", 1986), the greedy forward search for the furthest
// reaching path on each diagonal, then a walk back along the stored
// frontiers. Lines the two ends share are taken off first.
#include <string>
#include <string_view>
#include <vector>

namespace ps::editor {

struct DiffRun {
  enum class Kind { Equal, Removed, Added };
  Kind kind = Kind::Equal;
  int oldStart = 0;  // first line in the old list (Removed, Equal)
  int newStart = 0;  // first line in the new list (Added, Equal)
  int count = 0;
  bool operator==(const DiffRun&) const = default;
};

// Within a run of changes, removed lines come before added ones. Past
// maxEdits differing lines the search stops, and the part it had not
// matched is reported as removed and then added (correct, if not minimal).
std::vector<DiffRun> diffLines(const std::vector<std::string_view>& before, const std::vector<std::string_view>& after,
                               int maxEdits = 4000);

// The text's lines, without their newlines ("" has one empty line).
std::vector<std::string_view> splitLines(std::string_view text);

}  // namespace ps::editor
