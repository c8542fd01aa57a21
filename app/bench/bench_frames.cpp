#include "bench/bench_frames.h"

#include <array>
#include <fstream>
#include <iostream>
#include <optional>

#include <GL/glew.h>
#include <glm/gtc/matrix_transform.hpp>

#include "bench/frames_floor.h"
#include "bench/frames_measure.h"
#include "bench/frames_scenes.h"
#include "bench/frames_session.h"
#include "bench/plain_texture.h"
#include "bench/reload_report.h"
#include "cli/exit_codes.h"
#include "live/mesh_file.h"
#include "live/scene_session.h"
#include "platform/egl_context.h"
#include "shader/shader_cache.h"
#include "render/plane.h"
#include "render/scene_renderer.h"
#include "render/shapes.h"
#include "render/teapot.h"
#include "watch/text_file.h"

namespace ps::bench {

namespace {

constexpr const char* kMe = "ProgrammableShading bench frames: ";
// A frame's difference above this means the floor did not draw our picture
// (a half float's step at 1 is 1/1024).
constexpr double kSamePicture = 2.0 / 1024.0;
// --scene's value that measures the IDE alone.
constexpr const char* kIdeOnly = "ide";

struct Exit {
  int code;
  std::string message;
};

// The data our mesh was uploaded from, made by the same functions.
Result<render::MeshData> floorMesh(const FrameDraw& draw, const live::SceneSession& scene) {
  switch (draw.mesh) {
    case MeshKind::Teapot: return render::makeTeapot();
    case MeshKind::Quad: return render::makeQuad();
    case MeshKind::Obj: {
      auto obj = live::loadObjFile(scene.files().mesh, {true, {}});
      if (!obj) return fail(obj.error());
      return std::move(obj->mesh);
    }
    default: return render::makePlane(draw.planeQuads);
  }
}

bool drewSomething(const std::vector<float>& rgba) {
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
    if (rgba[i] != 0.0f || rgba[i + 1] != 0.0f || rgba[i + 2] != 0.0f) return true;
  return false;
}

struct DrawInputs {
  const FrameDraw& draw;
  live::SceneSession& scene;
  const render::MeshData& mesh;
  std::string vertexSource, fragmentSource;
};

Result<SceneResult> measureVariant(const DrawInputs& d, const FrameVariant& v, const FrameTimer& timer,
                                   const FrameCount& frames) {
  auto target = render::RenderTarget::create(v.width, v.height, v.samples);
  if (!target) return fail(target.error());
  const render::OrbitCamera camera;
  render::SceneParams params = render::defaultSceneParams();
  params.time = 1.0f;
  const render::FrameInputs in{d.scene.shaders().program(), d.scene.mesh(d.draw.mesh), camera, params,
                               d.scene.textures()};
  const render::UniformHook hook = [&d](const gl::Program& p) { d.scene.shaders().uniforms().apply(p); };
  const auto ours = [&] { render::drawFrame(in, *target, hook); };
  ours();

  const Image plain = *plainTexture({});
  FloorScene floorScene{d.vertexSource, d.fragmentSource, &d.mesh, snapshotUniforms(in.program.id()), plain.pixels,
                plain.width, v.width, v.height, v.samples};
  auto floor = createFloor(floorScene);
  if (!floor) return fail(d.draw.label + ": " + floor.error());
  const auto floorFrame = [&] { drawFloorFrame(*floor); };

  SceneResult result;
  result.name = sceneName(d.draw, v);
  result.width = v.width;
  result.height = v.height;
  result.samples = v.samples;
  summarise(interleave(timer, ours, floorFrame, frames), result);
  const Image picture = target->readPixels();
  result.maxDifference = maxDifference(picture.pixels, readFloorPixels(*floor));
  destroyFloor(*floor);
  // Two black pictures would agree and prove nothing.
  if (!drewSomething(picture.pixels)) return fail(result.name + ": our frame is only the clear colour");
  return result;
}

Result<std::vector<SceneResult>> measureDraw(const FrameDraw& draw, const std::vector<FrameVariant>& variants,
                                             const FrameTimer& timer, const FrameCount& frames) {
  auto scene = loadFrameDraw(draw);
  if (!scene) return fail(scene.error());
  auto mesh = floorMesh(draw, *scene);
  if (!mesh) return fail(mesh.error());
  auto vertexText = live::readTextFile(scene->files().vertex);
  auto fragmentText = live::readTextFile(scene->files().fragment);
  if (!vertexText) return fail(vertexText.error());
  if (!fragmentText) return fail(fragmentText.error());
  const DrawInputs inputs{draw, *scene, *mesh, *vertexText, *fragmentText};
  std::vector<SceneResult> results;
  for (const FrameVariant& v : variants) {
    auto r = measureVariant(inputs, v, timer, frames);
    if (!r) return fail(r.error());
    std::cerr << "bench frames: " << r->name << ": ours " << r->oursMs << " ms, floor " << r->floorMs << " ms, ratio "
              << r->oursMs / r->floorMs << " (wall " << r->oursWallMs << " / " << r->floorWallMs << " ms, CPU "
              << r->oursCpuMs << " / " << r->floorCpuMs << " ms)\n";
    results.push_back(std::move(*r));
  }
  return results;
}

// Three copies of the draw's object side by side, drawn as a frame that is
// not timed and as one the watchdog times object by object, which
// finishes the GPU's work after each (ui/scene_view.cpp): the timed frames
// of a scene file pay those syncs.
Result<ObjectsResult> measureObjects(const FrameDraw& draw, const FrameVariant& v, const FrameTimer& timer,
                                     const FrameCount& frames) {
  auto scene = loadFrameDraw(draw);
  if (!scene) return fail(scene.error());
  auto target = render::RenderTarget::create(v.width, v.height, v.samples);
  if (!target) return fail(target.error());
  const render::OrbitCamera camera;
  render::SceneParams params = render::defaultSceneParams();
  params.time = 1.0f;
  const render::UniformHook hook = [&scene](const gl::Program& p) { scene->shaders().uniforms().apply(p); };
  const gl::Program& program = scene->shaders().program();
  const render::GpuMesh& mesh = scene->mesh(draw.mesh);
  const auto beside = [](float x) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, 0.0f)); };
  const std::array<render::ObjectDraw, 2> more{
      render::ObjectDraw{program, mesh, scene->textures(), beside(-1.5f), 0, hook},
      render::ObjectDraw{program, mesh, scene->textures(), beside(1.5f), 0, hook}};
  render::FrameInputs together{program, mesh, camera, params, scene->textures()};
  together.more = more;
  render::FrameInputs oneByOne = together;
  oneByOne.afterObject = [](std::size_t) { glFinish(); };
  SceneResult times;
  summarise(interleave(
                timer, [&] { render::drawFrame(together, *target, hook); },
                [&] { render::drawFrame(oneByOne, *target, hook); }, frames),
            times);
  return ObjectsResult{sceneName(draw, v), times.frames, times.oursMs, times.floorMs, times.oursWallMs,
                       times.floorWallMs};
}

