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
// Values only: no GL, no window. The frame loop (ui/scene_view.h) fills a
// SceneInputs each frame and asks plan().
#include <cstddef>
#include <cstdint>
#include <optional>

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

};

bool operator==(const SceneInputs& a, const SceneInputs& b);

struct ScenePlan {
  bool draw = false;
  // 1: full size, with the multisampling asked for. 2, 4 or 8: a preview at
  // 1/divisor of each side, without multisampling.
  int divisor = 1;
};

class SceneRedraw {
 public:
  // A preview aims to cost about this much.
  static constexpr double kBudgetMs = 30.0;
  static constexpr int kMaxDivisor = 8;
  // An animated scene finishes (and times) one full frame in this many, as
  // waiting for the GPU on every frame would cost throughput.
  static constexpr int kTimeEveryAnimated = 30;

  // dragging: a drag that changes the scene is in progress.
  ScenePlan plan(const SceneInputs& now, bool dragging) const;
  // The frame loop drew `now` as plan() said.
  void drawn(const SceneInputs& now, int divisor);

  // Whether the full frame about to be drawn should be finished and timed:
  // always when it stands alone (nothing animates), else now and then.
  bool shouldTimeFullFrame(const SceneInputs& now) const;
  // The wall time of a full frame, drawn and finished.
  void fullFrameTook(double ms);
  std::optional<double> lastFullMs() const { return lastFullMs_; }

  // Scene frames drawn so far, previews included.
  std::uint64_t framesDrawn() const { return framesDrawn_; }
  // The divisor of the image on screen (1 before any).
  int shownDivisor() const { return shownDivisor_; }

 private:
  std::optional<SceneInputs> last_;
  int shownDivisor_ = 1;
  std::optional<double> lastFullMs_;
  std::uint64_t framesDrawn_ = 0;
  int fullFramesSinceTimed_ = 0;
};

// The smallest divisor (1, 2, 4, 8) that brings a frame which cost fullMs at
// full size under budgetMs, taking the cost as proportional to the pixels.
int previewDivisor(double fullMs, double budgetMs = SceneRedraw::kBudgetMs);

}  // namespace ps::live
