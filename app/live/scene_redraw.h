#pragma once
// When the window's scene must be drawn again, and at what size. The UI
// redraws every frame it is woken for (a keystroke, a scroll, a click), but
// a scene frame can cost hundreds of milliseconds on a software renderer:
// the scene is drawn only when something it shows changed, and the Viewport
// shows the last image otherwise.
//
// While the user drags (the camera, a uniform's slider) and the last full
// frame was slow, the scene is drawn smaller and without multisampling, so
// the drag follows the hand; the first frame after the drag draws it full
// size again.
//
// Outside a drag, a very slow scene's new picture (over kBandAboveMs: a
// heavy fragment shader on a software renderer, a weak laptop) is drawn in
// bands over several UI frames, each about kBandBudgetMs, and shown once the
// last band is in; the old picture stays on screen until then, so a save or
// a key press no longer freezes the window for the whole frame. A change
// before the last band makes the next picture whole, so that a scene whose
// inputs keep changing still shows every few frames. A scene that
// animates is drawn whole: every frame is a new picture.
//
// A band is not free: each draws the whole mesh, and only the pixels' work
// is divided. For a faster scene that fixed cost outweighs the gain: on
// llvmpipe the plane of 256 quads costs about 7 ms a band, so eight bands of
// a 30 ms frame were 190 ms of work and the picture came 8 UI frames late
// (bench/README.md, "UI frames during a recompile"). So a scene under
// kBandAboveMs is drawn whole, and a picture whose bands cost more than
// kBandsAtMost times the whole frame turns bands off for that mesh until
// another is shown.
//
// Values only: no GL, no window. The frame loop (ui/scene_view.h) fills a
// SceneInputs each frame and asks plan().
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "base/scene_state.h"

namespace ps::live {

// Everything a scene frame depends on, as the frame loop sees it now.
struct SceneInputs {
  CameraPose camera;
  MeshKind mesh = MeshKind::Plane;
  std::uint64_t uniformsRevision = 0;  // UniformTable::revision(): every value change, preset, reset
  std::uint64_t programRevision = 0;   // ShaderSession::programRevision(): every rebuild or drop
  std::uint64_t texturesRevision = 0;  // SceneSession::texturesRevision(): every image (re)loaded
  std::uint64_t meshRevision = 0;      // SceneSession::meshRevision(): every OBJ file (re)loaded
  int width = 0;                       // the viewport, in framebuffer pixels
  int height = 0;
  int samples = 0;
  bool floatColour = true;  // RGBA16F; false: RGBA8 (View > Viewport quality)
  glm::vec4 mouse{0.0f};  // the contract's `mouse`
  float time = 0.0f;      // the contract's `time`; the caller leaves 0 when the program does not read it
  // Time plays and the program reads `time` or `frame`: every frame differs.
  bool animated = false;
  // A program reads `frame`, which counts draws: each band would see another
  // number, so its pictures are drawn whole. Follows from the program, so it
  // is not compared.
  bool countsFrames = false;

};

bool operator==(const SceneInputs& a, const SceneInputs& b);

struct ScenePlan {
  bool draw = false;
  // 1: full size, with the multisampling asked for. 2, 4 or 8: a preview at
  // 1/divisor of each side, without multisampling.
  int divisor = 1;
  // Full size only: draw band `band` of `bands` (1: the whole frame).
  int band = 0;
  int bands = 1;
};

class SceneRedraw {
 public:
  // A preview aims to cost about this much.
  static constexpr double kBudgetMs = 30.0;
  static constexpr int kMaxDivisor = 8;
  // An animated scene finishes (and times) one full frame in this many, as
  // waiting for the GPU on every frame would cost throughput.
  static constexpr int kTimeEveryAnimated = 30;
  // Bands for a frame over kBandAboveMs, each aiming at kBandBudgetMs, at
  // most kMaxBands: a 300 ms frame takes 8 UI frames of about 40 ms.
  static constexpr double kBandAboveMs = 100.0;
  static constexpr double kBandBudgetMs = 40.0;
  static constexpr int kMaxBands = 8;
  // Bands that together cost more than this times the whole frame do not pay.
  static constexpr double kBandsAtMost = 2.0;

  // dragging: a drag that changes the scene is in progress.
  ScenePlan plan(const SceneInputs& now, bool dragging) const;
  // The frame loop drew `now` as plan() said (a band of it, or all).
  void drawn(const SceneInputs& now, const ScenePlan& plan);
  // The same for a whole frame at that divisor.
  void drawn(const SceneInputs& now, int divisor) { drawn(now, ScenePlan{true, divisor}); }

  // Whether the full frame about to be drawn should be finished and timed:
  // always when it stands alone (nothing animates), else now and then.
  bool shouldTimeFullFrame(const SceneInputs& now) const;
  // The wall time of a full frame, drawn whole and finished.
  void fullFrameTook(double ms);
  // The wall time of all the bands of a full frame of `now`, drawn as the
  // last plan said: over kBandsAtMost times the whole frame, and bands are
  // off for that mesh.
  void bandsTook(const SceneInputs& now, double ms);
  std::optional<double> lastFullMs() const { return lastFullMs_; }

  // Scene frames drawn so far, previews and bands included.
  std::uint64_t framesDrawn() const { return framesDrawn_; }
  // A picture drawn in bands is partly drawn: its next band is due.
  bool midway() const { return banding_.has_value(); }
  // The divisor of the image on screen (1 before any).
  int shownDivisor() const { return shownDivisor_; }

  // How many bands a full frame of `now` is drawn in.
  int bandsFor(const SceneInputs& now) const;

 private:
  std::optional<SceneInputs> last_;  // what the picture on screen shows
  std::optional<SceneInputs> banding_;  // what the bands drawn so far show
  ScenePlan nextBand_;
  int shownDivisor_ = 1;
  std::optional<double> lastFullMs_;  // of the last full frame, whole or in bands
  // False after the session's first frame, whose time holds the program's
  // first compile (llvmpipe's code generation), the uploads and the rest
  // of a start: no reason to draw the next picture in bands.
  bool bandsTrusted_ = false;
  // The mesh whose bands did not pay (SceneInputs' mesh and meshRevision).
  std::optional<std::pair<MeshKind, std::uint64_t>> bandsRefused_;
  std::uint64_t framesDrawn_ = 0;
  int fullFramesSinceTimed_ = 0;
};

// Where a picture's bands were, as fractions of its height from the bottom
// (edges.front() 0, edges.back() 1), and what each cost, in ms.
struct BandCosts {
  std::vector<double> edges;
  std::vector<double> ms;
};

// The edges (rows from the bottom, first 0, last `height`) of `bands` bands
// of `height` rows that each cost about the same, by where the last
// picture's cost lay: the rows showing the mesh cost far more than those
// showing only the background, so equal rows would make some bands many
// times slower than others. Without a last picture (or a useless one),
// equal rows. Every band has at least one row (bands <= height).
std::vector<int> balancedBandEdges(const BandCosts& last, int bands, int height);

// The smallest divisor (1, 2, 4, 8) that brings a frame which cost fullMs at
// full size under budgetMs, taking the cost as proportional to the pixels.
int previewDivisor(double fullMs, double budgetMs = SceneRedraw::kBudgetMs);

}  // namespace ps::live
