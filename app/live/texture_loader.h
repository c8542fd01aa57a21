#pragma once
// The scene's two textures, read only when a program samples them (issue
// 14): after every build the loader asks the program which sampler
// uniforms it keeps, decodes and uploads the images those read, and only
// checks the others (the file is there and its header is sound). A slot's
// image is read again when its file changes or a later program samples it.
//
// Two ways to read: at once, on the calling thread (render, export, the
// reload benchmark: a failure is the caller's to report), or streamed
// (the window): decodes run on an ImageWorker, a placeholder draws until the
// pixels arrive, and the render thread uploads them when it next polls.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/result.h"
#include "gl/program.h"
#include "live/image_worker.h"
#include "render/scene_textures.h"

namespace ps::live {

// What a slot shows now.
enum class TextureState {
  Unused,       // no program has sampled it yet: the file is only checked, the placeholder is bound
  Loading,      // sampled, its decode under way: the placeholder (or the file's previous image) draws
  Loaded,       // the file's pixels
  Failed,       // sampled, but the file could not be read: the placeholder or the last good image draws
};
const char* stateName(TextureState state);

// Which slots a program reads: its `normalMap` and `lightProbe` samplers,
// and both for any other sampler (its unit is the user's to set).
std::array<bool, 2> sampledSlots(const gl::Program& program);

// A read that finished after the call that asked for it: a streamed decode,
// or a load that a newly built program caused.
struct TextureEvent {
  TextureSlot slot = TextureSlot::NormalMap;
  std::filesystem::path file;
  Status status;  // failed: the words, naming the file
};

struct TextureReaders {
  ImageLoader load;
  ImageChecker check;  // empty: a check decodes the file too
  // Set: streamed, and called on the worker when a result is ready.
  std::optional<std::function<void()>> streamWake = std::nullopt;
};

class TextureLoader {
 public:
  // Needs a current context: the placeholders are made here.
  explicit TextureLoader(TextureReaders readers);

  // The first check of a file named at start. At once: the full cheap check.
  // Streamed: only that it exists and can be opened, so that no read waits
  // here; the rest happens on the worker and reaches takeEvents().
  Status checkAtStart(TextureSlot slot, const std::filesystem::path& file);
  // The slot's file is new or changed on disk. Sampled: read again (at once:
  // the failure is returned and the old image stays; streamed: queued).
  // Not sampled: checked, and read when a program samples it.
  Status fileChanged(TextureSlot slot, const std::filesystem::path& file);
  // Another file for the slot, chosen by the user: checked first, then as
  // fileChanged; on failure the slot is as it was.
  Status replaceFile(TextureSlot slot, const std::filesystem::path& file);
  // After a build: the slots `program` samples are read if they are not yet.
  void programChanged(const gl::Program& program, const std::array<std::filesystem::path, 2>& files);
  // Uploads what the worker finished (streamed) and returns every event
  // since the last call.
  std::vector<TextureEvent> takeEvents();
  // Streamed: waits for every queued read and uploads it (an export must
  // not draw a placeholder); ends a hold. At once: nothing to wait for.
  void finishReads();
  // Streamed: takeEvents() leaves queued every decoded image of more than
  // `texels` texels, so that no large upload delays the frames until the
  // hold is lifted (kHoldNone); 0 holds them all. Failures and checks pass
  // at once. The window lets small images into its first scene frame and
  // holds large ones until that frame is on screen (ui/ide_app.cpp).
  static constexpr std::size_t kHoldNone = SIZE_MAX;
  void holdUploadsAbove(std::size_t texels) { heldAbove_ = texels; }

  // The shader's own sampler2D slots (live/user_textures.h), bound beside
  // the two images this loader reads.
  void setUserBindings(std::vector<render::BoundTexture> user) {
    textures_.user = std::move(user);
    ++revision_;
  }
  const render::SceneTextures& textures() const { return textures_; }
  TextureState state(TextureSlot slot) const;
  bool streamed() const { return worker_ != nullptr; }
  // Grows with every upload (the window redraws when it changes).
  std::uint64_t revision() const { return revision_; }

 private:
  struct Slot {
    bool sampled = false;
    bool current = false;      // the texture holds the file as it is now
    bool failed = false;       // the latest read failed; not retried until the file changes
    bool placeholder = true;   // the placeholder is bound
    std::uint64_t ticket = 0;  // the latest decode asked of the worker
    bool pending = false;
  };
  Slot& slot(TextureSlot s) { return slots_[std::size_t(s)]; }
  void read(TextureSlot s, const std::filesystem::path& file);
  Status readNow(TextureSlot s, const std::filesystem::path& file);
  Status upload(TextureSlot s, const std::filesystem::path& file, const ps::Image& image);
  void take(ImageDone done);  // one of the worker's results: upload it, or record why not
  Status check(const std::filesystem::path& file) const;

  TextureReaders readers_;
  std::array<Slot, 2> slots_{};
  render::SceneTextures textures_;
  std::vector<TextureEvent> events_;
  std::uint64_t revision_ = 0;
  std::size_t heldAbove_ = kHoldNone;
  std::vector<ImageDone> waiting_;  // the worker's results, in its order, not yet taken
  std::unique_ptr<ImageWorker> worker_;
};

}  // namespace ps::live
