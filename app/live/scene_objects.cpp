#include "live/scene_objects.h"

#include <algorithm>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "render/water_waves.h"
#include "uniforms/preset.h"

namespace ps::live {

namespace {

std::string objectWhere(const scene::SceneFile& scene, std::size_t i) {
  return scene.path.string() + ": objects[" + std::to_string(i) + "] '" + scene.objects[i].name + "'";
}

// The scene's light as preset JSON, only with the uniforms this table has:
// a shader that draws without light is no mistake.
std::string lightJson(const scene::SceneLight& light, const UniformTable& table) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  const auto put = [&](const char* name, const std::optional<glm::vec3>& v) {
    if (v && table.find(name) != nullptr) out[name] = {v->x, v->y, v->z};
  };
  put("lightPosition", light.position);
  put("lightAmbient", light.ambient);
  put("lightDiffuse", light.diffuse);
  put("lightSpecular", light.specular);
  return out.dump();
}

const RecordedObject* recordedFor(const std::vector<RecordedObject>& recorded, const std::string& name) {
  for (const RecordedObject& r : recorded)
    if (r.name == name) return &r;
  return nullptr;
}

}  // namespace

Result<SceneObjects> SceneObjects::load(const scene::SceneFile& scene, const SceneConfig& shared,
                                        const ImageLoader& loadImage) {
  SceneObjects out(scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& o = scene.objects[i];
    SceneConfig config = shared;
    config.files.vertex = o.vertex;
    config.files.fragment = o.fragment;
    config.files.mesh = o.mesh == MeshKind::Obj ? o.meshFile : std::filesystem::path();
    if (!scene.lightProbe.empty()) config.files.lightProbe = scene.lightProbe;
    if (!scene.normalMap.empty()) config.files.normalMap = scene.normalMap;
    if (!o.normalMap.empty()) config.files.normalMap = o.normalMap;
    config.planeQuads = scene.planeQuads;
    config.fitMesh = o.fitMesh;
    const std::string where = objectWhere(scene, i);
    auto session = SceneSession::load(config, loadImage);
    if (!session) return fail(where + ": " + session.error());
    out.objects_.push_back(std::make_unique<ObjectSession>(
        ObjectSession{o.name, where, o.mesh, scene::modelMatrix(o.transform), std::move(*session)}));
  }
  return out;
}

std::vector<std::string> SceneObjects::applySceneValues(const std::vector<RecordedObject>& recorded) {
  std::vector<std::string> problems;
  const auto add = [&](const std::vector<std::string>& more) { problems.insert(problems.end(), more.begin(), more.end()); };
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    ObjectSession& object = *objects_[i];
    const scene::SceneObject& file = scene_.objects[i];
    UniformTable& table = object.session.shaders().uniforms();
    add(applyPresetJson(lightJson(scene_.light, table), object.where + " light", table).problems);
    const RecordedObject* record = recordedFor(recorded, object.name);
    if (record != nullptr) {
      add(applyPresetJson(record->uniforms, object.where + " (recorded uniforms)", table).problems);
      for (const TextureChoice& t : record->textures)
        if (auto bound = object.session.bindUserTexture(t.uniform, t.file); !bound)
          problems.push_back(object.where + ": " + bound.error());
      continue;
    }
    add(applyPresetJson(file.uniforms, object.where + " uniforms", table).problems);
    for (const scene::TextureBinding& t : file.textures)
      if (auto bound = object.session.bindUserTexture(t.uniform, t.file); !bound)
        problems.push_back(object.where + " textures." + t.uniform + ": " + bound.error());
  }
  return problems;
}

std::vector<render::ObjectDraw> SceneObjects::drawsAfterFirst(float time, std::optional<int> frame) const {
  std::vector<render::ObjectDraw> out;
  for (std::size_t i = 1; i < objects_.size(); ++i) {
    SceneSession& s = objects_[i]->session;
    render::UniformHook hook;
    if (s.shaders().state() != ProgramState::Fallback) {
      const UniformTable& table = s.shaders().uniforms();
      hook = [&table](const gl::Program& p) { table.apply(p); };
    }
    out.push_back({s.shaders().program(), s.mesh(objects_[i]->mesh), s.textures(), modelAt(i, time),
                   frame ? *frame : s.shaders().nextFrame(), std::move(hook)});
  }
  return out;
}

namespace {

// The table's values as preset JSON, less each light uniform whose value is
// still the scene light's.
std::string ownUniforms(const UniformTable& table, const scene::SceneLight& light) {
  // Without textures: a slot's image is the object's "textures", not a value.
  auto json = nlohmann::ordered_json::parse(presetJson(table));
  const auto drop = [&](const char* name, const std::optional<glm::vec3>& v) {
    const UniformEntry* e = table.find(name);
    if (!v || e == nullptr || e->value.size() != 3) return;
    if (float(e->value[0]) == v->x && float(e->value[1]) == v->y && float(e->value[2]) == v->z) json.erase(name);
  };
  drop("lightPosition", light.position);
  drop("lightAmbient", light.ambient);
  drop("lightDiffuse", light.diffuse);
  drop("lightSpecular", light.specular);
  return json.dump();
}

}  // namespace

scene::SceneFile SceneObjects::currentFile(const scene::SceneCamera& camera) const {
  scene::SceneFile out = scene_;
  out.camera = camera;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectSession& object = *objects_[i];
    scene::SceneObject& o = out.objects[i];
    const SceneSession& s = object.session;
    o.vertex = s.shaders().sources().vertex;
    o.fragment = s.shaders().sources().fragment;
    o.mesh = object.mesh;
    o.meshFile = object.mesh == MeshKind::Obj ? s.files().mesh : std::filesystem::path();
    o.textures.clear();
    for (const TextureChoice& t : s.textureChoices()) o.textures.push_back({t.uniform, t.file});
    o.uniforms = ownUniforms(s.shaders().uniforms(), scene_.light);
  }
  return out;
}

glm::mat4 SceneObjects::modelAt(std::size_t i, float time) const {
  const ObjectSession& object = *objects_[i];
  const std::string& on = scene_.objects[i].floatOn;
  if (on.empty()) return object.model;
  for (const auto& water : objects_) {
    if (water->name != on) continue;
    const UniformTable& table = water->session.shaders().uniforms();
    const auto value = [&table](const char* name) -> std::optional<double> {
      const UniformEntry* e = table.find(name);
      if (e == nullptr || e->value.empty()) return std::nullopt;
      return e->value[0];
    };
    const auto amplitude = value("heightAmplitude"), frequency = value("heightFrequency");
    const auto wind = value("windAngle"), choppiness = value("choppiness");
    // water.vert's waves, or none: displacement.vert's are another surface.
    if (!amplitude || !frequency || !wind || !choppiness) return object.model;
    const render::WaterSettings s{*amplitude, *frequency, double(time), *wind, *choppiness};
    // Meshes are made or fitted to the plane's size (1 from the centre to
    // a side), so the object's largest scale is about its half-length; in
    // the water's units, over the water's own scale.
    const auto largest = [](const glm::mat4& m) {
      return std::max({glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2]))});
    };
    const double footprint = 0.8 * largest(object.model) / largest(water->model);
    return glm::mat4(render::floatingModel(glm::dmat4(object.model), glm::dmat4(water->model), s, footprint));
  }
  return object.model;
}

}  // namespace ps::live
