#pragma once
// `render --frames N`: a numbered sequence, or raw RGBA frames on stdout
// (--out -), with a progress line on stderr.
#include "cli/options.h"
#include "commands/render_job.h"
#include "export/export_entry.h"

namespace ps::commands {

// The job's scene from its time on, one frame each 1/fps. Returns an exit status.
int runSequence(const cli::RenderOptions& options, const exporting::ExportSource& source, const RenderJob& job);

}  // namespace ps::commands
