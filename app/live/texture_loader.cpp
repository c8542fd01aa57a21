#include "live/texture_loader.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "uniforms/uniform_reflection.h"

namespace ps::live {

namespace fs = std::filesystem;

namespace {

GLenum wrapFor(TextureSlot slot) { return slot == TextureSlot::NormalMap ? GL_REPEAT : GL_CLAMP_TO_EDGE; }

// A flat normal (0, 0, 1) and a neutral grey probe: a surface lit as if it
// had no normal map, under an even sky, until the file's pixels arrive.
render::SceneTextures placeholders() {
  return {render::solidTexture(0.5f, 0.5f, 1.0f, 1.0f), render::solidTexture(0.5f, 0.5f, 0.5f, 1.0f), {}};
}

// What the window can ask of a file without opening it (a named pipe would
// block the opening): in io's words.
Status existsAndReadable(const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) return fail("cannot read " + name + ": no such file");
  if (fs::is_directory(file, ec)) return fail("cannot read " + name + ": it is a directory");
  if (::access(file.c_str(), R_OK) != 0) return fail("cannot read " + name + ": " + std::strerror(errno));
  return {};
}

}  // namespace

const char* stateName(TextureState state) {
  switch (state) {
    case TextureState::Unused: return "unused";
    case TextureState::Loading: return "loading";
    case TextureState::Loaded: return "loaded";
    case TextureState::Failed: return "failed";
  }
  return "unknown";
}

std::array<bool, 2> sampledSlots(const gl::Program& program) {
  std::array<bool, 2> sampled{false, false};
  if (!program) return sampled;
  for (const auto& u : reflectUniforms(program)) {
    if (!isSampler(u.type)) continue;
    if (u.name == "normalMap") {
      sampled[0] = true;
    } else if (u.name == "lightProbe") {
      sampled[1] = true;
    } else {
      sampled = {true, true};
    }
  }
  return sampled;
}

TextureLoader::TextureLoader(TextureReaders readers) : readers_(std::move(readers)), textures_(placeholders()) {
  if (readers_.streamWake) {
    // By value: the worker outlives no copy of this loader, which moves.
    ImageChecker checker = readers_.check;
    if (!checker)
      checker = [load = readers_.load](const fs::path& f) -> Status {
        auto image = load(f);
        if (!image) return fail(image.error());
        return {};
      };
    worker_ = std::make_unique<ImageWorker>(readers_.load, std::move(checker), *readers_.streamWake);
  }
}

Status TextureLoader::check(const fs::path& file) const {
  if (readers_.check) return readers_.check(file);
  auto image = readers_.load(file);
  if (!image) return fail(image.error());
  return {};
}

Status TextureLoader::checkAtStart(TextureSlot s, const fs::path& file) {
  if (!worker_) return check(file);
  if (Status there = existsAndReadable(file); !there) return there;
  worker_->post({s, file, ++slot(s).ticket, false});
  return {};
}

Status TextureLoader::fileChanged(TextureSlot s, const fs::path& file) {
  Slot& sl = slot(s);
  sl.current = false;
  sl.failed = false;
  if (sl.sampled) {
    if (!worker_) return readNow(s, file);
    read(s, file);
    return {};
  }
  if (!worker_) return check(file);
  sl.pending = false;  // a decode still under way read the file as it was
  worker_->post({s, file, ++sl.ticket, false});
  return {};
}

Status TextureLoader::replaceFile(TextureSlot s, const fs::path& file) {
  const Slot before = slot(s);
  if (worker_)
    if (Status checked = check(file); !checked) return checked;
  Status changed = fileChanged(s, file);
  if (!changed) slot(s) = before;
  return changed;
}

void TextureLoader::programChanged(const gl::Program& program, const std::array<fs::path, 2>& files) {
  const auto sampled = sampledSlots(program);
  for (TextureSlot s : {TextureSlot::NormalMap, TextureSlot::LightProbe}) {
    Slot& sl = slot(s);
    sl.sampled = sampled[std::size_t(s)];
    if (!sl.sampled || sl.current || sl.failed || sl.pending) continue;
    const fs::path& file = files[std::size_t(s)];
    if (worker_) {
      read(s, file);
    } else if (Status loaded = readNow(s, file); !loaded) {
      events_.push_back({s, file, loaded});
    }
  }
}

void TextureLoader::read(TextureSlot s, const fs::path& file) {
  Slot& sl = slot(s);
  sl.pending = true;
  worker_->post({s, file, ++sl.ticket, true});
}

Status TextureLoader::readNow(TextureSlot s, const fs::path& file) {
  auto image = readers_.load(file);
  if (!image) {
    slot(s).failed = true;
    return fail(image.error());
  }
  return upload(s, file, *image);
}

Status TextureLoader::upload(TextureSlot s, const fs::path& file, const ps::Image& image) {
  Slot& sl = slot(s);
  if (image.empty()) {
    sl.failed = true;
    return fail(file.string() + ": the image is empty");
  }
  (s == TextureSlot::NormalMap ? textures_.normalMap : textures_.lightProbe) = render::uploadTexture(image, wrapFor(s));
  sl.current = true;
  sl.failed = false;
  sl.placeholder = false;
  ++revision_;
  return {};
}

std::vector<TextureEvent> TextureLoader::takeEvents() {
  if (worker_) {
    for (auto& done : worker_->take()) waiting_.push_back(std::move(done));
    std::vector<ImageDone> stillHeld;
    for (auto& done : waiting_) {
      const bool large = done.job.decode && done.image &&
                         std::size_t(done.image->width) * std::size_t(done.image->height) > heldAbove_;
      if (large) {
        stillHeld.push_back(std::move(done));
        continue;
      }
      take(std::move(done));
    }
    waiting_ = std::move(stillHeld);
  }
  std::vector<TextureEvent> out;
  out.swap(events_);
  return out;
}

void TextureLoader::take(ImageDone done) {
  const TextureSlot s = done.job.slot;
  Slot& sl = slot(s);
  if (done.job.ticket != sl.ticket) return;  // the file changed again since: a newer read is queued
  sl.pending = false;
  Status status;
  if (!done.image) {
    sl.failed = done.job.decode;
    status = fail(done.image.error());
  } else if (done.job.decode) {
    status = upload(s, done.job.file, *done.image);
  }
  if (done.job.decode || !status) events_.push_back({s, done.job.file, status});
}

void TextureLoader::finishReads() {
  heldAbove_ = kHoldNone;
  if (worker_) worker_->drain();
}

TextureState TextureLoader::state(TextureSlot s) const {
  const Slot& sl = slots_[std::size_t(s)];
  if (!sl.sampled && !sl.current) return sl.failed ? TextureState::Failed : TextureState::Unused;
  if (sl.pending) return TextureState::Loading;
  if (sl.failed) return TextureState::Failed;
  return sl.current ? TextureState::Loaded : TextureState::Loading;
}

}  // namespace ps::live
