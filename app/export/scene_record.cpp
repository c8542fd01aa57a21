#include "export/scene_record.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/mesh_kind.h"
#include "base/value_limits.h"
#include "watch/content_hash.h"
#include "uniforms/preset.h"

namespace ps::exporting {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

// 2: paths may be relative to the image or to the home folder (~/...);
// format 1 stored every path absolute, and reads the same way. 3 is written
// only for a scene file's picture (its objects), so that a program that
// cannot draw one refuses it rather than drawing one object.
constexpr int kFormat = 2;
constexpr int kSceneFormat = 3;
// A scene file holds at most this many (scene/scene_file.h).
constexpr std::size_t kMaxObjects = 64;

// The whole file, or nothing when it cannot be read.
std::optional<std::string> readBytes(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return std::move(bytes).str();
}

fs::path absoluteNormal(const fs::path& file) {
  std::error_code ec;
  fs::path out = fs::absolute(file, ec);
  return (ec ? file : out).lexically_normal();
}

// The shortest decimal that reads back as the same float. It is checked
// through double, the way the reader gets it (JSON numbers arrive as
// doubles), so that a decimal close to a halfway point cannot round twice
// to a neighbour. The double of that decimal is what JSON holds, and
// nlohmann prints a double as its shortest round-trip text.
double floatForJson(float f) {
  if (!std::isfinite(f)) return double(f);  // written as null, refused on reading
  char buffer[48];
  for (int precision = 1; precision <= 9; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(f));
    const double d = std::strtod(buffer, nullptr);
    if (float(d) == f) return d;
  }
  return double(f);  // exact, so it always reads back
}

json vec3Json(const glm::vec3& v) {
  return json::array({floatForJson(v.x), floatForJson(v.y), floatForJson(v.z)});
}

// The uniforms travel as a JSON object so the record reads as one text; a
// text that is not an object (never what presetJson makes) stays a string.
json uniformsJson(const std::string& text) {
  if (text.empty()) return json::object();
  json parsed = json::parse(text, nullptr, false);
  if (parsed.is_object()) return parsed;
  return text;
}

// Reads the fields of one JSON object; the first problem is kept, with the
// field's full name ("camera.yaw"), and later reads do nothing.
class Reader {
 public:
  Reader(const json& object, std::string prefix, std::string* problem)
      : object_(object), prefix_(std::move(prefix)), problem_(problem) {}

  bool has(const char* name) const { return object_.contains(name); }
  const json* field(const char* name) {
    if (!problem_->empty()) return nullptr;
    const auto it = object_.find(name);
    if (it == object_.end()) {
      *problem_ = "the scene record has no '" + prefix_ + name + "' field";
      return nullptr;
    }
    return &*it;
  }
  bool wrongType(const char* name, const json& value, const char* expected) {
    *problem_ = "the scene record's '" + prefix_ + name + "' is " + article(value) + ", expected " + expected;
    return false;
  }

  void read(const char* name, std::string& out) {
    if (const json* v = field(name); v != nullptr) {
      if (v->is_string()) out = v->get<std::string>();
      else wrongType(name, *v, "a string");
    }
  }
  void read(const char* name, float& out) {
    if (const json* v = field(name); v != nullptr) {
      if (v->is_number()) out = float(v->get<double>());
      else wrongType(name, *v, "a number");
    }
  }
  void read(const char* name, int& out) {
    if (const json* v = field(name); v != nullptr) {
      const bool fits = v->is_number_integer() && v->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                        v->get<std::int64_t>() <= std::numeric_limits<int>::max();
      if (fits) out = int(v->get<std::int64_t>());
      else wrongType(name, *v, "a whole number");
    }
  }
  void read(const char* name, bool& out) {
    if (const json* v = field(name); v != nullptr) {
      if (v->is_boolean()) out = v->get<bool>();
      else wrongType(name, *v, "true or false");
    }
  }
  void read(const char* name, glm::vec3& out) {
    const json* v = field(name);
    if (v == nullptr) return;
    if (!v->is_array() || v->size() != 3 || !(*v)[0].is_number() || !(*v)[1].is_number() || !(*v)[2].is_number()) {
      wrongType(name, *v, "an array of 3 numbers");
      return;
    }
    out = {float((*v)[0].get<double>()), float((*v)[1].get<double>()), float((*v)[2].get<double>())};
  }
  // An object field, for a nested Reader; null after a problem.
  const json* object(const char* name) {
    const json* v = field(name);
    if (v != nullptr && !v->is_object()) {
      wrongType(name, *v, "an object");
      return nullptr;
    }
    return v;
  }

