// ProgrammableShadingBench: `bench reload` and `bench frames` in a binary
// that links only GL, EGL, GLEW, tinyobjloader, libpng, libjpeg and the C++
// runtime (ImGui is compiled in, for bench frames' IDE figure), so it can be
// carried to a GPU machine that has none of the IDE's other libraries
// (OpenImageIO alone pulls in hundreds, GLFW needs a display).
//
//   ProgrammableShadingBench [reload] [--saves N] [--json FILE] [--poll-ms N] [--size WxH] [--build-thread on|off]
//   ProgrammableShadingBench frames [--json FILE] [--size WxH] [--frames N] [--quick]
//
// The same options and output as `ProgrammableShading bench reload` and
// `bench frames`; without a command it is `reload`. It has no image decoder,
// so the normal map and light probe are plain generated textures
// (plain_texture.h): neither benchmark depends on what the textures hold.
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <variant>
#include <vector>

#include "bench/bench_frames.h"
#include "bench/bench_reload.h"
#include "bench/plain_texture.h"
#include "cli/options.h"
#include "ide_bench/ide_frames.h"

int main(int argc, char** argv) {
  std::vector<const char*> args{"ProgrammableShading", "bench"};
  int first = 1;
  if (argc > 1 && (std::strcmp(argv[1], "frames") == 0 || std::strcmp(argv[1], "reload") == 0)) {
    args.push_back(argv[1]);
    first = 2;
  } else {
    args.push_back("reload");
  }
  for (int i = first; i < argc; ++i) args.push_back(argv[i]);
  const auto parsed = ps::cli::parseCommandLine(int(args.size()), args.data());
  if (!parsed.command) {
    std::cout << parsed.output;
    std::cerr << parsed.error;
    return parsed.exitCode;
  }
  if (const auto* frames = std::get_if<ps::cli::BenchFramesOptions>(&*parsed.command))
    return ps::bench::runBenchFrames(*frames, ps::ide_bench::benchFramesIde());
  const auto* options = std::get_if<ps::cli::BenchReloadOptions>(&*parsed.command);
  if (options == nullptr) return 2;
  return ps::bench::runBenchReload(*options, ps::bench::plainTexture);
}
