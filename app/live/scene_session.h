#pragma once
// Everything a frame needs that comes from files or is built once: the
// built-in meshes (and an OBJ file's), the two textures and the shader session. The window and the
// headless renderer both load their scene through here.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "base/result.h"
#include "base/scene_state.h"
#include "live/shader_session.h"
#include "live/user_textures.h"
#include "uniforms/preset.h"
#include "render/gpu_mesh.h"
#include "base/image.h"
#include "render/scene_textures.h"

namespace ps::live {

using MeshKind = ps::MeshKind;  // the scene value's (base/scene_state.h)
enum class TextureSlot { NormalMap, LightProbe };

struct SceneFiles {
  std::filesystem::path vertex;
  std::filesystem::path fragment;
  std::filesystem::path lightProbe;
  std::filesystem::path normalMap;
  std::filesystem::path mesh = {};  // a Wavefront OBJ file; empty: none
};

struct SceneConfig {
  SceneFiles files;
  int planeQuads = 256;
  FileReader shaderReader = {};  // empty: the usual one (ProgramSources::read)
  bool fitMesh = true;  // the OBJ file (files.mesh) is centred and scaled to the plane's size
  // False: a texture slot starts empty instead of with its @texture default.
  // A render from an image's record binds exactly the images the record
  // names, and reads no file the record does not.
  bool textureDefaults = true;
};

class SceneSession {
 public:
  // Fails, in words, when an image is missing or unreadable. The shaders are
  // built too, but a failed build is not a failure here: see shaders().
  static Result<SceneSession> load(const SceneConfig& config, ImageLoader loadImage);

  // The built-in mesh of that kind; for MeshKind::Obj the OBJ file's (the
  // plane until one has loaded).
  const render::GpuMesh& mesh(MeshKind kind) const;
  const render::SceneTextures& textures() const { return textures_; }
  ShaderSession& shaders() { return shaders_; }
  const ShaderSession& shaders() const { return shaders_; }
  const SceneFiles& files() const { return files_; }
  // The plane's tessellation, quads per side, as loaded.
  int planeQuads() const { return planeQuads_; }

  // The OBJ file (files().mesh) read again, or another one read in its
  // place; on failure the old mesh and file stay and the message says why
  // ("boat.obj:12: ..."). What the file lacks (uvs, say) is in meshWarnings().
  Status reloadMesh();
  Status setMeshFile(const std::filesystem::path& file);
  bool hasObjMesh() const { return objLoaded_; }
  bool fitsMesh() const { return fitMesh_; }
  const std::vector<std::string>& meshWarnings() const { return meshWarnings_; }
  // Grows with every OBJ mesh loaded, like texturesRevision().
  std::uint64_t meshRevision() const { return meshRevision_; }

  // Reads the image again; on failure the old texture stays and the message
  // says why.
  Status reloadTexture(TextureSlot slot);
  const std::filesystem::path& texturePath(TextureSlot slot) const;
  // Loads another file into a slot; on failure the old file and texture stay.
  Status setTextureFile(TextureSlot slot, const std::filesystem::path& file);
  // Grows with every image loaded into a slot: the window compares it with
  // the one it last drew (live/scene_redraw.h).
  std::uint64_t texturesRevision() const { return texturesRevision_; }

  // The shader's own sampler2D slots (live/user_textures.h). After every
  // build of shaders() the slots follow the uniform table: load() and the
  // LiveReloader call syncUserTextures, which returns the errors of the
  // @texture defaults it loaded.
  std::vector<std::string> syncUserTextures();
  // Binds an image to a sampler2D uniform; fails in words when the name is
  // no texture slot of this shader or the file does not load (the slot then
  // keeps what it showed).
  Status bindUserTexture(const std::string& uniform, const std::filesystem::path& file);
  void clearUserTexture(const std::string& uniform);
  Status reloadUserTexture(const std::string& uniform);
  const UserTextures& userTextures() const { return userTextures_; }
  // Why each slot of the table that names a file has no good image now, one
  // line each ("wood: cannot read wood.png: ..."); empty when all loaded.
  std::vector<std::string> userTextureErrors() const;
  // The slots of the table that show an image, with each file's hash now:
  // what a preset saves.
  std::vector<TextureChoice> textureChoices() const;

 private:
  void refreshUserBindings();

  SceneSession(SceneFiles files, ImageLoader loadImage, FileReader shaderReader);
  SceneFiles files_;
  ImageLoader loadImage_;
  ShaderSession shaders_;
  std::array<render::GpuMesh, 6> builtIn_;  // in builtInMeshes() order
  render::GpuMesh obj_;
  bool objLoaded_ = false;
  bool fitMesh_ = true;
  std::vector<std::string> meshWarnings_;
  std::uint64_t meshRevision_ = 0;
  render::SceneTextures textures_;
  UserTextures userTextures_;
  int planeQuads_ = 0;
  std::uint64_t texturesRevision_ = 0;
};

}  // namespace ps::live
