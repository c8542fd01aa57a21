#include "commands/uniform_overrides.h"

#include "watch/content_hash.h"

namespace ps::commands {

namespace {

// One --set: an image for a texture slot, numbers for anything else.
void applySet(const std::string& argument, live::SceneSession& scene, OverrideOutcome& outcome) {
  auto& table = scene.shaders().uniforms();
  const live::UniformEntry* entry = table.find(live::setArgumentName(argument));
  if (entry != nullptr && live::isTextureSlot(*entry)) {
    auto parsed = live::parseTextureSetArgument(argument);
    if (!parsed) {
      outcome.problems.push_back(parsed.error());
      return;
    }
    if (auto bound = scene.bindUserTexture(parsed->first, parsed->second); !bound)
      outcome.problems.push_back("--set " + argument + ": " + bound.error());
    return;
  }
  auto parsed = live::parseSetArgument(argument);
  if (!parsed) {
    // A file for a uniform that takes numbers says so, not just "not a number".
    if (entry != nullptr && !entry->appFed) {
      outcome.problems.push_back("--set " + argument + ": " + entry->name + " is a " + live::describeType(*entry) +
                                 ", not a sampler2D: it takes numbers, and only a sampler2D takes an image file");
    } else if (entry != nullptr && entry->typeName == "sampler2D") {
      // normalMap or lightProbe: the session says where their images come from.
      outcome.problems.push_back("--set " + argument + ": " + scene.bindUserTexture(entry->name, {}).error());
    } else if (entry == nullptr && !live::setArgumentName(argument).empty()) {
      // The name's problem (with a suggestion) says more than the value's.
      outcome.problems.push_back("--set " + argument + ": " + table.set(live::setArgumentName(argument), {}).error());
    } else {
      outcome.problems.push_back(parsed.error());
    }
    return;
  }
  if (auto set = table.set(parsed->first, parsed->second); !set)
    outcome.problems.push_back("--set " + argument + ": " + set.error());
}

}  // namespace

void bindTextureChoices(const std::vector<live::TextureChoice>& textures, const std::string& where,
                        live::SceneSession& scene, OverrideOutcome& outcome) {
  for (const auto& t : textures) {
    if (auto bound = scene.bindUserTexture(t.uniform, t.file); !bound) {
      outcome.problems.push_back(where + ": " + bound.error());
      continue;
    }
    if (!t.hash.empty() && live::fileHashText(t.file) != t.hash)
      outcome.warnings.push_back(where + ": " + t.uniform + "'s image " + t.file.string() +
                                 " has changed since it was saved there");
  }
}

OverrideOutcome applyUniformOverrides(const cli::UniformOverrides& overrides, live::SceneSession& scene) {
  OverrideOutcome outcome;
  auto& shaders = scene.shaders();
  std::filesystem::path preset = overrides.preset;
  if (preset.empty()) {
    // A preset named like the fragment shader loads by itself, when present.
    const auto beside = live::presetPathFor(shaders.sources().fragment);
    std::error_code ec;
    if (std::filesystem::exists(beside, ec)) preset = beside;
  }
  if (!preset.empty()) {
    const auto loaded = live::loadPreset(preset, shaders.uniforms());
    outcome.problems.insert(outcome.problems.end(), loaded.problems.begin(), loaded.problems.end());
    bindTextureChoices(loaded.textures, preset.string(), scene, outcome);
  }
  for (const auto& argument : overrides.sets) applySet(argument, scene, outcome);
  return outcome;
}

}  // namespace ps::commands
