// ProgrammableShading: parses the command line and hands it to a command.
#include <cstdlib>
#include <iostream>
#include <type_traits>
#include <variant>

#include "cli/options.h"
#include "bench/bench_frames.h"
#include "bench/bench_reload.h"
#include "bench/bench_startup.h"
#include "commands/image_commands.h"
#include "commands/render_command.h"
#include "ide_bench/ide_frames.h"
#include "io/image_io.h"
#include "shader/shader_cache.h"
#include "window/window_command.h"

int main(int argc, char** argv) {
  const auto parsed = ps::cli::parseCommandLine(argc, argv);
  if (!parsed.command) {
    std::cout << parsed.output;
    std::cerr << parsed.error;
    return parsed.exitCode;
  }
  return std::visit(
      [](const auto& options) {
        using T = std::decay_t<decltype(options)>;
        // The two that build the user's shaders keep the driver's logs, so
        // that Mesa's shader cache can be on (shader/shader_cache.h).
        if constexpr (std::is_same_v<T, ps::cli::RenderOptions>)
          return ps::commands::runRender(options, ps::live::setUpShaderCache());
        if constexpr (std::is_same_v<T, ps::cli::ProbeOptions>) return ps::commands::runProbe(options);
        if constexpr (std::is_same_v<T, ps::cli::NormalMapOptions>) return ps::commands::runNormalMap(options);
        if constexpr (std::is_same_v<T, ps::cli::BenchReloadOptions>)
          return ps::bench::runBenchReload(options, ps::io::loadImage);
        if constexpr (std::is_same_v<T, ps::cli::BenchStartupOptions>) return ps::bench::runBenchStartup(options);
        if constexpr (std::is_same_v<T, ps::cli::BenchFramesOptions>) return ps::bench::runBenchFrames(options, ps::ide_bench::benchFramesIde());
        if constexpr (std::is_same_v<T, ps::cli::WindowOptions>)
          return ps::window::runWindow(options, ps::live::setUpShaderCache());
      },
      *parsed.command);
}
