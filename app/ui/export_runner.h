#pragma once
// Runs what the Export panel asks for with the IDE's scene as it is now:
// the current program, mesh, camera, parameters (with the current time),
// textures and the user's uniforms. It turns the panel's settings into a
// SceneState and an OutputSpec and hands them to the export entry point
// (export/export_entry.h), which chooses the format, makes folders, draws,
// captures the record and writes. Everything here runs on the render thread
// between UI frames.
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "base/result.h"
#include "export/export_entry.h"
#include "export/sequence_export.h"
#include "live/scene_session.h"
#include "render/camera.h"
#include "render/scene_params.h"
#include "render/scene_renderer.h"
#include "ui/export_panel.h"

namespace ps::ui {

struct ExportScene {
  const live::SceneSession& session;
  live::MeshKind mesh;
  const render::OrbitCamera& camera;
  const render::SceneParams& params;
  render::UniformHook uniforms;
  int samples;
  // A scene file's objects (session and uniforms are then the first one's);
  // null for the command line's one object.
  const live::SceneObjects* objects = nullptr;
};

// The scene value of what the viewport shows now: camera, mesh, plane, time.
SceneState sceneStateOf(const ExportScene& scene);

// Renders the scene offscreen at the panel's size and writes it; what was
// written, or why not, in words.
ExportOutcome exportSceneStill(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport);
// Writes what the window shows now, UI included; call after the UI is
// drawn and before the swap. framebuffer: platform::Window::framebuffer().
ExportOutcome exportWindow(const ExportScene& scene, const ExportSettings& settings, unsigned framebuffer,
                           PixelSize window);
// The `s` key: the scene at the framebuffer's size into screenshot.jpg,
// replacing it, with the scene record in its metadata. The path written.
Result<std::filesystem::path> exportScreenshot(const ExportScene& scene, PixelSize framebuffer);

// A frame sequence driven a few frames per UI frame, so the window keeps
// drawing (and the Cancel button keeps working) while it runs.
class SequenceRunner {
 public:
  Status start(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport);
  bool running() const { return export_ != nullptr; }
  // Draws frames until `budget` has passed (at least one). Once the last
  // frame is drawn, or after cancel(), it waits for the encoders and
  // returns the outcome; nullopt while frames remain.
  std::optional<ExportOutcome> step(std::chrono::milliseconds budget);
  void cancel();
  std::optional<exporting::SequenceProgress> progress() const;

 private:
  ExportOutcome finish();
  std::unique_ptr<exporting::SceneSequence> export_;
};

}  // namespace ps::ui
