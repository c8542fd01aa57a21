#include "bench/frames_session.h"

#include <utility>

#include "bench/plain_texture.h"
#include "cli/data_paths.h"

namespace ps::bench {

Result<live::SceneSession> loadFrameDraw(const FrameDraw& draw) {
  const cli::SceneFiles names;
  live::SceneFiles files;
  for (auto [name, out] : {std::pair{&draw.vertex, &files.vertex}, std::pair{&draw.fragment, &files.fragment},
                           std::pair{&names.lightProbe, &files.lightProbe},
                           std::pair{&names.normalMap, &files.normalMap}, std::pair{&draw.objFile, &files.mesh}}) {
    if (name->empty()) continue;
    auto found = cli::resolveDataPath(*name, cli::defaultDataDirs());
    if (!found) return fail(found.error());
    *out = *found;
  }
  auto scene = live::SceneSession::load({files, draw.planeQuads}, plainTexture);
  if (!scene) return fail(scene.error());
  if (!scene->shaders().history().back().ok)
    return fail(draw.label + ": the shaders do not build:\n" + scene->shaders().lastOutcome().report());
  scene->finishTextures();
  return scene;
}

}  // namespace ps::bench
