#pragma once
// The one way in to exporting, for the command line (`render`) and the
// IDE's Export tab alike. It chooses the format from the file name
// (io::formatForPath), makes a folder that is not there yet, draws the
// scene value with the session's program, mesh and textures, captures the
// scene record for the metadata, and says what it wrote in one line. The
// callers only turn their own settings into a SceneState and an OutputSpec.
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>

#include "base/image.h"
#include "base/output_spec.h"
#include "base/result.h"
#include "base/scene_state.h"
#include "export/scene_record.h"
#include "export/sequence_export.h"
#include "live/scene_objects.h"
#include "live/scene_session.h"
#include "render/scene_params.h"
#include "render/scene_renderer.h"

namespace ps::exporting {

// What draws the picture besides the scene value: the loaded session, the
// user's uniform values applied on top of the contract's, and the material
// and light (their time is replaced by the scene's).
struct ExportSource {
  const live::SceneSession& session;
  render::UniformHook uniforms;
  render::SceneParams params = render::defaultSceneParams();
  std::string program;  // cli::versionString(), for the record
  // A scene file's objects: then session and uniforms are its first
  // object's, every object draws with its own mesh, model matrix and table,
  // and the record names the scene file. Null for the command line's one
  // mesh (the scene value's mesh, the identity).
  const live::SceneObjects* scene = nullptr;
};

struct StillRequest {
  std::filesystem::path out;
  SceneState scene;
  OutputSpec output;      // its format is chosen here, from `out`
  bool overwrite = true;  // false: never replace a file; take the next free counter name
};

struct Written {
  std::filesystem::path file;        // as written (with a counter when the name was taken); a sequence's pattern
  OutputSpec output;                 // as written: the format chosen, transparency only where it is kept
  std::filesystem::path madeFolder;  // the folder made for it; empty when it was there
  int frames = 0;                    // a sequence's frames written; 0 for a still
  bool stream = false;               // raw frames went to a stream, not to files
};

// "wrote poster.png (3840x2160, 8-bit PNG)", with ", 2x supersampled" and
// ", transparent" where they apply and "; made the folder out" when one was
// made; for a sequence "wrote 120 frames to frames/f_%04d.png (...)".
std::string writtenLine(const Written& written);

// Renders the scene offscreen at the output's size and writes it.
Result<Written> exportStill(const ExportSource& source, const StillRequest& request);
// Writes pixels drawn already (the window with its UI): the output's size
// becomes the image's, without supersampling or transparency.
Result<Written> exportPixels(ps::Image image, const ExportSource& source, const StillRequest& request);

struct SequenceRequest {
  SequenceSettings settings;  // pattern (or "-"), frames, fps, readback
  SceneState scene;           // scene.time is the first frame's
  OutputSpec output;          // its format is chosen here, from the pattern
};

// A sequence of the source's scene, one frame per step(), for a caller that
// keeps its own loop (a progress line, a window that keeps drawing).
class SceneSequence {
 public:
  // stream is where "-" writes; it and source.session must outlive the sequence.
  static Result<std::unique_ptr<SceneSequence>> start(const ExportSource& source, const SequenceRequest& request,
                                                      std::ostream* stream = nullptr);

  // Draws and hands on the next frame; false once every frame is drawn (or
  // after cancel() or a failed write), when finish() is next.
  bool step();
  void cancel() { export_->cancel(); }
  bool cancelled() const { return export_->cancelled(); }
  // Waits for the frames in flight; what was written, or the first error.
  Result<Written> finish();
  SequenceProgress progress() const { return export_->progress(); }

 private:
  SceneSequence(const ExportSource& source, std::unique_ptr<SequenceExport> exporter, Written written);

  ExportSource source_;
  std::unique_ptr<SequenceExport> export_;
  Written written_;
};

}  // namespace ps::exporting
