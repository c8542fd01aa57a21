#include <algorithm>
#include <system_error>

#include "export/scene_record.h"
#include "uniforms/preset.h"

// What a session draws, as a record: its files with their hashes and its
// uniform values (scene_record.cpp turns records into JSON and back).
namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

fs::path absoluteNormal(const fs::path& file) {
  std::error_code ec;
  fs::path out = fs::absolute(file, ec);
  return (ec ? file : out).lexically_normal();
}

}  // namespace

std::optional<std::pair<std::size_t, std::string>> objectRoleOf(std::string_view role) {
  constexpr std::string_view prefix = "objects[";
  if (!role.starts_with(prefix)) return std::nullopt;
  const std::size_t close = role.find("] ");
  if (close == std::string_view::npos || close == prefix.size() || close > prefix.size() + 4) return std::nullopt;
  std::size_t index = 0;
  for (std::size_t i = prefix.size(); i < close; ++i) {
    if (role[i] < '0' || role[i] > '9') return std::nullopt;
    index = index * 10 + std::size_t(role[i] - '0');
  }
  return std::pair{index, std::string(role.substr(close + 2))};
}

namespace {

void recordEnvironment(const live::SceneSession& session, SceneRecord& record) {
  const fs::path& probe = session.texturePath(live::TextureSlot::LightProbe);
  if (!probe.empty()) record.files.push_back(recordFile("light probe", absoluteNormal(probe)));
  const fs::path& normalMap = session.texturePath(live::TextureSlot::NormalMap);
  if (!normalMap.empty()) record.files.push_back(recordFile("normal map", absoluteNormal(normalMap)));
}

// One session's files under role names that start with `prefix`; with
// the environment's images after the shaders where `environment` says.
void recordSessionFiles(const live::SceneSession& session, MeshKind mesh, const std::string& prefix,
                        bool environment, SceneRecord& record) {
  const fs::path vertex = absoluteNormal(session.files().vertex);
  const fs::path fragment = absoluteNormal(session.files().fragment);
  record.files.push_back(recordFile(prefix + "vertex shader", vertex));
  record.files.push_back(recordFile(prefix + "fragment shader", fragment));
  std::vector<fs::path> seen{vertex, fragment};
  for (const fs::path& dependency : session.shaders().dependencies()) {
    const fs::path file = absoluteNormal(dependency);
    if (std::find(seen.begin(), seen.end(), file) != seen.end()) continue;
    seen.push_back(file);
    record.files.push_back(recordFile(prefix + "include", file));
  }
  if (environment) recordEnvironment(session, record);
  // The OBJ file, when the scene draws one: like the shaders, it is what the
  // picture was made from.
  if (mesh == MeshKind::Obj && !session.files().mesh.empty())
    record.files.push_back(recordFile(prefix + "mesh", absoluteNormal(session.files().mesh)));
  // The images in the shader's own texture slots, in the panel's order.
  for (const live::UniformEntry& e : session.shaders().uniforms().entries()) {
    const live::UserTexture* slot = live::isTextureSlot(e) ? session.userTextures().find(e.name) : nullptr;
    if (slot != nullptr && !slot->file.empty() && slot->texture)
      record.files.push_back(recordFile(prefix + "texture " + e.name, absoluteNormal(slot->file)));
  }
}

// A scene file's picture: the file, the probe they share, and each
// object's files (its normal map among them: it may be its own) and values.
void recordObjects(const live::SceneObjects& objects, SceneRecord& record) {
  record.files.push_back(recordFile("scene", absoluteNormal(objects.scene().path)));
  const fs::path& probe = objects.objects().front()->session.texturePath(live::TextureSlot::LightProbe);
  if (!probe.empty()) record.files.push_back(recordFile("light probe", absoluteNormal(probe)));
  for (std::size_t i = 0; i < objects.objects().size(); ++i) {
    const live::ObjectSession& o = *objects.objects()[i];
    const std::string prefix = "objects[" + std::to_string(i) + "] ";
    recordSessionFiles(o.session, o.mesh, prefix, false, record);
    const fs::path& normalMap = o.session.texturePath(live::TextureSlot::NormalMap);
    if (!normalMap.empty()) record.files.push_back(recordFile(prefix + "normal map", absoluteNormal(normalMap)));
    record.objects.push_back({o.name, live::presetJson(o.session.shaders().uniforms())});
  }
}

}  // namespace

SceneRecord captureScene(const live::SceneSession& session, std::string program, const SceneState& scene,
                         const OutputSpec& output, const live::SceneObjects* objects) {
  SceneRecord record;
  record.program = std::move(program);
  if (objects != nullptr && !objects->objects().empty()) {
    recordObjects(*objects, record);
    record.uniforms = record.objects.front().uniforms;
    record.scene = scene;
    record.scene.mesh = objects->objects().front()->mesh;
    record.scene.planeQuads = session.planeQuads();
    record.scene.fitMesh = session.fitsMesh();
    record.output = output;
    return record;
  }
  recordSessionFiles(session, scene.mesh, "", true, record);
  record.uniforms = live::presetJson(session.shaders().uniforms());
  record.scene = scene;
  // The plane drawn is the session's, whatever the caller thought it was.
  record.scene.planeQuads = session.planeQuads();
  record.scene.fitMesh = session.fitsMesh();
  record.output = output;
  return record;
}

}  // namespace ps::exporting
