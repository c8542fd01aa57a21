#pragma once
// The build's messages on the lines they name. Until the next build replaces
// them, a mark stays on its code: lines added or removed above it move it,
// and a newline typed at the very start of its line takes it down with the
// code.
#include <string>
#include <vector>

#include "editor/document.h"

namespace ps::editor {

enum class Severity { Error, Warning, Note };

struct Marker {
  int line = 0;    // from 0
  int column = 0;  // from 0; -1 when the compiler named none
  Severity severity = Severity::Error;
  std::string message;
  bool operator==(const Marker&) const = default;
};

class LineMarkers {
 public:
  // The marks for a new build. Two messages on one line make one mark with
  // both messages and the worse severity; lines past the text get none.
  void set(std::vector<Marker> markers, int lineCount);
  void onEdit(const Edit& edit);

  const std::vector<Marker>& all() const { return markers_; }
  // The mark on line, or null.
  const Marker* on(int line) const;

 private:
  std::vector<Marker> markers_;  // by line
};

}  // namespace ps::editor
