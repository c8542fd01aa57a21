#include <cstdio>
#include <cstdlib>

#include "base/mesh_kind.h"
#include "scene/json_reader.h"
#include "scene/scene_file.h"

namespace ps::scene {

namespace fs = std::filesystem;

namespace {

// The shortest decimal that reads back as the same float, so a saved scene
// says 0.3 and not 0.30000001192092896.
double shortest(float f) {
  char buffer[48];
  for (int precision = 1; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(f));
    const double d = std::strtod(buffer, nullptr);
    if (float(d) == f) return d;
  }
  return double(f);
}

json vec3(const glm::vec3& v) { return json::array({shortest(v.x), shortest(v.y), shortest(v.z)}); }

std::string pathText(const fs::path& file, const fs::path& folder) {
  const fs::path rel = file.lexically_relative(folder);
  return rel.empty() ? file.generic_string() : rel.generic_string();
}

json objectJson(const SceneObject& o, const fs::path& folder) {
  json out = {{"name", o.name}};
  out["mesh"] = o.mesh == MeshKind::Obj ? pathText(o.meshFile, folder) : std::string(meshName(o.mesh));
  if (o.mesh == MeshKind::Obj && !o.fitMesh) out["fit"] = false;
  out["transform"] = {{"translate", vec3(o.transform.translate)},
                      {"rotate", vec3(o.transform.rotateDegrees)},
                      {"scale", vec3(o.transform.scale)}};
  out["vert"] = pathText(o.vertex, folder);
  out["frag"] = pathText(o.fragment, folder);
  if (!o.normalMap.empty()) out["normalMap"] = pathText(o.normalMap, folder);
  if (!o.floatOn.empty()) out["floatOn"] = o.floatOn;
  if (!o.textures.empty()) {
    json textures = json::object();
    for (const TextureBinding& t : o.textures) textures[t.uniform] = pathText(t.file, folder);
    out["textures"] = std::move(textures);
  }
  json uniforms = json::parse(o.uniforms, nullptr, false);
  if (uniforms.is_object() && !uniforms.empty()) out["uniforms"] = std::move(uniforms);
  return out;
}

}  // namespace

std::string sceneFileJson(const SceneFile& scene) {
  const fs::path folder = scene.path.parent_path();
  json out = {{"format", 1}};
  const SceneCamera& c = scene.camera;
  out["camera"] = {{"target", vec3(c.target)},          {"distance", shortest(c.distance)},
                   {"yaw", shortest(c.yawDegrees)},     {"pitch", shortest(c.pitchDegrees)},
                   {"fov", shortest(c.fovDegrees)},     {"near", shortest(c.nearPlane)},
                   {"far", shortest(c.farPlane)}};
  json light = json::object();
  if (scene.light.position) light["position"] = vec3(*scene.light.position);
  if (scene.light.ambient) light["ambient"] = vec3(*scene.light.ambient);
  if (scene.light.diffuse) light["diffuse"] = vec3(*scene.light.diffuse);
  if (scene.light.specular) light["specular"] = vec3(*scene.light.specular);
  if (!light.empty()) out["light"] = std::move(light);
  json environment = json::object();
  if (!scene.lightProbe.empty()) environment["probe"] = pathText(scene.lightProbe, folder);
  if (!scene.normalMap.empty()) environment["normalMap"] = pathText(scene.normalMap, folder);
  if (!environment.empty()) out["environment"] = std::move(environment);
  if (scene.planeQuads != SceneFile{}.planeQuads) out["planeQuads"] = scene.planeQuads;
  json objects = json::array();
  for (const SceneObject& o : scene.objects) objects.push_back(objectJson(o, folder));
  out["objects"] = std::move(objects);
  return out.dump(2) + "\n";
}

}  // namespace ps::scene
