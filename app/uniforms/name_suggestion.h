#pragma once
// "did you mean 'shininess'?" for a name that is not there: the closest
// candidate by edit distance (case-insensitive), if it is close enough to be
// a typo of it.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ps::live {

// Levenshtein distance, comparing letters case-insensitively.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, when it is at most max(2, name.size() / 4)
// edits away; the first of equally near ones.
std::optional<std::string> closestName(std::string_view name, const std::vector<std::string_view>& candidates);

}  // namespace ps::live