  static std::string article(const json& value) {
    if (value.is_number_integer()) return "a whole number";
    if (value.is_number()) return "a number";
    if (value.is_null()) return "null";
    const std::string type = value.type_name();
    return (type == "array" || type == "object" ? "an " : "a ") + type;
  }

 private:
  const json& object_;
  std::string prefix_;
  std::string* problem_;
};

void readFiles(Reader& top, const json* files, std::vector<FileRecord>& out, std::string& problem) {
  if (files == nullptr) return;
  if (!files->is_array()) {
    top.wrongType("files", *files, "an array");
    return;
  }
  for (std::size_t i = 0; i < files->size() && problem.empty(); ++i) {
    const json& entry = (*files)[i];
    const std::string prefix = "files[" + std::to_string(i) + "]";
    if (!entry.is_object()) {
      problem = "the scene record's '" + prefix + "' is " + Reader::article(entry) + ", expected an object";
      return;
    }
    Reader r(entry, prefix + ".", &problem);
    FileRecord file;
    r.read("role", file.role);
    r.read("path", file.path);
    r.read("hash", file.hash);
    out.push_back(std::move(file));
  }
}

void readCamera(const json* camera, SceneRecord& record, std::string& problem) {
  if (camera == nullptr) return;
  Reader r(*camera, "camera.", &problem);
  r.read("target", record.scene.camera.target);
  r.read("distance", record.scene.camera.distance);
  r.read("yaw", record.scene.camera.yaw);
  r.read("pitch", record.scene.camera.pitch);
  r.read("fovY", record.scene.lens.fovY);
  r.read("near", record.scene.lens.nearPlane);
  r.read("far", record.scene.lens.farPlane);
}

void readUniforms(Reader& top, SceneRecord& record) {
  const json* uniforms = top.field("uniforms");
  if (uniforms == nullptr) return;
  if (uniforms->is_object()) record.uniforms = uniforms->dump(2);
  else if (uniforms->is_string()) record.uniforms = uniforms->get<std::string>();
  else top.wrongType("uniforms", *uniforms, "an object");
}

void readObjects(Reader& top, const json& j, SceneRecord& record, std::string& problem) {
  if (!top.has("objects") || !problem.empty()) return;
  const json& objects = j["objects"];
  if (!objects.is_array() || objects.empty() || objects.size() > kMaxObjects) {
    problem = "the scene record's 'objects' is not an array of 1 to " + std::to_string(kMaxObjects) + " objects";
    return;
  }
  for (std::size_t i = 0; i < objects.size() && problem.empty(); ++i) {
    const std::string prefix = "objects[" + std::to_string(i) + "]";
    if (!objects[i].is_object()) {
      problem = "the scene record's '" + prefix + "' is " + Reader::article(objects[i]) + ", expected an object";
      return;
    }
    Reader r(objects[i], prefix + ".", &problem);
    ObjectRecord o;
    r.read("name", o.name);
    SceneRecord uniforms;
    readUniforms(r, uniforms);
    o.uniforms = std::move(uniforms.uniforms);
    record.objects.push_back(std::move(o));
  }
}

