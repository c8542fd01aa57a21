#pragma once
// What one `render` draws, whether the command line described it or an
// image's metadata did (--from-image). runRender turns either into pixels
// the same way, through the export entry point, which is what makes a
// render from metadata match.
#include <memory>
#include <string>
#include <vector>

#include "base/output_spec.h"
#include "base/result.h"
#include "base/scene_state.h"
#include "cli/options.h"
#include "commands/stream_copies.h"
#include "live/scene_objects.h"
#include "live/scene_session.h"
#include "uniforms/preset.h"

namespace ps::commands {

struct RenderJob {
  live::SceneFiles files;
  SceneState scene;
  OutputSpec output;  // its format comes from --out, in the entry point
  // From an image: its record's uniform values (a preset's JSON), and where
  // they came from, for messages. Both empty when the values are the
  // command line's --preset and --set instead.
  std::string uniforms;
  std::string uniformsWhere;
  cli::UniformOverrides overrides;
  // From an image: the texture slots its record names (files with the role
  // "texture NAME"), bound after the uniform values.
  std::vector<live::TextureChoice> textures;
  // Sources that differ from what the image was made from: said, not fatal.
  std::vector<std::string> warnings;
  // From an image: where each file was found ("fragment shader
  // shaders/phong.frag, next to the image"), said unless --quiet.
  std::vector<std::string> notes;
  // From an image: reads each shader file only if it is inside the folders
  // a record may name (or --allow-outside-paths) and looks like GLSL.
  live::FileReader shaderReader;
  // From an image: the compiler's messages are printed without the text
  // they quote, since the files are a stranger's choice.
  bool untrustedSources = false;
  // False for a job from an image: its record names every image the picture
  // had, and the shaders' @texture defaults are not read.
  bool textureDefaults = true;
  // The copies of inputs that were pipes (stream_copies.h); they are
  // removed when the last holder of the job goes. notes() says where.
  std::shared_ptr<StreamCopies> streams;
  // A scene file (--scene, or the record's "scene"): then `files` gives only
  // the environment's defaults, and each object's files and values are the
  // scene's; from an image, `recorded` holds every object's values.
  std::filesystem::path sceneFile;
  std::vector<live::RecordedObject> recorded;
};

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options);

// Reads the record from the --from-image image's metadata; fails in words
// when there is none, when it cannot be read, when a file it names is gone,
// or when one lies outside the image's folder tree and the current folder's
// without --allow-outside-paths (export/record_paths.h). The encoding
// (--bits, --quality) and --record are still the command line's.
Result<RenderJob> jobFromImage(const cli::RenderOptions& options);

}  // namespace ps::commands
