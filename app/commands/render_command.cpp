#include "commands/render_command.h"

#include <algorithm>
#include <iostream>

#include "cli/exit_codes.h"
#include "commands/render_job.h"
#include "commands/render_sequence.h"
#include "commands/uniform_overrides.h"
#include "export/export_entry.h"
#include "io/image_io.h"
#include "uniforms/preset.h"
#include "platform/egl_context.h"
#include "render/scene_renderer.h"
#include "scene/scene_file.h"

namespace ps::commands {

namespace {

constexpr const char* kPrefix = "ProgrammableShading render: ";

void say(const std::string& message) {
  std::cerr << kPrefix << message;
  if (message.empty() || message.back() != '\n') std::cerr << "\n";
}

// The job's uniform values: from the record's JSON, or from --preset/--set
// (and FRAG.preset.json beside the shader). Every problem is said; any one
// of them means the picture would not be the one asked for.
bool applyUniforms(const RenderJob& job, live::SceneSession& session) {
  OverrideOutcome outcome;
  if (job.uniformsWhere.empty()) {
    outcome = applyUniformOverrides(job.overrides, session);
  } else {
    outcome.problems = live::applyPresetJson(job.uniforms, job.uniformsWhere, session.shaders().uniforms()).problems;
    bindTextureChoices(job.textures, job.uniformsWhere, session, outcome);
  }
  // A @texture default that did not load, and no --set replaced it.
  for (const auto& error : session.userTextureErrors()) {
    const bool said = std::any_of(outcome.problems.begin(), outcome.problems.end(),
                                  [&](const std::string& p) { return p.ends_with(error); });
    if (!said) outcome.problems.push_back(error);
  }
  for (const auto& warning : outcome.warnings) say("warning: " + warning);
  for (const auto& problem : outcome.problems) say(problem);
  return outcome.problems.empty();
}

int renderStill(const cli::RenderOptions& options, const exporting::ExportSource& source, const RenderJob& job) {
  // Written through a temporary file and a rename: a failure leaves no
  // partial image behind.
  auto written = exporting::exportStill(source, {options.out, job.scene, job.output, true});
  if (!written) {
    say(written.error());
    return cli::kExitInput;
  }
  if (!options.quiet) std::cerr << exporting::writtenLine(*written) << "\n";
  return cli::kExitOk;
}

// The driver's messages quote the source (`name' undeclared, unexpected
// 'token'): for a stranger's files the quotes are left out, so nothing the
// files hold reaches the terminal.
std::string withoutQuotes(const std::string& message) {
  std::string out;
  for (std::size_t i = 0; i < message.size(); ++i) {
    const char c = message[i];
    const char close = c == '`' ? '\'' : (c == '\'' || c == '"') ? c : '\0';
    const std::size_t end = close != '\0' ? message.find(close, i + 1) : std::string::npos;
    if (end == std::string::npos) {
      out += c;
      continue;
    }
    out += "(text left out)";
    i = end;
  }
  return out;
}

std::string buildReport(const live::BuildOutcome& outcome, bool untrusted) {
  if (!untrusted) return outcome.report();
  std::string out;
  for (live::Diagnostic d : outcome.diagnostics) {
    d.message = withoutQuotes(d.message);
    out += live::formatDiagnostic(d) + "\n";
  }
  return out;
}

// Each object's build report, under its name; false when one did not
// build, with the objects named (issue 16: no image from broken shaders).
bool reportBuilds(const live::SceneObjects& objects, bool untrusted) {
  std::string broken;
  for (const auto& object : objects.objects()) {
    const auto& shaders = object->session.shaders();
    const std::string report = buildReport(shaders.lastOutcome(), untrusted);
    if (!report.empty()) std::cerr << object->where << ":\n" << report;
    if (!shaders.history().back().ok) broken += "\n  " + object->where;
  }
  if (broken.empty()) return true;
  say("the shaders of these objects do not build; no image written:" + broken);
  return false;
}

// The scene file's values, or the record's; every problem said.
bool applySceneValues(live::SceneObjects& objects, const RenderJob& job) {
  auto problems = objects.applySceneValues(job.recorded);
  for (const auto& object : objects.objects())
    for (const auto& error : object->session.userTextureErrors()) problems.push_back(object->where + ": " + error);
  for (const auto& problem : problems) say(job.untrustedSources ? withoutQuotes(problem) : problem);
  return problems.empty();
}

int renderScene(const cli::RenderOptions& options, RenderJob& job, live::DriverLogMemory* driverLogs) {
  auto file = scene::loadSceneFile(job.sceneFile);
  if (!file) {
    say(file.error());
    return cli::kExitInput;
  }
  auto context = platform::EglContext::create();
  if (!context) {
    say(context.error());
    return cli::kExitEnvironment;
  }
  auto objects = live::SceneObjects::load(*file,
                                          {.files = job.files,
                                           .shaderReader = job.shaderReader,
                                           .driverLogs = driverLogs,
                                           .textureDefaults = job.textureDefaults,
                                           .checkImage = io::checkImage},
                                          io::loadImage);
  if (!objects) {
    say(job.untrustedSources ? withoutQuotes(objects.error()) : objects.error());
    return cli::kExitInput;
  }
  for (const auto& object : objects->objects())
    for (const auto& warning : object->session.meshWarnings()) say("warning: " + object->where + ": " + warning);
  if (!reportBuilds(*objects, job.untrustedSources)) return cli::kExitInput;
  if (!applySceneValues(*objects, job)) {
    say("the scene's uniform values and images above could not all be applied; no image written");
    return cli::kExitInput;
  }
  // From an image the record's camera is the picture's; else the file's.
  if (job.recorded.empty()) {
    job.scene.camera = scene::cameraPose(file->camera);
    job.scene.lens = scene::lensOf(file->camera);
  }
  const live::SceneSession& first = objects->objects().front()->session;
  const live::UniformTable& table = first.shaders().uniforms();
  const exporting::ExportSource source{first, [&table](const gl::Program& program) { table.apply(program); },
                                       render::defaultSceneParams(), cli::versionString(), &*objects};
  if (options.frames || options.out == "-") return runSequence(options, source, job);
  return renderStill(options, source, job);
}

}  // namespace

int runRender(const cli::RenderOptions& options, const std::filesystem::path& driverLogs) {
  std::optional<live::DriverLogMemory> logs;
  if (!driverLogs.empty()) logs.emplace(driverLogs);
  live::DriverLogMemory* const logsPtr = logs ? &*logs : nullptr;
  auto job = options.fromImage.empty() ? jobFromOptions(options) : jobFromImage(options);
  if (!job) {
    say(job.error());
    return cli::kExitInput;
  }
  for (const auto& warning : job->warnings) say("warning: " + warning);
  if (!options.quiet)
    for (const auto& note : job->notes) say("using the " + note);
  if (!options.quiet && job->streams)
    for (const auto& note : job->streams->notes()) say(note);
  if (!job->sceneFile.empty()) return renderScene(options, *job, logsPtr);
  auto context = platform::EglContext::create();
  if (!context) {
    say(context.error());
    return cli::kExitEnvironment;
  }
  auto session = live::SceneSession::load(
      {.files = job->files,
       .planeQuads = job->scene.planeQuads,
       .shaderReader = job->shaderReader,
       .driverLogs = logsPtr,
       .fitMesh = job->scene.fitMesh,
       .textureDefaults = job->textureDefaults,
       .checkImage = io::checkImage},
      io::loadImage);
  if (!session) {
    // A stranger's OBJ file is not quoted either.
    say(job->untrustedSources ? withoutQuotes(session.error()) : session.error());
    return cli::kExitInput;
  }
  for (const auto& warning : session->meshWarnings()) say("warning: " + warning);
  auto& shaders = session->shaders();
  std::cerr << buildReport(shaders.lastOutcome(), job->untrustedSources);
  if (!shaders.history().back().ok) {
    say("the shaders do not build; no image written");
    return cli::kExitInput;
  }
  // A batch job must not make a wrong picture and succeed: a uniform value
  // that does not apply is exit 2 with no image, as a bad option is.
  if (!applyUniforms(*job, *session)) {
    say("the uniform values and images above could not all be applied; no image written");
    return cli::kExitInput;
  }

  const exporting::ExportSource source{*session,
                                       [&](const gl::Program& program) { shaders.uniforms().apply(program); },
                                       render::defaultSceneParams(), cli::versionString()};
  if (options.frames || options.out == "-") return runSequence(options, source, *job);
  return renderStill(options, source, *job);
}

}  // namespace ps::commands