void readMesh(Reader& top, SceneRecord& record, std::string& problem) {
  std::string mesh;
  top.read("mesh", mesh);
  if (!problem.empty()) return;
  if (const auto kind = meshNamed(mesh)) record.scene.mesh = *kind;
  else
    problem = "the scene record's mesh '" + mesh + "' is not one this program draws (" + builtInMeshList() +
              " or obj)";
  // Written for an OBJ mesh only.
  if (problem.empty() && top.has("fitMesh")) top.read("fitMesh", record.scene.fitMesh);
}

// The format comes first: a newer record may lack fields this one needs,
// and "made by a newer version" says more than "missing field".
std::optional<std::string> formatProblem(const json& j) {
  const auto it = j.find("format");
  if (it == j.end()) return "the scene record has no 'format' field";
  if (!it->is_number_integer()) return "the scene record's 'format' is " + Reader::article(*it) + ", expected a whole number";
  const std::int64_t format = it->get<std::int64_t>();
  if (format > kSceneFormat)
    return "the scene record was made by a newer ProgrammableShading (record format " + std::to_string(format) +
           "); this program reads formats up to " + std::to_string(kSceneFormat);
  if (format < 1) return "the scene record's format " + std::to_string(format) + " is not one this program knows";
  return std::nullopt;
}

bool oneOf(int v, const std::vector<int>& allowed) { return std::find(allowed.begin(), allowed.end(), v) != allowed.end(); }

std::string choices(const std::vector<int>& allowed) {
  std::string out;
  for (std::size_t i = 0; i < allowed.size(); ++i) out += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + std::to_string(allowed[i]);
  return out;
}

// A record is a stranger's input: its numbers get the command line's limits
// (base/value_limits.h) and more, since no option parser saw them.
std::optional<std::string> valueProblem(const SceneRecord& r) {
  const std::string of = "the scene record's ";
  const OutputSpec& o = r.output;
  const auto side = [](int v) { return v >= 1 && v <= kMaxImageSide; };
  if (!side(o.width) || !side(o.height))
    return of + "size " + std::to_string(o.width) + "x" + std::to_string(o.height) + " is not within 1 to " +
           std::to_string(kMaxImageSide) + " on each side";
  if (!oneOf(o.samples, kSampleChoices))
    return of + "samples " + std::to_string(o.samples) + " is not " + choices(kSampleChoices);
  if (!oneOf(o.supersample, kSupersampleChoices))
    return of + "supersample " + std::to_string(o.supersample) + " is not " + choices(kSupersampleChoices);
  if (r.scene.planeQuads < 1 || r.scene.planeQuads > kMaxPlaneQuads)
    return of + "planeQuads " + std::to_string(r.scene.planeQuads) + " is not within 1 to " + std::to_string(kMaxPlaneQuads);
  const CameraPose& c = r.scene.camera;
  const Lens& l = r.scene.lens;
  for (float v : {r.scene.time, c.target.x, c.target.y, c.target.z, c.distance, c.yaw, c.pitch, l.fovY, l.nearPlane, l.farPlane})
    if (!std::isfinite(v)) return of + "camera or time holds a number that is not finite";
  if (!(c.distance > 0.0f)) return of + "camera distance " + std::to_string(c.distance) + " is not above 0";
  if (!(l.fovY > 0.0f && l.fovY < 3.14159f)) return of + "field of view " + std::to_string(l.fovY) + " is not between 0 and pi";
  if (!(l.nearPlane > 0.0f && l.farPlane > l.nearPlane)) return of + "near and far planes are not 0 < near < far";
  return std::nullopt;
}

}  // namespace

const FileRecord* SceneRecord::find(std::string_view role) const {
  for (const FileRecord& file : files)
    if (file.role == role) return &file;
  return nullptr;
}

std::string textureUniformOf(std::string_view role) {
  constexpr std::string_view prefix = "texture ";
  return role.starts_with(prefix) ? std::string(role.substr(prefix.size())) : std::string();
}

