#pragma once
// What an exported image carries so that it can be made again: the files
// with a content hash of each, every uniform value, the camera, the mesh,
// the time and the render settings. It travels as one JSON text in the
// image's metadata (a PNG text chunk, an EXR string attribute) under
// kSceneRecordKey, and `render --from-image` reads it back.
//
// Paths are stored absolute, so a render from another directory finds the
// same files; the hash says whether they still hold what they held.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "live/scene_session.h"
#include "render/camera.h"

namespace ps::exporting {

inline constexpr const char* kSceneRecordKey = "ProgrammableShading:scene";

struct FileRecord {
  std::string role;  // "vertex shader", "fragment shader", "include", "light probe", "normal map"
  std::string path;  // absolute
  std::string hash;  // "fnv1a64:" + 16 lowercase hex digits of live::contentHash; empty if unreadable
};

struct SceneRecord {
  int format = 1;           // the record's own version; a newer one is refused in words
  std::string program;      // cli::versionString(), e.g. "ProgrammableShading 0.1.0"
  std::vector<FileRecord> files;  // vertex, fragment, their includes, light probe, normal map
  std::string uniforms;     // a preset's JSON object text (live/preset.h): every value the user can set
  render::CameraPose camera;
  float fovY = 0.785398f;
  float nearPlane = 0.05f;
  float farPlane = 100.0f;
  live::MeshKind mesh = live::MeshKind::Plane;
  int planeQuads = 256;
  float time = 0.0f;
  int width = 0;
  int height = 0;
  int samples = 4;
  int supersample = 1;
  bool transparent = false;

  const FileRecord* find(std::string_view role) const;
};

// The hash FileRecord::hash holds for these bytes.
std::string hashText(std::string_view bytes);
// Reads and hashes one file; an unreadable file gets an empty hash.
FileRecord recordFile(std::string role, const std::filesystem::path& file);

// The record of what `scene` would draw now: its files, uniforms and plane
// tessellation. The caller fills in the camera, mesh, time and settings it
// uses (they live outside the session).
SceneRecord captureScene(const live::SceneSession& scene, std::string program);

// The camera into a record and back: its pose and lens, all a render needs.
void recordCamera(SceneRecord& record, const render::OrbitCamera& camera);
render::OrbitCamera cameraOf(const SceneRecord& record);

std::string toJson(const SceneRecord& record);
// Fails in words on text that is not a record: bad JSON, a missing field,
// a format newer than this program knows.
Result<SceneRecord> sceneRecordFromJson(std::string_view text);

// One line per file whose content differs from its hash now, or that is
// gone: "fragment shader /a/phong.frag has changed since the image was made".
std::vector<std::string> changedSources(const SceneRecord& record);

}  // namespace ps::exporting
