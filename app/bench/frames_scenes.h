#pragma once
// What `bench frames` draws (issue 15): the plane at 256, 512 and 1024 quads
// a side with each shipped shader pair, the teapot, a fragment shader alone
// on its full-screen quad and the shipped OBJ mesh, each at 1280x720 and
// 1920x1080, with the IDE's multisampling (4x, RGBA16F) and without.
#include <string>
#include <vector>

#include "base/scene_state.h"
#include "cli/options.h"

namespace ps::bench {

// One mesh with one pair of shaders: what one scene session loads.
struct FrameDraw {
  std::string label;     // "plane256-phong"
  std::string vertex;    // data paths, as the command line names them
  std::string fragment;
  MeshKind mesh = MeshKind::Plane;
  int planeQuads = 256;
  std::string objFile = {};  // MeshKind::Obj: the file
};

// How a draw is measured: its size and multisampling.
struct FrameVariant {
  int width = 0;
  int height = 0;
  int samples = 0;
};

// --quick: the plane with phong and the fragment shader alone.
std::vector<FrameDraw> frameDraws(bool quick);
// The sizes (--size, or 1280x720 and 1920x1080) each with the IDE's samples
// (cli::WindowOptions) and with none.
std::vector<FrameVariant> frameVariants(const cli::BenchFramesOptions& options);
// "plane256-phong-1280x720-msaa4"; msaa0 without multisampling.
std::string sceneName(const FrameDraw& draw, const FrameVariant& variant);

}  // namespace ps::bench
