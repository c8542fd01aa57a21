#include <CLI/CLI.hpp>

#include <charconv>
#include <sstream>

#include "base/image.h"
#include "base/mesh_kind.h"
#include "base/value_limits.h"
#include "cli/fragment_alone.h"
#include "cli/mesh_argument.h"
#include "cli/option_checks.h"
#include "cli/options.h"
#include "cli/window_help.h"

namespace ps::cli {

namespace {

// Usage errors exit with 2, the status the headless renderer uses for every
// failure a user can fix, so scripts need to check for one code only.
constexpr int kUsageError = 2;

// "1920x1080" -> Size. from_chars rather than sscanf: it rejects signs,
// spaces and overflow instead of wrapping a too-large number round.
std::string parseSize(const std::string& text, Size& out) {
  const std::string expected = "expected WIDTHxHEIGHT, such as 1280x720, got '" + text + "'";
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto side = [&](int& value) {
    if (begin == end || *begin < '0' || *begin > '9') return false;
    auto [next, ec] = std::from_chars(begin, end, value);
    begin = next;
    return ec == std::errc();
  };
  int w = 0, h = 0;
  if (!side(w) || begin == end || (*begin != 'x' && *begin != 'X')) return expected;
  ++begin;
  if (!side(h) || begin != end) return expected;
  if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide)
    return "each side must be between 1 and " + std::to_string(kMaxImageSide) + ", got " + text;
  out = {w, h};
  return {};
}

void addSceneFiles(CLI::App& app, SceneFiles& files) {
  app.add_option("VERT", files.vertex,
                 "vertex shader; given alone, a fragment shader drawn on a full-screen quad (shaders/quad.vert)")
      ->capture_default_str();
  app.add_option("FRAG", files.fragment, "fragment shader")->capture_default_str();
  app.add_option("LIGHTPROBE", files.lightProbe, "mirror-ball light probe image")->capture_default_str();
  app.add_option("NORMALMAP", files.normalMap, "tangent-space normal map image")->capture_default_str();
}

// --mesh NAME|FILE.obj and --no-fit.
void addMesh(CLI::App& app, MeshChoice& mesh, std::string& file, bool& fit) {
  app.add_option_function<std::string>(
         "--mesh",
         [&mesh, &file](const std::string& given) {
           const auto parsed = parseMeshArgument(given);
           if (!parsed) throw CLI::ValidationError("--mesh", parsed.error());
           mesh = parsed->kind;
           file = parsed->file;
         },
         "the mesh: " + builtInMeshList() + " (default plane), or a Wavefront .obj file")
      ->type_name("NAME|FILE.obj");
  app.add_flag_function(
      "--no-fit", [&fit](std::int64_t) { fit = false; },
      "an OBJ mesh keeps its own units (default: centred and scaled to the plane's size)");
}

void addSize(CLI::App& app, const std::string& name, Size& size, const std::string& help) {
  app.add_option_function<std::string>(
         name,
         [&size, name](const std::string& v) {
           if (auto err = parseSize(v, size); !err.empty()) throw CLI::ValidationError(name, err);
         },
         help)
      ->type_name("WxH");
}

void addUniformOverrides(CLI::App& app, UniformOverrides& u) {
  app.add_option("--preset", u.preset, "uniform values from a JSON preset (default: FRAG.preset.json if it exists)");
  app.add_option("--set", u.sets,
                 "set a uniform, e.g. --set materialDiffuse=1,0,0, or bind an image to a sampler2D, e.g. --set "
                 "wood=wood.png (repeatable; after the preset)")
      ->type_name("NAME=V[,V...]|NAME=FILE")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void addRenderQuality(CLI::App& app, int& samples, int& planeQuads) {
  app.add_option("--samples", samples, "multisample antialiasing: 0 or 1 (off), 2, 4, 8 or 16")
      ->check(oneOf(kSampleChoices))
      ->capture_default_str();
  app.add_option("--plane-quads", planeQuads, "plane tessellation, quads per side")
      ->check(CLI::Range(1, kMaxPlaneQuads))
      ->capture_default_str();
}

// Export settings, and --from-image, which takes the whole scene from an
// image's metadata and so excludes every option that would describe it.
void addExportOptions(CLI::App& cmd, RenderOptions& r) {
  cmd.add_option("--supersample", r.supersample, "draw at N times the size and filter down: 1, 2 or 4")
      ->check(oneOf(kSupersampleChoices))
      ->capture_default_str();
  cmd.add_flag("--transparent", r.transparent, "transparent background (PNG, EXR, TIFF and raw output)");
  cmd.add_option("--bits", r.bits, "bits per channel: PNG 8|16, EXR 16 (half)|32 (float), TIFF 8|16|32")
      ->check(oneOf({8, 16, 32}));
  cmd.add_option("--quality", r.quality, "JPEG quality")->check(CLI::Range(1, 100))->capture_default_str();
  CLI::Option* frames =
      cmd.add_option("--frames", r.frames, "render a sequence of N frames; --out needs a frame number (%04d) or -")
          ->check(CLI::Range(1, 1000000));
  cmd.add_option_function<std::string>(
         "--frame-range", [&r](const std::string& text) { r.frameRange = parseFrameRange(text); },
         "render only frames FIRST-LAST (from 0) of the --frames sequence, numbered and timed as in the whole one")
      ->check(CLI::Validator(
          [](std::string& text) {
            std::string why;
            return parseFrameRange(text, &why) ? std::string() : why;
          },
          "FIRST-LAST"))
      ->needs(frames);
  cmd.add_option("--fps", r.fps, "frames per second of a sequence (time advances 1/fps per frame)")
      ->check(aboveZero())
      ->capture_default_str();
  addNamedChoice(cmd, "--readback", r.readback, {{"async", ReadbackChoice::Async}, {"sync", ReadbackChoice::Sync}},
                 "readback", "how sequence frames come back: async (pixel buffers) or sync");
  cmd.add_flag("--quiet", r.quiet, "say nothing on success (errors and warnings are still said)");
  addNamedChoice(cmd, "--record", r.record,
                 {{"relative", RecordLevel::Relative}, {"full", RecordLevel::Full}, {"none", RecordLevel::None}},
                 "record level",
                 "what the image's metadata tells of its files: relative (default: paths relative to the image, or "
                 "~/...), full (absolute paths) or none (no record)");
  cmd.add_flag("--allow-outside-paths", r.allowOutsidePaths,
               "with --from-image: read files the record names outside the image's folder and the current folder");
  CLI::Option* from =
      cmd.add_option("--from-image", r.fromImage, "render again from the metadata of an image this program wrote");
  for (const char* name : {"VERT", "FRAG", "LIGHTPROBE", "NORMALMAP", "--mesh", "--no-fit", "--size", "--time", "--samples",
                           "--plane-quads", "--preset", "--set", "--supersample", "--transparent"})
    from->excludes(cmd.get_option(name));
  cmd.get_option("--allow-outside-paths")->needs(from);
  CLI::Option* scene = cmd.add_option("--scene", r.scene,
                                      "render a scene file of several objects, each with its own shaders "
                                      "(docs/scene-format.md); the camera is the file's");
  for (const char* name : {"VERT", "FRAG", "LIGHTPROBE", "NORMALMAP", "--mesh", "--no-fit", "--plane-quads",
                           "--preset", "--set", "--from-image"})
    scene->excludes(cmd.get_option(name));
}

// One positional argument ending in .json is a scene file, not a vertex shader.
void applySceneArgument(SceneFiles& files, std::string& scene) {
  if (!files.vertex.ends_with(".json")) return;
  scene = files.vertex;
  files.vertex = SceneFiles{}.vertex;
}

// One positional shader that is a fragment shader: it goes to FRAG, the
// built-in quad vertex shader to VERT, and the mesh is the quad unless
// --mesh chose another.
void applyFragmentAlone(const CLI::App& app, SceneFiles& files, MeshChoice& mesh) {
  if (app.get_option("VERT")->count() != 1 || app.get_option("FRAG")->count() != 0) return;
  if (!isFragmentShaderFile(files.vertex)) return;
  files.fragment = files.vertex;
  files.vertex = kQuadVertexShader;
  if (app.get_option("--mesh")->count() == 0) mesh = MeshChoice::Quad;
}

// `bench frames` (app/bench/bench_frames.h); --size lands in `size`, which
// the caller copies into the options only when it was given.
CLI::App* addBenchFrames(CLI::App& bench, BenchFramesOptions& options, Size& size) {
  CLI::App* cmd =
      bench.add_subcommand("frames", "time scene frames against a raw-GL floor of the same draw, interleaved (EGL)");
  cmd->add_option("--json", options.json, "also write the results as JSON to this file");
  addSize(*cmd, "--size", size, "draw only this size (default 1280x720 and 1920x1080)");
  cmd->add_option_function<int>(
         "--frames", [&options](const int& n) { options.frames = n; },
         "timed frames of each renderer per scene, at most (default 15 on a software renderer, 101 on a GPU)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seconds", options.seconds,
                  "time per scene: fewer frames (at least 5) where the most would take longer; 0: no limit")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_flag("--quick", options.quick, "a few scenes only (a check that it runs, for CI)");
  cmd->add_option("--scene", options.scene,
                  "only the draws (a mesh and its shaders) whose name contains this: plane1024, teapot; "
                  "ide: only the whole IDE against the scene alone");
  addSize(*cmd, "--ide-size", options.ideSize, "the headless IDE's window (default 1600x1000)");
  return cmd;
}

struct Parser {
  CLI::App app{"ProgrammableShading: a live GLSL shader-authoring IDE (CS 148 Programmable Shading)",
               "ProgrammableShading"};
  WindowOptions window;
  RenderOptions render;
  ProbeOptions probe;
  NormalMapOptions normalMap;
  BenchReloadOptions benchReload;
  BenchStartupOptions benchStartup;
  BenchFramesOptions benchFrames;
  Size benchFramesSize;
  CLI::App* renderCmd = nullptr;
  CLI::App* probeCmd = nullptr;
  CLI::App* normalMapCmd = nullptr;
  CLI::App* benchReloadCmd = nullptr;
  CLI::App* benchStartupCmd = nullptr;
  CLI::App* benchFramesCmd = nullptr;

  Parser() {
    app.set_version_flag("--version", versionString());
    addSceneFiles(app, window.files);
    addMesh(app, window.mesh, window.files.mesh, window.fitMesh);
    addSize(app, "--window-size", window.windowSize, "initial window size (default 1024x768)");
    addRenderQuality(app, window.samples, window.planeQuads);
    addUniformOverrides(app, window.uniforms);
    app.add_option("--poll-ms", window.pollMs,
                   "watch files by polling every N ms (for file systems where inotify sees nothing)")
        ->check(CLI::Range(1, 60000));
    app.add_option_function<std::vector<std::string>>(
           "--edit",
           [this](const std::vector<std::string>& places) {
             for (const auto& place : places) {
               auto parsed = parseTextLocation(place);
               if (!parsed) throw CLI::ValidationError(parsed.error());
               window.edits.push_back(*parsed);
             }
           },
           "open FILE[:LINE[:COL]] in the editor at start, with the keyboard there (repeatable)")
        ->type_name("FILE[:LINE[:COL]]")
        ->allow_extra_args(false);
    addNamedChoice(app, "--redraw-scene", window.redrawScene,
                   {{"on-change", RedrawChoice::OnChange},
                    {"always", RedrawChoice::Always},
                    {"whole", RedrawChoice::Whole}},
                   "redraw policy",
                   "draw the scene only when it changes (on-change, the default: a slow one in bands over several UI "
                   "frames), every UI frame (always), or only when it changes and each picture in one frame (whole)");
    addNamedChoice(app, "--viewport-quality", window.viewportQuality,
                   {{"auto", ViewportQualityChoice::Auto}, {"full", ViewportQualityChoice::Full},
                    {"fast", ViewportQualityChoice::Fast}},
                   "viewport quality",
                   "the viewport in RGBA16F with --samples (full), in RGBA8 without multisampling (fast), or fast on a "
                   "software renderer and full on a GPU (auto, the default); exports are full either way");
    addNamedChoice(app, "--build-thread", window.buildThread,
                   {{"on", BuildThreadChoice::On}, {"off", BuildThreadChoice::Off}}, "build thread",
                   "build an edit's shaders on a thread of their own while the window goes on drawing (on, the "
                   "default), or on the window's thread (off)");
    app.add_option("--watchdog-ms", window.watchdogMs,
                   "drop the shaders for the fallback when one full scene frame takes over N ms (default 4000)")
        ->check(CLI::Range(50, 600000));
    app.add_option("--frame-log", window.frameLog,
                   "write one line per UI frame to FILE: its wall time and whether it drew the scene");

    renderCmd = app.add_subcommand("render", "render an image or a frame sequence headlessly through EGL (no display needed)");
    addSceneFiles(*renderCmd, render.files);
    renderCmd->add_option("--out,-o", render.out, "output image (the extension picks the format), or - for raw RGBA")
        ->required();
    addMesh(*renderCmd, render.mesh, render.files.mesh, render.fitMesh);
    addSize(*renderCmd, "--size", render.size, "image size (default 1024x768)");
    // Past 1e5 s a float's step is over 7 ms, so an animation judders.
    renderCmd->add_option("--time", render.time, "the 'time' uniform, in seconds")
        ->check(within(-1e5, 1e5))
        ->capture_default_str();
    addRenderQuality(*renderCmd, render.samples, render.planeQuads);
    addUniformOverrides(*renderCmd, render.uniforms);
    addExportOptions(*renderCmd, render);

    probeCmd = app.add_subcommand("probe", "convert an equirectangular environment into a mirror-ball light probe");
    probeCmd->add_option("IN", probe.in, "equirectangular image (EXR, HDR, ...)")->required();
    probeCmd->add_option("OUT", probe.out, "probe image; .exr/.hdr stay linear, others are tone-mapped sRGB")
        ->required();
    probeCmd->add_option("--size", probe.size, "probe width and height in pixels")
        ->check(CLI::Range(8, kMaxImageSide))
        ->capture_default_str();
    probeCmd->add_option("--exposure", probe.exposure, "exposure in stops")
        ->check(within(-64, 64))
        ->capture_default_str();

    normalMapCmd = app.add_subcommand("normalmap", "write the ripple normal map that ships as images/normalmap.png");
    normalMapCmd->add_option("OUT", normalMap.out, "output image")->required();
    normalMapCmd->add_option("--size", normalMap.size, "width and height in pixels")
        ->check(CLI::Range(8, kMaxImageSide))
        ->capture_default_str();

    CLI::App* benchCmd = app.add_subcommand("bench", "measure the program on this machine");
    benchCmd->require_subcommand(1);
    benchReloadCmd = benchCmd->add_subcommand(
        "reload", "save the fragment shader in four ways and time each save until its frame is drawn (EGL)");
    benchReloadCmd->add_option("--saves", benchReload.saves, "saves per save style")
        ->check(CLI::Range(1, 100000))
        ->capture_default_str();
    benchReloadCmd->add_option("--json", benchReload.json, "also write the results as JSON to this file");
    benchReloadCmd
        ->add_option_function<int>(
            "--poll-ms", [this](const int& ms) { benchReload.pollMs = ms; },
            "poll the files every N ms instead of using inotify")
        ->check(CLI::Range(1, 60000));
    addSize(*benchReloadCmd, "--size", benchReload.size, "size of the frame drawn after each reload (default 256x256)");
    addNamedChoice(*benchReloadCmd, "--build-thread", benchReload.buildThread,
                   {{"on", BuildThreadChoice::On}, {"off", BuildThreadChoice::Off}}, "build thread",
                   "build each save on a second context first, as the window does (on, the default), or on the "
                   "render thread only (off)");
    benchStartupCmd = benchCmd->add_subcommand(
        "startup", "time whole starts (--help, a 64x64 render, the window's first frame) against floors");
    benchStartupCmd->add_option("--runs", benchStartup.runs, "runs of each pair")
        ->check(CLI::Range(1, 10000))
        ->capture_default_str();
    benchStartupCmd->add_option("--json", benchStartup.json, "also write the results as JSON to this file");
    benchStartupCmd->add_option("--program", benchStartup.program,
                                "time this ProgrammableShading binary instead of this one (another build)");
    benchFramesCmd = addBenchFrames(*benchCmd, benchFrames, benchFramesSize);
    app.require_subcommand(0, 1);
    // Last: a subcommand copies its parent's footer when it is added, and
    // the controls belong to the window alone.
    app.footer(windowControlsHelp());
  }
};

}  // namespace

std::string versionString() { return std::string("ProgrammableShading ") + PS_VERSION; }

ParseOutcome parseCommandLine(int argc, const char* const* argv) {
  Parser p;
  ParseOutcome outcome;
  try {
    p.app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    outcome.output = p.app.help();
    return outcome;
  } catch (const CLI::CallForAllHelp&) {
    outcome.output = p.app.help("", CLI::AppFormatMode::All);
    return outcome;
  } catch (const CLI::CallForVersion&) {
    outcome.output = versionString() + "\n";
    return outcome;
  } catch (const CLI::ParseError& e) {
    outcome.exitCode = kUsageError;
    outcome.error = std::string("ProgrammableShading: ") + e.what() + "\nRun with --help for more information.\n";
    return outcome;
  }
  if (*p.renderCmd) {
    applyFragmentAlone(*p.renderCmd, p.render.files, p.render.mesh);
    outcome.command = p.render;
  } else if (*p.probeCmd) {
    outcome.command = p.probe;
  } else if (*p.normalMapCmd) {
    outcome.command = p.normalMap;
  } else if (*p.benchReloadCmd) {
    outcome.command = p.benchReload;
  } else if (*p.benchStartupCmd) {
    outcome.command = p.benchStartup;
  } else if (*p.benchFramesCmd) {
    if (p.benchFramesCmd->get_option("--size")->count() > 0) p.benchFrames.size = p.benchFramesSize;
    outcome.command = p.benchFrames;
  } else {
    applySceneArgument(p.window.files, p.window.scene);
    applyFragmentAlone(p.app, p.window.files, p.window.mesh);
    outcome.command = p.window;
  }
  return outcome;
}

}  // namespace ps::cli
