#pragma once
// `ProgrammableShading bench startup`: how long the program takes to start,
// as whole processes, against floors measured in the same run (issue 14):
//   help    ProgrammableShading --help        vs ProgrammableShadingBench --help
//           (the same parser in a binary without the IDE's libraries)
//   render  render --size 64x64 --samples 0   vs ps_startup_floor (raw EGL,
//           --out x.png                          compile, one draw of the same
//                                                plane, readback, PNG)
//   window  the window's first full scene frame vs ps_window_floor
//           (--samples 0 --window-size 640x480;  (a 640x480 GLFW window, the
//           --frame-log says when)               same draw, one buffer swap);
//                                                only where DISPLAY is set
// --program times another build's ProgrammableShading against the same
// floors (a before-and-after in ratios).
// Each run starts every pair's two commands back to back, in alternating
// order, so that the machine's drift falls on both. It prints per command the
// median wall and CPU time, per pair the ratio of the medians and the median
// of the per-run ratios, against the targets (2x, 1.3x, 1.3x), and
// the same as JSON (also to --json FILE).
//
// Exit status: 0 when everything was measured (a missed target is reported,
// not fatal); 1 when a command failed; 2 when a binary or shader is missing.
#include "cli/options.h"

namespace ps::bench {

int runBenchStartup(const cli::BenchStartupOptions& options);

}  // namespace ps::bench
