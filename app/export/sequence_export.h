#pragma once
// A frame sequence: frames at startTime + i / fps for i in [0, frames),
// each drawn on the render thread, read back (asynchronously through pixel
// buffer objects unless asked not to) and encoded on worker threads.
//
// The caller drives it one frame at a time with step(), so the window can
// keep drawing its UI and a progress bar between frames, and the command
// line can print a progress line. cancel() stops after the frame in hand;
// every frame already written stays a complete file (each is written to a
// temporary name and renamed).
//
// out is a pattern with one frame number ("frame_%04d.png", output_names.h),
// or "-" for raw frames on a stream: 8-bit RGBA, rows top first, no header,
// width * height * 4 bytes per frame.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "base/result.h"
#include "export/encoder_pool.h"
#include "export/output_names.h"
#include "export/scene_record.h"
#include "io/image_io.h"
#include "render/async_readback.h"
#include "render/render_target.h"

namespace ps::exporting {

enum class Readback { Sync, Async };

// What makes a sequence of a still: the frames and their timing. The size,
// samples, supersampling, background and encoding are the record's output
// spec, and the first frame's time is the record's scene time.
struct SequenceSettings {
  std::string out;        // pattern, or "-"
  int frames = 1;
  // Only frames first..last (from 0) of the `frames`, each numbered, timed
  // and recorded as in the whole sequence (`render --frame-range`); unset
  // last: to the end.
  int first = 0;
  std::optional<int> last;
  int end() const { return last ? *last + 1 : frames; }
  double fps = 30.0;
  Readback readback = Readback::Async;
  int encoderThreads = 0;  // 0: one per core, at least 1 (always 1 for a stream)
};

struct SequenceProgress {
  int total = 0;
  int drawn = 0;     // frames handed to readback
  int written = 0;   // frames on disk (or on the stream)
  std::chrono::duration<double> elapsed{0};
  double framesPerSecond() const;            // written / elapsed
  std::chrono::duration<double> remaining() const;  // at the rate so far
};

// Draws frame `index` (from 0, the contract's `frame`) at `time` into the
// target (already bound by the caller's drawFrame); the sequence sets the
// record's time per frame itself. The export entry point (export_entry.h)
// draws the scene value through it.
using DrawAt = std::function<void(int index, float time, const render::RenderTarget& target)>;

class SequenceExport {
 public:
  // Checks the settings (pattern, sizes, fps > 0, frames >= 1) and makes the
  // targets; the pattern's folder must exist (the entry point makes it).
  // record.output.format must be the pattern's. stream is where "-"
  // writes; it must outlive the export.
  static Result<std::unique_ptr<SequenceExport>> start(const SequenceSettings& settings, SceneRecord record,
                                                       std::ostream* stream = nullptr);
  ~SequenceExport();

  // Draws and hands on the next frame; false once every frame is drawn (or
  // after cancel() or a failed write), when finish() is next.
  bool step(const DrawAt& draw);
  void cancel();
  bool cancelled() const { return cancelled_; }
  // Collects the frames in flight, waits for the encoders; the first error.
  Status finish();
  SequenceProgress progress() const;
  const SequenceSettings& settings() const { return settings_; }
  const SceneRecord& record() const { return record_; }

 private:
  SequenceExport(SequenceSettings settings, SceneRecord record, std::ostream* stream);
  Status encode(std::int64_t index, const ps::Image& drawn);
  void collect(bool wait);

  SequenceSettings settings_;
  SceneRecord record_;
  std::ostream* stream_ = nullptr;
  std::optional<FramePattern> pattern_;
  std::optional<render::RenderTarget> target_;
  std::optional<render::AsyncReadback> readback_;
  std::unique_ptr<EncoderPool> pool_;
  int next_ = 0;
  int syncWritten_ = 0;  // frames the plain path wrote on this thread
  bool cancelled_ = false;
  std::string error_;    // the plain path's first failure
  std::chrono::steady_clock::time_point started_;
};

}  // namespace ps::exporting
