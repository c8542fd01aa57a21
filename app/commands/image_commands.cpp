#include "commands/image_commands.h"

#include <iostream>

#include "cli/exit_codes.h"
#include "io/normal_map_gen.h"
#include "io/probe_convert.h"

namespace ps::commands {

int runProbe(const cli::ProbeOptions& options) {
  io::ProbeSettings settings;
  settings.size = options.size;
  settings.exposure = options.exposure;
  if (auto done = io::convertProbeFile(options.in, options.out, settings); !done) {
    std::cerr << "ProgrammableShading probe: " << done.error() << "\n";
    return cli::kExitInput;
  }
  return cli::kExitOk;
}

int runNormalMap(const cli::NormalMapOptions& options) {
  io::NormalMapSettings settings;
  settings.size = options.size;
  if (auto done = io::writeNormalMapFile(options.out, settings); !done) {
    std::cerr << "ProgrammableShading normalmap: " << done.error() << "\n";
    return cli::kExitInput;
  }
  return cli::kExitOk;
}

}  // namespace ps::commands
