#include "uniforms/name_suggestion.h"

#include <algorithm>
#include <cctype>

namespace ps::live {

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closestName(std::string_view name, const std::vector<std::string_view>& candidates) {
  const std::string_view* best = nullptr;
  std::size_t bestDistance = 0;
  for (const auto& candidate : candidates) {
    const std::size_t d = editDistance(name, candidate);
    if (!best || d < bestDistance) {
      best = &candidate;
      bestDistance = d;
    }
  }
  if (best && bestDistance <= std::max<std::size_t>(2, name.size() / 4)) return std::string(*best);
  return std::nullopt;
}

}  // namespace ps::live
