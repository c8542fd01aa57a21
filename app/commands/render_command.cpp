#include "commands/render_command.h"

#include <iostream>

#include "cli/exit_codes.h"
#include "commands/render_job.h"
#include "commands/render_sequence.h"
#include "commands/uniform_overrides.h"
#include "export/still_export.h"
#include "io/image_io.h"
#include "uniforms/preset.h"
#include "platform/egl_context.h"
#include "render/scene_renderer.h"

namespace ps::commands {

namespace {

constexpr const char* kPrefix = "ProgrammableShading render: ";

void say(const std::string& message) {
  std::cerr << kPrefix << message;
  if (message.empty() || message.back() != '\n') std::cerr << "\n";
}

// The job's uniform values: from the record's JSON, or from --preset/--set.
// Problems are reported and the other values still apply.
void applyUniforms(const RenderJob& job, live::ShaderSession& shaders) {
  if (!job.uniformsWhere.empty()) {
    for (const auto& problem : live::applyPresetJson(job.scene.uniforms, job.uniformsWhere, shaders.uniforms()).problems)
      say(problem);
    return;
  }
  for (const auto& problem : applyUniformOverrides(job.overrides, shaders)) say(problem);
}

// The job's settings with what the loaded session says about its sources:
// the files as they are now (hashes), the uniform values as applied.
exporting::SceneRecord recordFor(const live::SceneSession& session, const RenderJob& job) {
  exporting::SceneRecord captured = exporting::captureScene(session, cli::versionString());
  exporting::SceneRecord record = job.scene;
  record.program = std::move(captured.program);
  record.files = std::move(captured.files);
  record.uniforms = std::move(captured.uniforms);
  record.planeQuads = captured.planeQuads;
  return record;
}

int renderStill(const cli::RenderOptions& options, const RenderJob& job, const render::FrameInputs& in,
                const render::UniformHook& hook, exporting::SceneRecord record) {
  exporting::StillRequest request;
  request.out = options.out;
  const exporting::SceneRecord& s = job.scene;
  request.settings = {s.width, s.height, s.supersample, s.samples, s.transparent};
  request.write.bitsPerChannel = options.bits;
  request.write.jpegQuality = options.quality;
  // Written through a temporary file and a rename: a failure leaves no
  // partial image behind.
  auto written = exporting::exportStill(in, hook, request, std::move(record));
  if (!written) {
    say(written.error());
    return cli::kExitInput;
  }
  return cli::kExitOk;
}

}  // namespace

int runRender(const cli::RenderOptions& options) {
  auto job = options.fromImage.empty() ? jobFromOptions(options) : jobFromImage(options.fromImage);
  if (!job) {
    say(job.error());
    return cli::kExitInput;
  }
  for (const auto& warning : job->warnings) say("warning: " + warning);
  auto context = platform::EglContext::create();
  if (!context) {
    say(context.error());
    return cli::kExitEnvironment;
  }
  auto session = live::SceneSession::load({job->files, job->scene.planeQuads}, io::loadImage);
  if (!session) {
    say(session.error());
    return cli::kExitInput;
  }
  auto& shaders = session->shaders();
  std::cerr << shaders.lastOutcome().report();
  if (!shaders.history().back().ok) {
    say("the shaders do not build; no image written");
    return cli::kExitInput;
  }
  applyUniforms(*job, shaders);

  render::SceneParams params = render::defaultSceneParams();
  params.time = job->scene.time;
  const render::OrbitCamera camera = exporting::cameraOf(job->scene);
  const render::FrameInputs in{shaders.program(), session->mesh(job->scene.mesh), camera, params, session->textures()};
  const render::UniformHook hook = [&](const gl::Program& program) { shaders.uniforms().apply(program); };
  exporting::SceneRecord record = recordFor(*session, *job);
  if (options.frames || options.out == "-")
    return runSequence(options, in, hook, std::move(record));
  return renderStill(options, *job, in, hook, std::move(record));
}

}  // namespace ps::commands
