#pragma once
// The texture slots of a shader's own sampler2D uniforms (every one but
// normalMap and lightProbe): which image file each shows, how it is
// sampled, and its GL texture. A slot starts with its @texture("file")
// default (relative to the file that declares it) until the user binds or
// clears it (the panel, a drop, --set NAME=FILE, a preset, a record); from
// then on the user's choice stays across rebuilds. A slot whose uniform
// goes away is kept for the session, in case it comes back.
//
// Nothing here fails the session: a file that does not load leaves the
// slot's last good texture (or none) and says why in its error.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "base/image.h"
#include "base/result.h"
#include "base/texture_sampling.h"
#include "gl/texture.h"
#include "render/user_texture.h"
#include "uniforms/uniform_table.h"

namespace ps::live {

// Decoding image files needs an image library, which this layer must not
// link; the caller passes one in (app/io's loadImage).
using ImageLoader = std::function<Result<ps::Image>(const std::filesystem::path&)>;

struct UserTexture {
  std::string uniform;
  std::filesystem::path file;  // empty: no image, the shader reads black
  TextureSampling sampling;
  gl::Texture2D texture;       // the last image that loaded from file
  int width = 0, height = 0, channels = 0;
  bool floats = false;         // the file stored floats (stays float)
  std::string error;           // why file did not (re)load; empty when it did
  bool chosen = false;         // bound or cleared by the user: the default no longer applies
  std::filesystem::path annotated;  // the @texture default as last seen
};

class UserTextures {
 public:
  explicit UserTextures(ImageLoader load) : load_(std::move(load)) {}
  // False: the @texture defaults are not loaded (slots start empty).
  void useDefaults(bool on) { useDefaults_ = on; }

  // After a build: a slot for every texture entry of the table; a default
  // that changed is loaded, and a slot whose @filter, @wrap or @srgb changed
  // is uploaded again. Returns the errors of the loads it made.
  std::vector<std::string> sync(const UniformTable& table);

  // Loads file into the uniform's slot; on failure the slot keeps what it
  // showed and the error says why (and is returned).
  Status bind(const std::string& uniform, const std::filesystem::path& file);
  // No image in the slot any more (the shader reads black).
  void clear(const std::string& uniform);
  // Reads the slot's file again (the watcher saw it change).
  Status reload(const std::string& uniform);

  const UserTexture* find(const std::string& uniform) const;
  // The slots that show a file, for the watcher and the record.
  std::vector<const UserTexture*> withFiles() const;
  // What a frame binds: the table's active texture entries in its order.
  std::vector<render::BoundTexture> bindings(const UniformTable& table);

 private:
  Status load(UserTexture& slot, const std::filesystem::path& file);

  ImageLoader load_;
  bool useDefaults_ = true;
  std::map<std::string, UserTexture> slots_;
  // For a slot without an image; made on first need. On the heap, so that
  // a frame's bindings stay good when the owner moves (as textures in the
  // map's nodes do).
  std::unique_ptr<gl::Texture2D> black_;
};

// The @texture default of a table entry: its path relative to the file
// that declares the uniform; empty when there is none.
std::filesystem::path annotatedTexture(const UniformEntry& entry);

}  // namespace ps::live
