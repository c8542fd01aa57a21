#include "live/scene_session.h"

#include <algorithm>

#include "base/mesh_kind.h"
#include "live/mesh_file.h"
#include "render/plane.h"
#include "render/shapes.h"
#include "render/teapot.h"
#include "watch/content_hash.h"

namespace ps::live {

namespace {

Result<gl::Texture2D> loadTexture(const ImageLoader& loadImage, const std::filesystem::path& path, GLenum wrap) {
  auto image = loadImage(path);
  if (!image) return Error{image.error()};
  if (image->empty()) return fail(path.string() + ": the image is empty");
  return render::uploadTexture(*image, wrap);
}

GLenum wrapFor(TextureSlot slot) { return slot == TextureSlot::NormalMap ? GL_REPEAT : GL_CLAMP_TO_EDGE; }

}  // namespace

SceneSession::SceneSession(SceneFiles files, ImageLoader loadImage, FileReader shaderReader)
    : files_(std::move(files)),
      loadImage_(std::move(loadImage)),
      shaders_({files_.vertex, files_.fragment, std::move(shaderReader)}),
      userTextures_(loadImage_) {}

Result<SceneSession> SceneSession::load(const SceneConfig& config, ImageLoader loadImage) {
  SceneSession s(config.files, std::move(loadImage), config.shaderReader);
  for (TextureSlot slot : {TextureSlot::NormalMap, TextureSlot::LightProbe}) {
    if (auto loaded = s.reloadTexture(slot); !loaded) return Error{loaded.error()};
  }
  auto teapot = render::makeTeapot();
  if (!teapot) return Error{teapot.error()};
  const auto upload = [&](MeshKind kind, const render::MeshData& data) {
    const auto& kinds = builtInMeshes();
    s.builtIn_[std::size_t(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin())] = render::GpuMesh::upload(data);
  };
  upload(MeshKind::Plane, render::makePlane(config.planeQuads));
  s.planeQuads_ = config.planeQuads;
  upload(MeshKind::Teapot, *teapot);
  upload(MeshKind::Quad, render::makeQuad());
  upload(MeshKind::Sphere, render::makeSphere());
  upload(MeshKind::Cube, render::makeCube());
  upload(MeshKind::Torus, render::makeTorus());
  s.fitMesh_ = config.fitMesh;
  s.userTextures_.useDefaults(config.textureDefaults);
  if (!s.files_.mesh.empty())
    if (auto loaded = s.reloadMesh(); !loaded) return Error{loaded.error()};
  s.shaders_.reload("start");
  (void)s.syncUserTextures();  // a default that did not load is in userTextureErrors()
  return s;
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
  if (kind == MeshKind::Obj) return objLoaded_ ? obj_ : builtIn_[0];
  const auto& kinds = builtInMeshes();
  const auto it = std::find(kinds.begin(), kinds.end(), kind);
  return it == kinds.end() ? builtIn_[0] : builtIn_[std::size_t(it - kinds.begin())];
}

Status SceneSession::reloadTexture(TextureSlot slot) {
  auto texture = loadTexture(loadImage_, texturePath(slot), wrapFor(slot));
  if (!texture) return Error{texture.error()};
  (slot == TextureSlot::NormalMap ? textures_.normalMap : textures_.lightProbe) = std::move(*texture);
  ++texturesRevision_;
  return {};
}

Status SceneSession::setTextureFile(TextureSlot slot, const std::filesystem::path& file) {
  auto& path = slot == TextureSlot::NormalMap ? files_.normalMap : files_.lightProbe;
  const auto previous = path;
  path = file;
  if (auto loaded = reloadTexture(slot); !loaded) {
    path = previous;
    return loaded;
  }
  return {};
}

void SceneSession::refreshUserBindings() {
  textures_.user = userTextures_.bindings(shaders_.uniforms());
  ++texturesRevision_;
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
