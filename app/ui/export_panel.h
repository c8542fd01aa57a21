#pragma once
// The Export tab: a still of the scene (or of the whole window) in the
// format its file name asks for, and a frame sequence with its progress.
// The panel only edits settings and says what the user asked for; IdeApp
// runs the export (export_runner.h) on the render thread.
//
// A still's name or a sequence's pattern in a folder that does not exist
// yet makes the folder rather than failing (a still's outcome line says
// so); a folder that cannot be made is reported in words.
#include <filesystem>
#include <optional>
#include <string>

#include "base/output_spec.h"
#include "export/sequence_export.h"

namespace ps::ui {

// The format (io::formatForPath chose it from the name) in the tab's words.
std::string describeFormat(ImageFormat format);

enum class SizeChoice { Viewport, TwiceViewport, Custom };
enum class SourceChoice { Scene, WindowWithUi };

struct PixelSize {
  int width = 0;
  int height = 0;
};

// What the panel's widgets hold; it outlives the frame in IdeApp.
struct ExportSettings {
  std::string file = "export.png";
  int pngBits = 8;       // 8 or 16
  int jpegQuality = 95;  // 1..100
  bool exrFloat = false;  // false: half
  int tiffBits = 8;      // 8, 16 or 32 (float)
  SizeChoice size = SizeChoice::Viewport;
  PixelSize custom{1920, 1080};
  int supersample = 1;  // 1, 2 or 4
  SourceChoice source = SourceChoice::Scene;
  bool transparent = false;
  bool overwrite = false;  // false: a counter name when the file exists
  RecordLevel record = RecordLevel::Relative;  // what the image's scene record tells of its files

  double startTime = 0.0;  // seconds
  double duration = 2.0;   // seconds
  double fps = 30.0;
  std::string pattern = "frames/frame_%04d.png";
};

// The picture's size before supersampling; the viewport's for Viewport.
PixelSize exportSize(const ExportSettings& settings, PixelSize viewport);
// Brings the custom size into 1..render::kMaxStillSize and the supersample
// into {1, 2, 4}; what was changed in words, or empty.
std::string clampSettings(ExportSettings& settings);
// A transparent background, when asked for and the format and source allow it.
bool wantsTransparency(const ExportSettings& settings, ImageFormat format);
// What the export entry point takes: the size (before supersampling), the
// samples, the supersampling, the background, and the depth or quality the
// widgets hold for a file of this format.
OutputSpec outputSpecFor(const ExportSettings& settings, ImageFormat format, PixelSize size, int samples);
// round(duration * fps), at least 1.
int sequenceFrames(const ExportSettings& settings);

struct ExportOutcome {
  std::string text;
  bool failed = false;
};

struct ExportPanelState {
  ExportSettings settings;
  std::string clampNote;  // what clampSettings changed last
  ExportOutcome still;
  ExportOutcome sequence;
};

// What the panel shows that lives elsewhere.
struct ExportPanelView {
  PixelSize viewport;  // the scene's size in the Viewport panel
  PixelSize window;    // the window's framebuffer, for With UI
  std::optional<exporting::SequenceProgress> running;  // while a sequence runs
};

enum class ExportAction { None, Still, StartSequence, CancelSequence };

// The tab's contents (no window of its own). Needs only an ImGui frame.
ExportAction drawExportControls(ExportPanelState& state, const ExportPanelView& view);

}  // namespace ps::ui
