// ProgrammableShadingBench: `bench reload` in a binary that links only GL,
// EGL, GLEW and the C++ runtime, so it can be carried to a GPU machine that
// has none of the IDE's other libraries (OpenImageIO alone pulls in hundreds).
//
//   ProgrammableShadingBench [--saves N] [--json FILE] [--poll-ms N] [--size WxH]
//
// The same options and output as `ProgrammableShading bench reload`. It has
// no image decoder, so the normal map and light probe are plain generated
// textures: reload timings do not depend on what the textures hold.
#include <cstdlib>
#include <iostream>
#include <variant>
#include <vector>

#include "bench/bench_reload.h"
#include "cli/options.h"

namespace {

ps::Result<ps::Image> plainTexture(const std::filesystem::path&) {
  ps::Image image(4, 4, 4);
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = 0.5f;  // a flat tangent-space normal, (0, 0, 1)
    image.pixels[i + 1] = 0.5f;
    image.pixels[i + 2] = 1.0f;
    image.pixels[i + 3] = 1.0f;
  }
  return image;
}

}  // namespace

int main(int argc, char** argv) {
  // As in the program: Mesa's shader cache would hide compile work.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
  std::vector<const char*> args{"ProgrammableShading", "bench", "reload"};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  const auto parsed = ps::cli::parseCommandLine(int(args.size()), args.data());
  if (!parsed.command) {
    std::cout << parsed.output;
    std::cerr << parsed.error;
    return parsed.exitCode;
  }
  const auto* options = std::get_if<ps::cli::BenchReloadOptions>(&*parsed.command);
  if (options == nullptr) return 2;
  return ps::bench::runBenchReload(*options, plainTexture);
}
