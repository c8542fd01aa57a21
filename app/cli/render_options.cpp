#include "cli/options.h"

namespace ps::cli {

SceneState sceneOf(const RenderOptions& options) {
  SceneState scene;
  scene.mesh = options.mesh;
  scene.fitMesh = options.fitMesh;
  scene.planeQuads = options.planeQuads;
  scene.time = options.time;
  return scene;
}

OutputSpec outputOf(const RenderOptions& options) {
  OutputSpec output;
  output.width = options.size.width;
  output.height = options.size.height;
  output.samples = options.samples;
  output.supersample = options.supersample;
  output.transparent = options.transparent;
  output.bits = options.bits;
  output.jpegQuality = options.quality;
  output.record = options.record;
  return output;
}

}  // namespace ps::cli
