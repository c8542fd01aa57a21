#include "commands/progress_line.h"

#include <cmath>
#include <cstdio>

namespace ps::commands {

std::string progressText(const exporting::SequenceProgress& p) {
  char line[128];
  const double fps = p.framesPerSecond();
  if (p.written == 0) {
    std::snprintf(line, sizeof line, "frame %d/%d", p.written, p.total);
  } else {
    std::snprintf(line, sizeof line, "frame %d/%d  %.1f fps  %.1f s left", p.written, p.total, fps,
                  std::max(0.0, p.remaining().count()));
  }
  return line;
}

void ProgressLine::update(const exporting::SequenceProgress& progress) {
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    // Pad so a shorter line wipes the end of a longer one.
    std::string text = progressText(progress);
    text.resize(std::max<std::size_t>(text.size(), 48), ' ');
    out_ << "\r" << text << std::flush;
  } else if (now - last_ >= std::chrono::seconds(1)) {
    out_ << progressText(progress) << "\n" << std::flush;
    last_ = now;
  }
}

void ProgressLine::finish(const exporting::SequenceProgress& progress, const std::string& what) {
  char tail[96];
  std::snprintf(tail, sizeof tail, "%d/%d frames in %.2f s (%.1f fps), %s", progress.written, progress.total,
                progress.elapsed.count(), progress.framesPerSecond(), what.c_str());
  if (terminal_) out_ << "\r" << std::string(48, ' ') << "\r";
  out_ << tail << "\n" << std::flush;
}

}  // namespace ps::commands
