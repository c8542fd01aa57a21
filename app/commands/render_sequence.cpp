#include "commands/render_sequence.h"

#include <csignal>
#include <iostream>
#include <unistd.h>

#include "cli/exit_codes.h"
#include "commands/progress_line.h"

namespace ps::commands {

int runSequence(const cli::RenderOptions& options, const exporting::ExportSource& source, const RenderJob& job) {
  exporting::SequenceRequest request;
  request.settings.out = options.out;
  request.settings.frames = options.frames.value_or(1);
  if (options.frameRange) {
    request.settings.first = options.frameRange->first;
    request.settings.last = options.frameRange->last;
  }
  request.settings.fps = options.fps;
  request.settings.readback =
      options.readback == cli::ReadbackChoice::Sync ? exporting::Readback::Sync : exporting::Readback::Async;
  request.scene = job.scene;
  request.output = job.output;
  const bool toStdout = options.out == "-";
  // A reader that goes away (ffmpeg quitting) should end the run with a
  // message, not kill it with SIGPIPE halfway through a frame.
  if (toStdout) std::signal(SIGPIPE, SIG_IGN);

  auto sequence = exporting::SceneSequence::start(source, request, toStdout ? &std::cout : nullptr);
  if (!sequence) {
    std::cerr << "ProgrammableShading render: " << sequence.error() << "\n";
    return cli::kExitInput;
  }
  ProgressLine progress(std::cerr, ::isatty(STDERR_FILENO) == 1);
  while ((*sequence)->step())
    if (!options.quiet) progress.update((*sequence)->progress());
  const auto written = (*sequence)->finish();
  if (!options.quiet || !written) progress.finish((*sequence)->progress(), written ? "done" : "failed");
  if (!written) {
    std::cerr << "ProgrammableShading render: " << written.error() << "\n";
    return cli::kExitInput;
  }
  if (!options.quiet) std::cerr << exporting::writtenLine(*written) << "\n";
  return cli::kExitOk;
}

}  // namespace ps::commands
