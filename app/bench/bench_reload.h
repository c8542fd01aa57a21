#pragma once
// `ProgrammableShading bench reload`: how long a save takes to reach the
// screen, through the same path the window uses (FileWatcher -> LiveReloader
// -> ShaderSession -> drawFrame), headless on EGL.
//
// It copies the shipped default.vert and phong.frag into a fresh temporary
// directory and saves the fragment shader `saves` times in each of five ways
// (save_styles.h): the four ways editors save (in place; temp file renamed
// over it; truncate then three writes 2 ms apart; delete then recreate),
// each save with new content, and an undo (in place, back to a text built
// before). The driver's shader cache is on, in the temporary directory, empty
// at the start, with the driver-log memory the window uses. After each save
// it polls the reloader until the program is rebuilt, draws one frame, waits
// for the GPU (glFinish) and marks the frame presented. Per save it records
//   latency      the file's first raw event -> that frame finished
//                (ReloadRecord::latencyMs),
//   compile+link the driver's part (ReloadRecord::compileLinkMs),
//   ours         the first raw event -> a linked program, less compile+link:
//                the watcher's quiet and read, the wake-up, reading and
//                expanding the files; and the same from the save's end,
//   first frame  the frame after the rebuild (llvmpipe compiles there),
// and prints p50/p99 per style as a Markdown table, then each shipped pair's
// compile cold and warm (compile_measure.h), then the same figures as JSON
// on stdout (and in --json FILE).
//
// Exit status: 0 when every style was measured (timeouts, failed builds and
// split saves are reported, not fatal); 1 when no GL context can be made or a
// style never reloaded at all; 2 when the shipped files are missing or the
// temporary copy cannot be written.
//
// The images are decoded by loadImage, which the caller passes in, so this
// layer links no image library: the program passes app/io's loader, and the
// GPU benchmark binary (ide_bench/bench_main.cpp), which must travel to a machine
// without OpenImageIO, passes plain generated textures.
#include "cli/options.h"
#include "live/scene_session.h"

namespace ps::bench {

int runBenchReload(const cli::BenchReloadOptions& options, const live::ImageLoader& loadImage);

}  // namespace ps::bench
