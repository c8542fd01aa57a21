#pragma once
// Applies --preset and --set to a session's uniform table and texture
// slots. Every problem is one message and the other values still apply, so
// a typo in one --set does not throw away the rest of a batch.
#include <string>
#include <vector>

#include "cli/options.h"
#include "live/scene_session.h"
#include "uniforms/preset.h"

namespace ps::commands {

struct OverrideOutcome {
  std::vector<std::string> problems;  // a value or image that did not apply
  std::vector<std::string> warnings;  // it applied, but a preset's image has changed since it was saved
};

OverrideOutcome applyUniformOverrides(const cli::UniformOverrides& overrides, live::SceneSession& scene);

// Binds a preset's (or a record's) texture slots; `where` starts each
// message. A file whose hash differs from the one saved is a warning.
void bindTextureChoices(const std::vector<live::TextureChoice>& textures, const std::string& where,
                        live::SceneSession& scene, OverrideOutcome& outcome);

}  // namespace ps::commands
