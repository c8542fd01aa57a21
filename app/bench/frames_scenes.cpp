#include "bench/frames_scenes.h"

namespace ps::bench {

std::vector<FrameDraw> frameDraws(bool quick) {
  const std::string vert = "shaders/default.vert", displaced = "shaders/displacement.vert";
  const std::string phong = "shaders/phong.frag", probe = "shaders/lightprobe.frag";
  const FrameDraw alone{"plasma-quad", "shaders/quad.vert", "shaders/examples/plasma.frag", MeshKind::Quad};
  if (quick) return {{"plane256-phong", vert, phong, MeshKind::Plane, 256}, alone};
  std::vector<FrameDraw> draws;
  for (int quads : {256, 512, 1024}) {
    const std::string plane = "plane" + std::to_string(quads);
    draws.push_back({plane + "-phong", vert, phong, MeshKind::Plane, quads});
    draws.push_back({plane + "-displaced-phong", displaced, phong, MeshKind::Plane, quads});
    draws.push_back({plane + "-lightprobe", vert, probe, MeshKind::Plane, quads});
  }
  draws.push_back({"teapot-phong", vert, phong, MeshKind::Teapot});
  draws.push_back(alone);
  draws.push_back({"boat-obj-phong", vert, phong, MeshKind::Obj, 256, "assets/meshes/boat.obj"});
  return draws;
}

std::vector<FrameVariant> frameVariants(const cli::BenchFramesOptions& options) {
  std::vector<cli::Size> sizes{{1280, 720}, {1920, 1080}};
  if (options.size) sizes = {*options.size};
  const int ideSamples = cli::WindowOptions{}.samples;
  std::vector<FrameVariant> variants;
  for (const cli::Size& size : sizes)
    for (int samples : {ideSamples, 0}) variants.push_back({size.width, size.height, samples});
  return variants;
}

std::string sceneName(const FrameDraw& draw, const FrameVariant& variant) {
  return draw.label + "-" + std::to_string(variant.width) + "x" + std::to_string(variant.height) + "-msaa" +
         std::to_string(variant.samples);
}

}  // namespace ps::bench