std::string hashText(std::string_view bytes) { return live::contentHashText(bytes); }

FileRecord recordFile(std::string role, const fs::path& file) {
  FileRecord out;
  out.role = std::move(role);
  const fs::path path = absoluteNormal(file);
  out.path = path.string();
  // The stored path, not the given one, so that changedSources reads the
  // same file later.
  if (auto bytes = readBytes(path)) out.hash = hashText(*bytes);
  return out;
}

std::string toJson(const SceneRecord& record) {
  json files = json::array();
  for (const FileRecord& file : record.files)
    files.push_back(json{{"role", file.role}, {"path", file.path}, {"hash", file.hash}});
  json camera = {{"target", vec3Json(record.scene.camera.target)},
                 {"distance", floatForJson(record.scene.camera.distance)},
                 {"yaw", floatForJson(record.scene.camera.yaw)},
                 {"pitch", floatForJson(record.scene.camera.pitch)},
                 {"fovY", floatForJson(record.scene.lens.fovY)},
                 {"near", floatForJson(record.scene.lens.nearPlane)},
                 {"far", floatForJson(record.scene.lens.farPlane)}};
  json out = {{"format", record.objects.empty() ? kFormat : kSceneFormat},
              {"program", record.program},
              {"files", std::move(files)},
              {"uniforms", uniformsJson(record.uniforms)},
              {"camera", std::move(camera)},
              {"mesh", std::string(meshName(record.scene.mesh))},
              {"planeQuads", record.scene.planeQuads},
              {"time", floatForJson(record.scene.time)},
              {"width", record.output.width},
              {"height", record.output.height},
              {"samples", record.output.samples},
              {"supersample", record.output.supersample},
              {"transparent", record.output.transparent}};
  // Only an OBJ file is fitted, and records of the other meshes keep the
  // layout they always had.
  if (record.scene.mesh == MeshKind::Obj) out["fitMesh"] = record.scene.fitMesh;
  if (!record.objects.empty()) {
    json objects = json::array();
    for (const ObjectRecord& o : record.objects) objects.push_back({{"name", o.name}, {"uniforms", uniformsJson(o.uniforms)}});
    out["objects"] = std::move(objects);
  }
  return out.dump(2);
}

Result<SceneRecord> sceneRecordFromJson(std::string_view text) {
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) return fail("the scene record is not valid JSON");
  if (!j.is_object()) return fail("the scene record is " + Reader::article(j) + ", not a JSON object");
  if (auto problem = formatProblem(j)) return fail(*problem);

  SceneRecord record;
  std::string problem;
  Reader top(j, "", &problem);
  top.read("format", record.format);
  top.read("program", record.program);
  readFiles(top, top.field("files"), record.files, problem);
  readUniforms(top, record);
  readCamera(top.object("camera"), record, problem);
  readMesh(top, record, problem);
  top.read("planeQuads", record.scene.planeQuads);
  top.read("time", record.scene.time);
  top.read("width", record.output.width);
  top.read("height", record.output.height);
  top.read("samples", record.output.samples);
  top.read("supersample", record.output.supersample);
  top.read("transparent", record.output.transparent);
  readObjects(top, j, record, problem);
  if (!problem.empty()) return fail(problem);
  if (auto bad = valueProblem(record)) return fail(*bad);
  return record;
}

std::vector<std::string> changedSources(const SceneRecord& record) {
  std::vector<std::string> out;
  for (const FileRecord& file : record.files) {
    const std::string what = file.role + " " + file.path;
    std::error_code ec;
    if (!fs::exists(file.path, ec)) {
      out.push_back(what + " is missing");
      continue;
    }
    const auto bytes = readBytes(file.path);
    if (!bytes) out.push_back(what + " can no longer be read");
    else if (hashText(*bytes) != file.hash) out.push_back(what + " has changed since the image was made");
  }
  return out;
}

}  // namespace ps::exporting
