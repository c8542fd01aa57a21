#include "live/user_textures.h"

#include "render/scene_textures.h"

namespace ps::live {

std::filesystem::path annotatedTexture(const UniformEntry& entry) {
  const auto& a = entry.annotation;
  if (a.texture.empty()) return {};
  const std::filesystem::path file(a.texture);
  if (file.is_absolute() || a.file.empty()) return file;
  return (std::filesystem::path(a.file).parent_path() / file).lexically_normal();
}

namespace {

void empty(UserTexture& slot) {
  slot.file.clear();
  slot.texture = {};
  slot.width = slot.height = slot.channels = 0;
  slot.floats = false;
  slot.error.clear();
}

}  // namespace

Status UserTextures::load(UserTexture& slot, const std::filesystem::path& file) {
  auto image = load_(file);
  if (image && image->empty()) image = fail(file.string() + ": the image is empty");
  if (!image) {
    slot.error = slot.uniform + ": " + image.error();
    return fail(slot.error);
  }
  slot.texture = render::uploadUserTexture(*image, slot.sampling);
  slot.file = file;
  slot.width = image->width;
  slot.height = image->height;
  slot.channels = image->channels;
  slot.floats = image->floats;
  slot.error.clear();
  return {};
}

std::vector<std::string> UserTextures::sync(const UniformTable& table) {
  std::vector<std::string> errors;
  for (const UniformEntry& e : table.entries()) {
    if (!isTextureSlot(e)) continue;
    UserTexture& slot = slots_[e.name];
    slot.uniform = e.name;
    const TextureSampling sampling = e.annotation.sampling();
    const std::filesystem::path annotated = useDefaults_ ? annotatedTexture(e) : std::filesystem::path();
    const bool samplingChanged = sampling != slot.sampling;
    slot.sampling = sampling;
    Status loaded;
    if (!slot.chosen && annotated != slot.annotated) {
      slot.annotated = annotated;
      if (annotated.empty()) {
        empty(slot);
      } else {
        loaded = load(slot, annotated);
        // The default names the file even when it is not there yet: the
        // watcher then loads it once it appears.
        if (!loaded) slot.file = annotated;
      }
    } else if (samplingChanged && !slot.file.empty()) {
      loaded = load(slot, slot.file);
    }
    if (!loaded) errors.push_back(loaded.error());
  }
  return errors;
}

Status UserTextures::bind(const std::string& uniform, const std::filesystem::path& file) {
  UserTexture& slot = slots_[uniform];
  slot.uniform = uniform;
  if (auto loaded = load(slot, file); !loaded) return loaded;
  slot.chosen = true;
  return {};
}

void UserTextures::clear(const std::string& uniform) {
  UserTexture& slot = slots_[uniform];
  slot.uniform = uniform;
  empty(slot);
  slot.chosen = true;
}

Status UserTextures::reload(const std::string& uniform) {
  auto it = slots_.find(uniform);
  if (it == slots_.end() || it->second.file.empty()) return {};
  return load(it->second, it->second.file);
}

const UserTexture* UserTextures::find(const std::string& uniform) const {
  auto it = slots_.find(uniform);
  return it == slots_.end() ? nullptr : &it->second;
}

std::vector<const UserTexture*> UserTextures::withFiles() const {
  std::vector<const UserTexture*> out;
  for (const auto& [name, slot] : slots_)
    if (!slot.file.empty()) out.push_back(&slot);
  return out;
}

std::vector<render::BoundTexture> UserTextures::bindings(const UniformTable& table) {
  std::vector<render::BoundTexture> out;
  for (const UniformEntry& e : table.entries()) {
    if (!isTextureSlot(e) || !e.active) continue;
    const UserTexture* slot = find(e.name);
    const gl::Texture2D* texture = slot != nullptr && slot->texture ? &slot->texture : nullptr;
    if (texture == nullptr) {
      if (!black_) black_ = std::make_unique<gl::Texture2D>(render::solidTexture(0.0f, 0.0f, 0.0f, 1.0f));
      texture = black_.get();
    }
    out.push_back({e.name, texture});
  }
  return out;
}

}  // namespace ps::live
