#include "commands/uniform_overrides.h"

#include "uniforms/preset.h"

namespace ps::commands {

std::vector<std::string> applyUniformOverrides(const cli::UniformOverrides& overrides, live::ShaderSession& shaders) {
  std::vector<std::string> problems;
  std::filesystem::path preset = overrides.preset;
  if (preset.empty()) {
    // A preset named like the fragment shader loads by itself, when present.
    const auto beside = live::presetPathFor(shaders.sources().fragment);
    std::error_code ec;
    if (std::filesystem::exists(beside, ec)) preset = beside;
  }
  if (!preset.empty()) {
    const auto loaded = live::loadPreset(preset, shaders.uniforms());
    problems.insert(problems.end(), loaded.problems.begin(), loaded.problems.end());
  }
  for (const auto& argument : overrides.sets) {
    auto parsed = live::parseSetArgument(argument);
    if (!parsed) {
      problems.push_back("--set " + argument + ": " + parsed.error());
      continue;
    }
    if (auto set = shaders.uniforms().set(parsed->first, parsed->second); !set) {
      problems.push_back("--set " + argument + ": " + set.error());
    }
  }
  return problems;
}

}  // namespace ps::commands
