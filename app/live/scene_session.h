#pragma once
// Everything a frame needs that comes from files or is built once: the two
// meshes, the two textures and the shader session. The window and the
// headless renderer both load their scene through here.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "base/result.h"
#include "base/scene_state.h"
#include "live/shader_session.h"
#include "render/gpu_mesh.h"
#include "base/image.h"
#include "render/scene_textures.h"

namespace ps::live {

using MeshKind = ps::MeshKind;  // the scene value's (base/scene_state.h)
enum class TextureSlot { NormalMap, LightProbe };

// Decoding image files needs an image library, which this layer must not
// link; the caller passes one in (app/io's loadImage).
using ImageLoader = std::function<Result<ps::Image>(const std::filesystem::path&)>;

struct SceneFiles {
  std::filesystem::path vertex;
  std::filesystem::path fragment;
  std::filesystem::path lightProbe;
  std::filesystem::path normalMap;
};

struct SceneConfig {
  SceneFiles files;
  int planeQuads = 256;
  FileReader shaderReader = {};  // empty: the usual one (ProgramSources::read)
};

class SceneSession {
 public:
  // Fails, in words, when an image is missing or unreadable. The shaders are
  // built too, but a failed build is not a failure here: see shaders().
  static Result<SceneSession> load(const SceneConfig& config, ImageLoader loadImage);

  const render::GpuMesh& mesh(MeshKind kind) const { return kind == MeshKind::Teapot ? teapot_ : plane_; }
  const render::SceneTextures& textures() const { return textures_; }
  ShaderSession& shaders() { return shaders_; }
  const ShaderSession& shaders() const { return shaders_; }
  const SceneFiles& files() const { return files_; }
  // The plane's tessellation, quads per side, as loaded.
  int planeQuads() const { return planeQuads_; }

  // Reads the image again; on failure the old texture stays and the message
  // says why.
  Status reloadTexture(TextureSlot slot);
  const std::filesystem::path& texturePath(TextureSlot slot) const;
  // Loads another file into a slot; on failure the old file and texture stay.
  Status setTextureFile(TextureSlot slot, const std::filesystem::path& file);
  // Grows with every image loaded into a slot: the window compares it with
  // the one it last drew (live/scene_redraw.h).
  std::uint64_t texturesRevision() const { return texturesRevision_; }

 private:
  SceneSession(SceneFiles files, ImageLoader loadImage, FileReader shaderReader);
  SceneFiles files_;
  ImageLoader loadImage_;
  ShaderSession shaders_;
  render::GpuMesh plane_;
  render::GpuMesh teapot_;
  render::SceneTextures textures_;
  int planeQuads_ = 0;
  std::uint64_t texturesRevision_ = 0;
};

}  // namespace ps::live
