#pragma once
// `render --frames N`: a numbered sequence, or raw RGBA frames on stdout
// (--out -), with a progress line on stderr.
#include "cli/options.h"
#include "export/scene_record.h"
#include "render/scene_renderer.h"

namespace ps::commands {

// `in` is the first frame's scene; each frame gets its own time. The
// record gives the size and settings. Returns an exit status.
int runSequence(const cli::RenderOptions& options, const render::FrameInputs& in,
                const render::UniformHook& userUniforms, exporting::SceneRecord record);

}  // namespace ps::commands
