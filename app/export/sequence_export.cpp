#include "export/sequence_export.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <thread>
#include <vector>

#include "export/still_export.h"
#include "render/downsample.h"
#include "render/still_render.h"

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

// Frames in flight between drawing and reading: enough that the copy of one
// overlaps drawing the next two, few enough to stay small at 4K.
constexpr int kReadbackDepth = 3;

Status checkSettings(const SequenceSettings& s, const OutputSpec& o, const std::ostream* stream) {
  if (s.frames < 1) return fail("a sequence needs at least one frame, not " + std::to_string(s.frames));
  if (s.first < 0 || s.end() > s.frames || s.first >= s.end())
    return fail("frames " + std::to_string(s.first) + "-" + std::to_string(s.end() - 1) + " are not all in the " +
                std::to_string(s.frames) + "-frame sequence (frames 0-" + std::to_string(s.frames - 1) + ")");
  if (!(s.fps > 0.0) || !std::isfinite(s.fps)) return fail("the frame rate must be above 0");
  if (o.supersample != 1 && o.supersample != 2 && o.supersample != 4)
    return fail("supersampling is 1, 2 or 4, not " + std::to_string(o.supersample));
  const int limit = render::kMaxStillSize;
  if (o.width < 1 || o.height < 1 || o.width * o.supersample > limit || o.height * o.supersample > limit)
    return fail("a sequence frame is drawn at " + std::to_string(o.width * o.supersample) + "x" +
                std::to_string(o.height * o.supersample) + ", outside 1x1 .. " + std::to_string(limit) + "x" +
                std::to_string(limit) + " (size times supersampling)");
  if (s.out == "-" && stream == nullptr) return fail("raw output needs a stream to write to");
  return {};
}

// 8-bit RGBA with straight alpha, what ffmpeg's rgba pixel format means.
std::vector<std::uint8_t> rgba8(const ps::Image& image) {
  std::vector<std::uint8_t> bytes(image.pixels.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    const float v = image.pixels[i];
    bytes[i] = std::uint8_t(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  return bytes;
}

}  // namespace

double SequenceProgress::framesPerSecond() const {
  return elapsed.count() > 0.0 ? double(written) / elapsed.count() : 0.0;
}

std::chrono::duration<double> SequenceProgress::remaining() const {
  const double rate = framesPerSecond();
  return std::chrono::duration<double>(rate > 0.0 ? double(total - written) / rate : 0.0);
}

SequenceExport::SequenceExport(SequenceSettings settings, SceneRecord record, std::ostream* stream)
    : settings_(std::move(settings)), record_(std::move(record)), stream_(stream), next_(settings_.first) {}

SequenceExport::~SequenceExport() {
  // The encoders read record_ and write through stream_: stop them before
  // anything they use goes away.
  if (pool_) pool_->cancel();
  pool_.reset();
}

Result<std::unique_ptr<SequenceExport>> SequenceExport::start(const SequenceSettings& settings, SceneRecord record,
                                                              std::ostream* stream) {
  if (auto ok = checkSettings(settings, record.output, stream); !ok) return fail(ok.error());
  const OutputSpec output = record.output;
  std::unique_ptr<SequenceExport> self(new SequenceExport(settings, std::move(record), stream));
  if (settings.out != "-") {
    auto pattern = FramePattern::parse(settings.out);
    if (!pattern) return fail(pattern.error());
    self->pattern_ = std::move(*pattern);
  }
  const int k = output.supersample;
  auto target = render::RenderTarget::create(output.width * k, output.height * k, output.samples);
  if (!target) return fail(target.error());
  self->target_ = std::move(*target);
  if (settings.readback == Readback::Async) {
    auto readback = render::AsyncReadback::create(output.width * k, output.height * k, kReadbackDepth);
    if (!readback) return fail(readback.error());
    self->readback_ = std::move(*readback);
    // A stream must stay in frame order, so it gets one encoder.
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    const int threads = settings.out == "-" ? 1 : (settings.encoderThreads > 0 ? settings.encoderThreads : cores);
    SequenceExport* raw = self.get();
    self->pool_ = std::make_unique<EncoderPool>(
        threads, threads * 2, [raw](std::int64_t index, const ps::Image& image) { return raw->encode(index, image); });
  }
  self->started_ = std::chrono::steady_clock::now();
  return self;
}

Status SequenceExport::encode(std::int64_t index, const ps::Image& drawn) {
  // AsyncReadback hands back an empty image when the driver would not map its buffer.
  if (drawn.empty()) return fail("frame " + std::to_string(index) + " could not be read back from the GPU");
  ps::Image image = render::downsample(drawn, record_.output.supersample);
  if (!pattern_) {
    unpremultiply(image);
    const auto bytes = rgba8(image);
    stream_->write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    stream_->flush();
    if (!*stream_) return fail("cannot write frame " + std::to_string(index) + " to the output stream");
    return {};
  }
  SceneRecord record = record_;
  record.scene.time = float(record_.scene.time + double(index) / settings_.fps);
  const fs::path file = pattern_->format(int(index));
  if (auto written = writeExport(std::move(image), file, true, record); !written) return fail(written.error());
  return {};
}

void SequenceExport::collect(bool wait) {
  while (readback_ && readback_->pending() > 0) {
    auto frame = readback_->collect(wait);
    if (!frame) return;
    pool_->submit(frame->tag, std::move(frame->image));
  }
}

bool SequenceExport::step(const DrawAt& draw) {
  if (cancelled_ || !error_.empty() || next_ >= settings_.end() || (pool_ && pool_->failed())) return false;
  const int index = next_++;
  draw(index, float(record_.scene.time + double(index) / settings_.fps), *target_);
  if (!readback_) {
    // The plain path: wait for the frame, then encode it here.
    if (auto ok = encode(index, target_->readPixels()); !ok) error_ = ok.error();
    else ++syncWritten_;
  } else {
    if (readback_->full()) {
      auto oldest = readback_->collect(true);
      pool_->submit(oldest->tag, std::move(oldest->image));
    }
    readback_->start(*target_, index);
    collect(false);
  }
  return next_ < settings_.end() && error_.empty() && !(pool_ && pool_->failed());
}

void SequenceExport::cancel() {
  cancelled_ = true;
  if (pool_) pool_->cancel();
}

Status SequenceExport::finish() {
  if (!cancelled_) collect(true);
  if (pool_) {
    if (auto ok = pool_->finish(); !ok && error_.empty()) error_ = ok.error();
  }
  if (!error_.empty()) return fail(error_);
  return {};
}

SequenceProgress SequenceExport::progress() const {
  SequenceProgress p;
  p.total = settings_.end() - settings_.first;
  p.drawn = next_ - settings_.first;
  p.written = pool_ ? pool_->written() : syncWritten_;
  p.elapsed = std::chrono::steady_clock::now() - started_;
  return p;
}

}  // namespace ps::exporting