std::optional<Exit> report(const cli::BenchFramesOptions& options, const FramesRun& run) {
  std::cout << framesTable(run) << "\n" << framesJson(run);
  if (!options.json.empty()) {
    std::ofstream out(options.json, std::ios::binary | std::ios::trunc);
    out << framesJson(run);
    if (!out) return Exit{cli::kExitInput, "cannot write " + options.json};
  }
  for (const SceneResult& s : run.scenes)
    if (!(s.maxDifference <= kSamePicture))
      return Exit{cli::kExitEnvironment, s.name + ": the floor's picture differs from ours by " +
                                             std::to_string(s.maxDifference) + ", so it is not the same draw"};
  return std::nullopt;
}

}  // namespace

int runBenchFrames(const cli::BenchFramesOptions& options, const IdeMeasure& measureIde) {
  // Each draw is warmed up before it is timed; a cache would only make the
  // warm-up of ours and the floor's differ.
  live::turnShaderCacheOff();
  auto context = platform::EglContext::create();
  if (!context) {
    std::cerr << kMe << context.error() << "\n";
    return cli::kExitEnvironment;
  }
  FramesRun run;
  run.renderer = context->info().renderer;
  run.version = context->info().version;
  run.vendor = context->info().vendor;
  run.platform = context->platform();
  const FrameClock clock = clockFor(context->info());
  run.clock = clockName(clock);
  run.gpuClock = clock == FrameClock::GpuTimer;
  FrameCount frames;
  frames.most = options.frames.value_or(run.gpuClock ? 101 : 15);
  frames.budgetMs = options.seconds * 1000.0;
  const FrameTimer timer(clock);
  const auto variants = frameVariants(options);
  run.loadBefore = loadAverage();
  for (const FrameDraw& draw : frameDraws(options.quick)) {
    if (draw.label.find(options.scene) == std::string::npos) continue;  // no label holds "ide"
    auto results = measureDraw(draw, variants, timer, frames);
    if (!results) {
      std::cerr << kMe << results.error() << "\n";
      return cli::kExitInput;
    }
    run.scenes.insert(run.scenes.end(), results->begin(), results->end());
  }
  if (options.scene.empty()) {
    auto objects = measureObjects(frameDraws(options.quick).front(), variants.front(), timer, frames);
    if (!objects) {
      std::cerr << kMe << "three objects: " << objects.error() << "\n";
      return cli::kExitInput;
    }
    run.objects = std::move(*objects);
  }
  if (!measureIde) {
    run.ideNote = "this binary was built without the IDE";
  } else if (!options.scene.empty() && options.scene != kIdeOnly) {
    run.ideNote = "--scene names the scenes to measure";
  } else {
    auto ide = measureIde(*context, options);
    if (!ide) {
      std::cerr << kMe << "the IDE: " << ide.error() << "\n";
      return cli::kExitInput;
    }
    for (const IdeResult& i : *ide)
      std::cerr << "bench frames: the IDE, " << i.viewport << ": " << i.oursMs << " ms, the scene alone " << i.sceneOnlyMs
                << " ms, ratio " << i.oursMs / i.sceneOnlyMs << "\n";
    run.ide = std::move(*ide);
  }
  run.loadAfter = loadAverage();
  if (auto exit = report(options, run)) {
    std::cerr << kMe << exit->message << "\n";
    return exit->code;
  }
  return cli::kExitOk;
}

}  // namespace ps::bench
