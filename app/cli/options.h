#pragma once
// What the command line asks for, as plain data. Parsing (parse.cpp) is the
// only place that knows about CLI11.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "base/output_spec.h"
#include "base/scene_state.h"
#include "cli/frame_range.h"
#include "cli/edit_target.h"

namespace ps::cli {

// The handout's four files; relative paths are looked up in data_paths.h.
struct SceneFiles {
  std::string vertex = "shaders/default.vert";
  std::string fragment = "shaders/phong.frag";
  std::string lightProbe = "images/lightprobe.jpg";
  std::string normalMap = "images/normalmap.png";
  std::string mesh;  // the OBJ file when --mesh names one; empty otherwise
};

using MeshChoice = ps::MeshKind;

struct Size {
  int width = 0;
  int height = 0;
};

// Uniform values from the command line: a preset file, then each --set in
// order, so a --set wins over the preset.
struct UniformOverrides {
  std::string preset;             // empty: <fragment>.preset.json when it exists
  std::vector<std::string> sets;  // "name=v[,v...]"
};

// When the window draws its scene: only when what it shows changed, or on
// every UI frame (the old loop, kept to measure the difference).
enum class RedrawChoice { OnChange, Always, Whole };

// What the viewport draws into (--viewport-quality): full, the export's
// multisampling in RGBA16F; fast, RGBA8 without multisampling; auto, fast on
// a software renderer and full on a GPU. Exports and screenshots are full
// whatever the choice.
enum class ViewportQualityChoice { Auto, Full, Fast };

// Where an edit's shaders are built (--build-thread): on a thread of their
// own with a second context (on, the default), or on the window's (off, the
// old way, kept to measure the difference).
enum class BuildThreadChoice { On, Off };

struct WindowOptions {
  SceneFiles files;
  UniformOverrides uniforms;
  MeshChoice mesh = MeshChoice::Plane;  // Obj: files.mesh
  bool fitMesh = true;                  // --no-fit: an OBJ keeps its own units
  Size windowSize{1024, 768};
  int samples = 4;
  int planeQuads = 256;
  std::optional<int> pollMs;  // poll files at this interval instead of inotify
  // --edit FILE[:LINE[:COL]], in order: opened in the editor at start, the
  // keyboard at the last one's place.
  std::vector<TextLocation> edits;
  RedrawChoice redrawScene = RedrawChoice::OnChange;
  ViewportQualityChoice viewportQuality = ViewportQualityChoice::Auto;
  BuildThreadChoice buildThread = BuildThreadChoice::On;
  std::string frameLog;  // empty: none; else one line per UI frame (ui/frame_log.h)
  std::optional<int> watchdogMs;  // empty: the window's default (ui/ide_app.h)
  std::string scene;  // one argument ending in .json: a scene file (docs/scene-format.md)
};

enum class ReadbackChoice { Async, Sync };

// The parser binds each option to a field of its own; sceneOf and outputOf
// (below) are the one place they become the scene value and output spec
// that the export core takes.
struct RenderOptions {
  SceneFiles files;
  UniformOverrides uniforms;
  std::string out;             // a file, a pattern with %04d for --frames, or - for raw RGBA on stdout
  MeshChoice mesh = MeshChoice::Plane;  // Obj: files.mesh
  bool fitMesh = true;                  // --no-fit: an OBJ keeps its own units
  Size size{1024, 768};
  float time = 0.0f;           // the first frame's time
  int samples = 4;
  int planeQuads = 256;
  int supersample = 1;         // 1, 2 or 4
  bool transparent = false;
  int bits = 0;                // bits per channel; 0: the format's default
  int quality = 95;            // JPEG quality
  std::optional<int> frames;   // a sequence of this many frames
  std::optional<FrameRange> frameRange;  // --frame-range: only these frames of it
  double fps = 30.0;
  ReadbackChoice readback = ReadbackChoice::Async;
  std::string fromImage;       // render again from this image's metadata
  std::string scene;           // --scene: a scene file of several objects (docs/scene-format.md)
  // --from-image: read files the record names outside the image's folder
  // tree and the current folder's (a record is a stranger's input).
  bool allowOutsidePaths = false;
  RecordLevel record = RecordLevel::Relative;  // what the written image's record tells of its files
  bool quiet = false;          // no "wrote ..." line and no progress line on success
};

// The camera is the default view: the command line has no options for it.
SceneState sceneOf(const RenderOptions& options);
// The format is left for the export entry point to read from --out.
OutputSpec outputOf(const RenderOptions& options);

struct ProbeOptions {
  std::string in;
  std::string out;
  int size = 512;
  float exposure = 0.0f;
};

struct NormalMapOptions {
  std::string out;
  int size = 512;
};

// `bench reload`: save-to-picture latency of live reload (app/bench/bench_reload.h).
struct BenchReloadOptions {
  int saves = 100;            // per save style
  std::string json;           // also write the JSON here when not empty
  std::optional<int> pollMs;  // poll every N ms instead of using inotify
  Size size{256, 256};        // the frame drawn after each reload
  // Builds on a second context first, as the window does (live::BuildWorker).
  BuildThreadChoice buildThread = BuildThreadChoice::On;
};

// `bench startup`: whole-process start times against floors (app/bench/bench_startup.h).
struct BenchStartupOptions {
  int runs = 10;        // runs of every pair
  std::string json;     // also write the JSON here when not empty
  std::string program;  // the ProgrammableShading to time; empty: this one (another build, to compare)
};

// `bench frames`: frame time of our renderer against a raw-GL floor of the
// same draw (app/bench/bench_frames.h).
struct BenchFramesOptions {
  std::string json;           // also write the JSON here when not empty
  std::optional<Size> size;   // only this size; absent: 1280x720 and 1920x1080
  std::optional<int> frames;  // timed frames of each renderer per scene, at most; absent: by renderer
  double seconds = 10.0;      // per scene: fewer frames (at least 5) where the most would take longer
  bool quick = false;         // a few scenes only (CI)
  std::string scene;          // only the draws whose label contains this ("plane1024"); "ide": the IDE only; empty: all
  Size ideSize{1600, 1000};   // the headless IDE's window
};

using Command = std::variant<WindowOptions, RenderOptions, ProbeOptions, NormalMapOptions, BenchReloadOptions,
                             BenchStartupOptions, BenchFramesOptions>;

struct ParseOutcome {
  std::optional<Command> command;  // absent when the program should just exit
  int exitCode = 0;                // meaningful when command is absent
  std::string output;              // --help/--version text (stdout)
  std::string error;               // a usage error (stderr)
};

ParseOutcome parseCommandLine(int argc, const char* const* argv);

std::string versionString();

}  // namespace ps::cli
