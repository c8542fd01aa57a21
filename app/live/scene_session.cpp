#include "live/scene_session.h"

#include <algorithm>

#include "base/mesh_kind.h"
#include "live/mesh_file.h"
#include "render/plane.h"
#include "render/shapes.h"
#include "render/teapot.h"
#include "watch/content_hash.h"

namespace ps::live {

SceneSession::SceneSession(SceneFiles files, TextureReaders readers, FileReader shaderReader,
                           DriverLogMemory* driverLogs)
    : files_(std::move(files)),
      shaders_({files_.vertex, files_.fragment, std::move(shaderReader), {}, driverLogs}),
      textures_(readers),
      userTextures_(readers.load) {}

Result<SceneSession> SceneSession::load(const SceneConfig& config, ImageLoader loadImage) {
  SceneSession s(config.files, {std::move(loadImage), config.checkImage, config.streamTextures}, config.shaderReader,
                 config.driverLogs);
  for (TextureSlot slot : {TextureSlot::NormalMap, TextureSlot::LightProbe}) {
    if (auto checked = s.textures_.checkAtStart(slot, s.texturePath(slot)); !checked) return Error{checked.error()};
  }
  // The plane is what most scenes draw; the other meshes are built when
  // first drawn (mesh()), so a start pays for none it does not draw.
  s.builtIn_[0] = render::GpuMesh::upload(render::makePlane(config.planeQuads));
  s.planeQuads_ = config.planeQuads;
  s.fitMesh_ = config.fitMesh;
  s.userTextures_.useDefaults(config.textureDefaults);
  if (!s.files_.mesh.empty())
    if (auto loaded = s.reloadMesh(); !loaded) return Error{loaded.error()};
  s.shaders_.reload("start");
  (void)s.syncUserTextures();  // a default that did not load is in userTextureErrors()
  // Read at once, a sampled image that fails is as fatal as a missing one;
  // streamed, its failure reaches updateTextures().
  if (!s.textures_.streamed()) {
    for (const auto& event : s.updateTextures())
      if (!event.status) return Error{event.status.error()};
  } else {
    s.textures_.programChanged(s.shaders_.program(), s.texturePaths());
    s.texturesFor_ = {s.shaders_.buildCount(), s.shaders_.state() == ProgramState::Fallback};
  }
  return s;
}

std::vector<TextureEvent> SceneSession::updateTextures() {
  const std::pair<std::uint64_t, bool> build{shaders_.buildCount(), shaders_.state() == ProgramState::Fallback};
  if (build != texturesFor_) {
    texturesFor_ = build;
    textures_.programChanged(shaders_.program(), texturePaths());
  }
  return textures_.takeEvents();
}

std::vector<TextureEvent> SceneSession::finishTextures() {
  auto events = updateTextures();
  textures_.finishReads();
  for (auto& e : textures_.takeEvents()) events.push_back(std::move(e));
  return events;
}

Status SceneSession::reloadMesh() {
  auto loaded = loadObjFile(files_.mesh, {fitMesh_, {}});
  if (!loaded) return Error{loaded.error()};
  obj_ = render::GpuMesh::upload(loaded->mesh);
  objLoaded_ = true;
  meshWarnings_ = std::move(loaded->warnings);
  ++meshRevision_;
  return {};
}

Status SceneSession::setMeshFile(const std::filesystem::path& file) {
  const auto previous = files_.mesh;
  files_.mesh = file;
  if (auto loaded = reloadMesh(); !loaded) {
    files_.mesh = previous;
    return loaded;
  }
  return {};
}

const render::GpuMesh& SceneSession::mesh(MeshKind kind) const {
  if (kind == MeshKind::Obj) return objLoaded_ ? obj_ : *builtIn_[0];
  const auto& kinds = builtInMeshes();
  const auto it = std::find(kinds.begin(), kinds.end(), kind);
  if (it == kinds.end()) return *builtIn_[0];
  auto& slot = builtIn_[std::size_t(it - kinds.begin())];
  if (!slot) slot = render::GpuMesh::upload(builtInData(kind));
  return *slot;
}

render::MeshData SceneSession::builtInData(MeshKind kind) const {
  switch (kind) {
    case MeshKind::Teapot: {
      // Compiled in and checked by the unit tests; the plane if it ever fails.
      auto teapot = render::makeTeapot();
      return teapot ? std::move(*teapot) : render::makePlane(planeQuads_);
    }
    case MeshKind::Quad: return render::makeQuad();
    case MeshKind::Sphere: return render::makeSphere();
    case MeshKind::Cube: return render::makeCube();
    case MeshKind::Torus: return render::makeTorus();
    default: return render::makePlane(planeQuads_);
  }
}

Status SceneSession::reloadTexture(TextureSlot slot) { return textures_.fileChanged(slot, texturePath(slot)); }

Status SceneSession::setTextureFile(TextureSlot slot, const std::filesystem::path& file) {
  if (auto replaced = textures_.replaceFile(slot, file); !replaced) return replaced;
  (slot == TextureSlot::NormalMap ? files_.normalMap : files_.lightProbe) = file;
  return {};
}

void SceneSession::refreshUserBindings() {
  textures_.setUserBindings(userTextures_.bindings(shaders_.uniforms()));
}

std::vector<std::string> SceneSession::syncUserTextures() {
  auto errors = userTextures_.sync(shaders_.uniforms());
  refreshUserBindings();
  return errors;
}

Status SceneSession::bindUserTexture(const std::string& uniform, const std::filesystem::path& file) {
  const UniformEntry* e = shaders_.uniforms().find(uniform);
  if (e == nullptr) return fail("no uniform named '" + uniform + "' in this shader");
  if (e->appFed && e->typeName == "sampler2D")
    return fail(uniform + " is the app's sampler: its image is the " +
                (uniform == "normalMap" ? std::string("NORMALMAP argument") : std::string("LIGHTPROBE argument")) +
                " (the Textures section in the window)");
  if (!isTextureSlot(*e))
    return fail(uniform + " is a " + describeType(*e) + ", not a sampler2D: only a sampler2D takes an image file");
  auto bound = userTextures_.bind(uniform, file);
  refreshUserBindings();
  return bound;
}

void SceneSession::clearUserTexture(const std::string& uniform) {
  userTextures_.clear(uniform);
  refreshUserBindings();
}

Status SceneSession::reloadUserTexture(const std::string& uniform) {
  auto loaded = userTextures_.reload(uniform);
  refreshUserBindings();
  return loaded;
}

std::vector<std::string> SceneSession::userTextureErrors() const {
  std::vector<std::string> out;
  for (const UniformEntry& e : shaders_.uniforms().entries()) {
    if (!isTextureSlot(e)) continue;
    const UserTexture* slot = userTextures_.find(e.name);
    if (slot != nullptr && !slot->error.empty()) out.push_back(slot->error);
  }
  return out;
}

std::vector<TextureChoice> SceneSession::textureChoices() const {
  std::vector<TextureChoice> out;
  for (const UniformEntry& e : shaders_.uniforms().entries()) {
    const UserTexture* slot = isTextureSlot(e) ? userTextures_.find(e.name) : nullptr;
    if (slot != nullptr && !slot->file.empty()) out.push_back({e.name, slot->file, fileHashText(slot->file)});
  }
  return out;
}

const std::filesystem::path& SceneSession::texturePath(TextureSlot slot) const {
  return slot == TextureSlot::NormalMap ? files_.normalMap : files_.lightProbe;
}

}  // namespace ps::live
