#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "base/mesh_kind.h"
#include "scene/json_reader.h"
#include "scene/scene_file.h"

namespace ps::scene {

namespace fs = std::filesystem;

namespace {

fs::path resolved(const fs::path& folder, const std::string& name) {
  const fs::path p(name);
  return (p.is_absolute() ? p : folder / p).lexically_normal();
}

// "3:14" (line, column) of a byte offset, for JSON syntax errors.
std::string placeOf(std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    column = text[i] == '\n' ? 1 : column + 1;
    line += text[i] == '\n' ? 1 : 0;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

void readCamera(JsonReader& top, SceneFile& scene) {
  const json* camera = top.object("camera");
  if (camera == nullptr) return;
  JsonReader r = top.nested(*camera, "camera");
  r.onlyFields({"target", "distance", "yaw", "pitch", "fov", "near", "far"});
  SceneCamera& c = scene.camera;
  r.read("target", c.target);
  r.read("distance", c.distance);
  r.read("yaw", c.yawDegrees);
  r.read("pitch", c.pitchDegrees);
  r.read("fov", c.fovDegrees);
  r.read("near", c.nearPlane);
  r.read("far", c.farPlane);
  if (!(c.distance > 0.0f && c.distance <= 50.0f))
    r.problem("distance", "is " + std::to_string(c.distance) + "; it is above 0 and at most 50");
  if (!(c.pitchDegrees >= -88.0f && c.pitchDegrees <= 88.0f)) r.problem("pitch", "is not within -88 to 88 degrees");
  if (!(c.fovDegrees > 1.0f && c.fovDegrees < 179.0f)) r.problem("fov", "is not between 1 and 179 degrees");
  if (!(c.nearPlane > 0.0f && c.farPlane > c.nearPlane)) r.problem("near", "the near and far planes are not 0 < near < far");
}

void readLight(JsonReader& top, SceneFile& scene) {
  const json* light = top.object("light");
  if (light == nullptr) return;
  JsonReader r = top.nested(*light, "light");
  r.onlyFields({"position", "ambient", "diffuse", "specular"});
  const auto field = [&](const char* name, std::optional<glm::vec3>& out) {
    if (r.find(name) == nullptr) return;
    glm::vec3 v{0.0f};
    r.read(name, v);
    out = v;
  };
  field("position", scene.light.position);
  field("ambient", scene.light.ambient);
  field("diffuse", scene.light.diffuse);
  field("specular", scene.light.specular);
}

void readEnvironment(JsonReader& top, SceneFile& scene, const fs::path& folder) {
  const json* environment = top.object("environment");
  if (environment == nullptr) return;
  JsonReader r = top.nested(*environment, "environment");
  r.onlyFields({"probe", "normalMap"});
  std::string probe, normalMap;
  r.read("probe", probe);
  r.read("normalMap", normalMap);
  if (!probe.empty()) scene.lightProbe = resolved(folder, probe);
  if (!normalMap.empty()) scene.normalMap = resolved(folder, normalMap);
}

void readMesh(JsonReader& r, SceneObject& object, const fs::path& folder) {
  std::string mesh;
  r.read("mesh", mesh, true);
  if (!r.ok()) return;
  if (const auto kind = meshNamed(mesh); kind && *kind != MeshKind::Obj) {
    object.mesh = *kind;
  } else if (fs::path(mesh).extension() == ".obj" || fs::path(mesh).extension() == ".OBJ") {
    object.mesh = MeshKind::Obj;
    object.meshFile = resolved(folder, mesh);
  } else {
    const std::string shown = mesh.size() > 60 ? mesh.substr(0, 60) + "..." : mesh;
    r.problem("mesh", "'" + shown + "' is no built-in mesh (" + builtInMeshList() + ") and no .obj file");
  }
  r.read("fit", object.fitMesh);
}

void readTransform(JsonReader& r, SceneObject& object) {
  const json* transform = r.object("transform");
  if (transform == nullptr) return;
  JsonReader t = r.nested(*transform, r.pathOf("transform"));
  t.onlyFields({"translate", "rotate", "scale"});
  t.read("translate", object.transform.translate);
  t.read("rotate", object.transform.rotateDegrees);
  // One number scales evenly.
  if (const json* s = t.find("scale"); s != nullptr && s->is_number()) {
    float k = 1.0f;
    t.read("scale", k);
    object.transform.scale = glm::vec3(k);
  } else {
    t.read("scale", object.transform.scale);
  }
  const glm::vec3& s = object.transform.scale;
  if (s.x == 0.0f || s.y == 0.0f || s.z == 0.0f) t.problem("scale", "has a 0, which flattens the object to nothing");
}

void readTextures(JsonReader& r, SceneObject& object, const fs::path& folder) {
  const json* textures = r.object("textures");
  if (textures == nullptr) return;
  if (textures->size() > SceneLimits::kTextures)
    return r.problem("textures", "names " + std::to_string(textures->size()) + " images; at most " +
                                     std::to_string(SceneLimits::kTextures) + " per object");
  JsonReader t = r.nested(*textures, r.pathOf("textures"));
  for (const auto& [uniform, value] : textures->items()) {
    if (uniform.empty() || uniform.size() > 256) return t.problem("", "a uniform name is empty or too long");
    std::string file;
    t.read(uniform.c_str(), file, true);
    if (!t.ok()) return;
    object.textures.push_back({uniform, resolved(folder, file)});
  }
}

// The values are checked against the shader when they are applied (a preset's
// rules); here only their sizes.
void readUniforms(JsonReader& r, SceneObject& object) {
  const json* uniforms = r.object("uniforms");
  if (uniforms == nullptr) return;
  if (uniforms->size() > SceneLimits::kUniforms)
    return r.problem("uniforms", "sets " + std::to_string(uniforms->size()) + " uniforms; at most " +
                                     std::to_string(SceneLimits::kUniforms) + " per object");
  for (const auto& [name, value] : uniforms->items()) {
    std::size_t numbers = value.is_array() ? 0 : 1;
    if (value.is_array())
      for (const json& element : value) numbers += element.is_array() ? element.size() : 1;
    if (name.size() > 256 || numbers > SceneLimits::kUniformNumbers)
      return r.problem("uniforms", "the value of a uniform is too long (at most " +
                                       std::to_string(SceneLimits::kUniformNumbers) + " numbers, names of 256 bytes)");
  }
  object.uniforms = uniforms->dump(2);
}

void readObject(JsonReader& r, SceneObject& object, const fs::path& folder) {
  r.onlyFields({"name", "mesh", "fit", "transform", "vert", "frag", "normalMap", "textures", "uniforms", "floatOn"});
  r.read("name", object.name, true);
  readMesh(r, object, folder);
  readTransform(r, object);
  std::string vert, frag;
  r.read("vert", vert, true);
  r.read("frag", frag, true);
  if (!r.ok()) return;
  object.vertex = resolved(folder, vert);
  object.fragment = resolved(folder, frag);
  std::string normalMap;
  r.read("normalMap", normalMap);
  if (!normalMap.empty()) object.normalMap = resolved(folder, normalMap);
  r.read("floatOn", object.floatOn);
  readTextures(r, object, folder);
  readUniforms(r, object);
}

void readObjects(JsonReader& top, SceneFile& scene, const fs::path& folder) {
  const json* objects = top.find("objects");
  if (objects == nullptr) return top.problem("objects", "is missing: a scene has at least one object");
  if (!objects->is_array()) return top.wrongType("objects", *objects, "an array");
  if (objects->empty()) return top.problem("objects", "is empty: a scene has at least one object");
  if (objects->size() > SceneLimits::kObjects)
    return top.problem("objects", "holds " + std::to_string(objects->size()) + " objects; at most " +
                                      std::to_string(SceneLimits::kObjects) + " are read");
  std::set<std::string> names;
  for (std::size_t i = 0; i < objects->size() && top.ok(); ++i) {
    const std::string at = "objects[" + std::to_string(i) + "]";
    const json& entry = (*objects)[i];
    if (!entry.is_object()) return top.wrongType(at, entry, "an object");
    JsonReader r = top.nested(entry, at);
    SceneObject object;
    readObject(r, object, folder);
    if (r.ok() && !names.insert(object.name).second)
      r.problem("name", "'" + object.name + "' names an earlier object too; each object's name is its own");
    scene.objects.push_back(std::move(object));
  }
  // What an object floats on is another object of the scene.
  for (std::size_t i = 0; i < scene.objects.size() && top.ok(); ++i) {
    const std::string& on = scene.objects[i].floatOn;
    if (on.empty()) continue;
    const std::string at = "objects[" + std::to_string(i) + "].floatOn";
    if (on == scene.objects[i].name) return top.problem(at, "'" + on + "' is the object itself");
    if (names.count(on) == 0) return top.problem(at, "'" + on + "' names no object of the scene");
  }
}

// Parses with the nesting limit: a value deeper than it is dropped as it is
// read, so a file of a million '[' builds nothing.
Result<json> parseLimited(std::string_view text, const std::string& where) {
  bool tooDeep = false;
  const json::parser_callback_t limit = [&](int depth, json::parse_event_t, json&) {
    if (depth > SceneLimits::kDepth) tooDeep = true;
    return depth <= SceneLimits::kDepth;
  };
  try {
    json j = json::parse(text.begin(), text.end(), limit);
    if (tooDeep)
      return fail(where + ": the JSON nests deeper than " + std::to_string(SceneLimits::kDepth) + " levels");
    return j;
  } catch (const json::parse_error& e) {
    if (tooDeep)
      return fail(where + ": the JSON nests deeper than " + std::to_string(SceneLimits::kDepth) + " levels");
    std::string what = e.what();
    if (const auto at = what.find("syntax error"); at != std::string::npos) what = what.substr(at);
    return fail(where + ":" + placeOf(text, e.byte == 0 ? 0 : e.byte - 1) + ": not valid JSON: " + what);
  } catch (const json::exception& e) {
    // The parser throws more than parse errors: a number too large for a
    // double ("9e999") is out_of_range, and must not end the program (found
    // by fuzz_scene; kept in tests/fuzz/regressions/scene).
    return fail(where + ": not usable JSON: " + std::string(e.what()));
  }
}

}  // namespace

Result<SceneFile> parseSceneFile(std::string_view text, const fs::path& path) {
  const std::string where = path.string();
  if (text.size() > SceneLimits::kFileBytes)
    return fail(where + ": the file is " + std::to_string(text.size()) + " bytes; a scene file is at most " +
                std::to_string(SceneLimits::kFileBytes));
  auto parsed = parseLimited(text, where);
  if (!parsed) return fail(parsed.error());
  if (!parsed->is_object()) return fail(where + ": a scene file is a JSON object, not " + JsonReader::article(*parsed));
  std::error_code ec;
  SceneFile scene;
  scene.path = fs::absolute(path, ec).lexically_normal();
  const fs::path folder = scene.path.parent_path();
  std::string problem;
  JsonReader top(*parsed, where, "", &problem);
  top.onlyFields({"format", "camera", "light", "environment", "planeQuads", "objects"});
  int format = 1;
  top.read("format", format, 1, 1);
  readCamera(top, scene);
  readLight(top, scene);
  readEnvironment(top, scene, folder);
  top.read("planeQuads", scene.planeQuads, 1, 2048);
  readObjects(top, scene, folder);
  if (!problem.empty()) return fail(problem);
  return scene;
}

Result<SceneFile> loadSceneFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return fail(path.string() + ": no such scene file");
  const auto size = fs::file_size(path, ec);
  if (ec) return fail(path.string() + ": cannot read: " + ec.message());
  if (size > SceneLimits::kFileBytes)
    return fail(path.string() + ": the file is " + std::to_string(size) + " bytes; a scene file is at most " +
                std::to_string(SceneLimits::kFileBytes));
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in && !in.eof()) return fail(path.string() + ": cannot read the file");
  return parseSceneFile(std::move(bytes).str(), path);
}

}  // namespace ps::scene
