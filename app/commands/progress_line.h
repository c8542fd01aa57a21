#pragma once
// The terminal's view of a running sequence: "frame 37/120  12.3 fps  6.7 s left".
// On a terminal the line is redrawn in place; into a file or a pipe it is
// written at most once a second, so a CI log gets a readable trail.
#include <chrono>
#include <ostream>
#include <string>

#include "export/sequence_export.h"

namespace ps::commands {

std::string progressText(const exporting::SequenceProgress& progress);

class ProgressLine {
 public:
  ProgressLine(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}
  void update(const exporting::SequenceProgress& progress);
  // The last line, with a newline; `what` ends it ("done", "cancelled").
  void finish(const exporting::SequenceProgress& progress, const std::string& what);

 private:
  std::ostream& out_;
  bool terminal_;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace ps::commands
