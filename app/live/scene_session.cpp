#include "live/scene_session.h"

#include "render/plane.h"
#include "render/teapot.h"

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
      shaders_({files_.vertex, files_.fragment, std::move(shaderReader)}) {}

Result<SceneSession> SceneSession::load(const SceneConfig& config, ImageLoader loadImage) {
  SceneSession s(config.files, std::move(loadImage), config.shaderReader);
  for (TextureSlot slot : {TextureSlot::NormalMap, TextureSlot::LightProbe}) {
    if (auto loaded = s.reloadTexture(slot); !loaded) return Error{loaded.error()};
  }
  auto teapot = render::makeTeapot();
  if (!teapot) return Error{teapot.error()};
  s.plane_ = render::GpuMesh::upload(render::makePlane(config.planeQuads));
  s.planeQuads_ = config.planeQuads;
  s.teapot_ = render::GpuMesh::upload(*teapot);
  s.shaders_.reload("start");
  return s;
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

const std::filesystem::path& SceneSession::texturePath(TextureSlot slot) const {
  return slot == TextureSlot::NormalMap ? files_.normalMap : files_.lightProbe;
}

}  // namespace ps::live
