#include "commands/render_sequence.h"

#include <csignal>
#include <iostream>
#include <unistd.h>

#include "cli/exit_codes.h"
#include "commands/progress_line.h"
#include "export/sequence_export.h"

namespace ps::commands {

int runSequence(const cli::RenderOptions& options, const render::FrameInputs& in,
                const render::UniformHook& userUniforms, exporting::SceneRecord record) {
  const bool transparent = record.transparent;
  exporting::SequenceSettings settings;
  settings.out = options.out;
  settings.frames = options.frames.value_or(1);
  settings.fps = options.fps;
  settings.startTime = in.params.time;
  settings.width = record.width;
  settings.height = record.height;
  settings.samples = record.samples;
  settings.supersample = record.supersample;
  settings.transparent = transparent;
  settings.readback =
      options.readback == cli::ReadbackChoice::Sync ? exporting::Readback::Sync : exporting::Readback::Async;
  settings.write.bitsPerChannel = options.bits;
  settings.write.jpegQuality = options.quality;
  const bool toStdout = options.out == "-";
  // A reader that goes away (ffmpeg quitting) should end the run with a
  // message, not kill it with SIGPIPE halfway through a frame.
  if (toStdout) std::signal(SIGPIPE, SIG_IGN);

  auto sequence = exporting::SequenceExport::start(settings, std::move(record), toStdout ? &std::cout : nullptr);
  if (!sequence) {
    std::cerr << "ProgrammableShading render: " << sequence.error() << "\n";
    return cli::kExitInput;
  }
  auto draw = [&](int index, float time, const render::RenderTarget& target) {
    render::SceneParams params = in.params;
    params.time = time;
    render::FrameInputs frame{in.program, in.mesh, in.camera, params, in.textures};
    frame.frame = index;
    if (transparent) frame.clearColor.a = 0.0f;
    render::drawFrame(frame, target, userUniforms);
  };
  ProgressLine progress(std::cerr, ::isatty(STDERR_FILENO) == 1);
  while ((*sequence)->step(draw)) progress.update((*sequence)->progress());
  const Status finished = (*sequence)->finish();
  progress.finish((*sequence)->progress(), finished ? "done" : "failed");
  if (!finished) {
    std::cerr << "ProgrammableShading render: " << finished.error() << "\n";
    return cli::kExitInput;
  }
  return cli::kExitOk;
}

}  // namespace ps::commands
