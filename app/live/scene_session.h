#pragma once
// Everything a frame needs that comes from files or is built once: the
// built-in meshes (and an OBJ file's), the two textures and the shader session. The window and the
// headless renderer both load their scene through here.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "base/result.h"
#include "base/scene_state.h"
#include "live/shader_session.h"
#include "live/user_textures.h"
#include "uniforms/preset.h"
#include "render/gpu_mesh.h"
#include "base/image.h"
#include "live/texture_loader.h"
#include "render/scene_textures.h"

namespace ps::live {

using MeshKind = ps::MeshKind;  // the scene value's (base/scene_state.h)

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
  DriverLogMemory* driverLogs = nullptr;  // ProgramSources::driverLogs
  bool fitMesh = true;  // the OBJ file (files.mesh) is centred and scaled to the plane's size
  // False: a texture slot starts empty instead of with its @texture default.
  // A render from an image's record binds exactly the images the record
  // names, and reads no file the record does not.
  bool textureDefaults = true;
  // The cheap check of an image nothing samples (app/io's checkImage);
  // empty: such a file is decoded to check it.
  ImageChecker checkImage = {};
  // Set: images are decoded on a worker thread and this runs there when one
  // is ready (the window); unset: they are read when needed, on this thread.
  std::optional<std::function<void()>> streamTextures = std::nullopt;
};

class SceneSession {
 public:
  // Fails, in words, when an image is missing or unreadable. The shaders are
  // built too, but a failed build is not a failure here: see shaders().
  // Images are decoded only when the program samples them (TextureLoader);
  // the others are checked (header, sizes). Streamed, the images are only
  // looked for here, and every read and its failure comes later, through
  // updateTextures().
  static Result<SceneSession> load(const SceneConfig& config, ImageLoader loadImage);

  // The built-in mesh of that kind, built on the first call for it (needs
  // the context); for MeshKind::Obj the OBJ file's (the plane until one has
  // loaded).
  const render::GpuMesh& mesh(MeshKind kind) const;
  // The textures to bind: an image, or its slot's placeholder.
  const render::SceneTextures& textures() const { return textures_.textures(); }
  TextureState textureState(TextureSlot slot) const { return textures_.state(slot); }
  // Call once per frame on the render thread (LiveReloader::poll does):
  // reads what a newly built program samples, uploads what the worker
  // decoded, and returns what finished since the last call.
  std::vector<TextureEvent> updateTextures();
  // Waits for the images being decoded and uploads them (an export does
  // this first); returns as updateTextures().
  std::vector<TextureEvent> finishTextures();
  // Streamed: decoded images larger than `texels` wait, not uploaded
  // (TextureLoader::holdUploadsAbove).
  void holdTextureUploadsAbove(std::size_t texels) { textures_.holdUploadsAbove(texels); }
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

  // The slot's file changed: read again if sampled (on failure the old
  // texture stays and the message says why; streamed, the read is queued),
  // else checked.
  Status reloadTexture(TextureSlot slot);
  const std::filesystem::path& texturePath(TextureSlot slot) const;
  // Loads another file into a slot; on failure the old file and texture stay.
  // Streamed, only the check is done here: a decode that fails later keeps
  // the old texture and the new file.
  Status setTextureFile(TextureSlot slot, const std::filesystem::path& file);
  // Grows with every image loaded into a slot: the window compares it with
  // the one it last drew (live/scene_redraw.h).
  std::uint64_t texturesRevision() const { return textures_.revision(); }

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

  SceneSession(SceneFiles files, TextureReaders readers, FileReader shaderReader, DriverLogMemory* driverLogs);
  std::array<std::filesystem::path, 2> texturePaths() const { return {files_.normalMap, files_.lightProbe}; }
  SceneFiles files_;
  ShaderSession shaders_;
  render::MeshData builtInData(MeshKind kind) const;
  // In builtInMeshes() order, the plane first; the others made by mesh().
  mutable std::array<std::optional<render::GpuMesh>, 6> builtIn_;
  render::GpuMesh obj_;
  bool objLoaded_ = false;
  bool fitMesh_ = true;
  std::vector<std::string> meshWarnings_;
  std::uint64_t meshRevision_ = 0;
  TextureLoader textures_;
  // The build the textures were last matched to (builds, fallback or not).
  std::pair<std::uint64_t, bool> texturesFor_{0, false};
  UserTextures userTextures_;
  int planeQuads_ = 0;
};

}  // namespace ps::live
