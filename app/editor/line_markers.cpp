#include "editor/line_markers.h"

#include <algorithm>

namespace ps::editor {

void LineMarkers::set(std::vector<Marker> markers, int lineCount) {
  std::stable_sort(markers.begin(), markers.end(), [](const Marker& a, const Marker& b) { return a.line < b.line; });
  markers_.clear();
  for (Marker& m : markers) {
    if (m.line < 0 || m.line >= lineCount) continue;
    if (!markers_.empty() && markers_.back().line == m.line) {
      Marker& kept = markers_.back();
      kept.message += "\n" + m.message;
      kept.severity = std::min(kept.severity, m.severity);  // Error < Warning < Note
      continue;
    }
    markers_.push_back(std::move(m));
  }
}

void LineMarkers::onEdit(const Edit& edit) {
  const int removed = newlines(edit.removed), added = newlines(edit.inserted);
  const int first = edit.at.line, last = first + removed;
  // Text put in front of all of a line's code pushes the mark down with it.
  const bool pushesDown = edit.at.column == 0 && removed == 0 && added > 0;
  for (Marker& m : markers_) {
    if (m.line > last || (m.line == first && pushesDown)) m.line += added - removed;
    else if (m.line > first) m.line = first;  // its line was joined to the edit's first
  }
}

const Marker* LineMarkers::on(int line) const {
  const auto it = std::lower_bound(markers_.begin(), markers_.end(), line,
                                   [](const Marker& m, int l) { return m.line < l; });
  return it != markers_.end() && it->line == line ? &*it : nullptr;
}

}  // namespace ps::editor
