#pragma once
// What an exported image carries so that it can be made again: the files
// with a content hash of each, every uniform value, the scene value
// (base/scene_state.h) and the output spec (base/output_spec.h). It travels as one JSON text in the
// image's metadata (a PNG text chunk, an EXR string attribute) under
// kSceneRecordKey, and `render --from-image` reads it back.
//
// In memory the paths are absolute; an image stores them as its record
// level asks (record_paths.h: relative to the image by default), and the
// hash says whether a file still holds what it held.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "base/output_spec.h"
#include "base/result.h"
#include "base/scene_state.h"
#include "live/scene_objects.h"
#include "live/scene_session.h"

namespace ps::exporting {

inline constexpr const char* kSceneRecordKey = "ProgrammableShading:scene";

struct FileRecord {
  // "vertex shader", "fragment shader", "include", "light probe", "normal
  // map", "mesh", or "texture NAME": the image in sampler2D NAME's slot.
  std::string role;
  std::string path;  // absolute, or as stored in an image (record_paths.h)
  std::string hash;  // "fnv1a64:" + 16 lowercase hex digits of live::contentHash; empty if unreadable
};

// One object of a scene file's picture: its name and every value of its
// uniform table. Its files are FileRecords with the role "objects[N] ..."
// (N its index): "objects[1] fragment shader", "objects[1] texture wood".
struct ObjectRecord {
  std::string name;
  std::string uniforms;  // a preset's JSON object text
};

struct SceneRecord {
  int format = 2;           // the version read; toJson writes the one this program writes
  std::string program;      // cli::versionString(), e.g. "ProgrammableShading 0.1.0"
  std::vector<FileRecord> files;  // vertex, fragment, their includes, light probe, normal map
  std::string uniforms;     // a preset's JSON object text (live/preset.h): every value the user can set
  SceneState scene;         // camera, lens, mesh, plane tessellation, time
  // Of the output the JSON keeps the size, samples, supersampling and
  // transparency; the format and its encoding are not kept, since a render
  // made again takes them from its own file name and options.
  OutputSpec output;
  // A scene file's picture (format 3): every object, in the file's order;
  // the file itself is the FileRecord of the role "scene", and `uniforms`
  // repeats the first object's. Empty for the command line's one mesh.
  std::vector<ObjectRecord> objects;

  const FileRecord* find(std::string_view role) const;
};

// "texture wood" -> "wood"; empty for any other role.
std::string textureUniformOf(std::string_view role);

// The hash FileRecord::hash holds for these bytes.
std::string hashText(std::string_view bytes);
// Reads and hashes one file; an unreadable file gets an empty hash.
FileRecord recordFile(std::string role, const std::filesystem::path& file);

// The record of what `session` draws of `scene` now: its files (hashed as
// they are), the uniform values in its table, the scene with the session's
// plane tessellation, and the output. The export entry point
// (export_entry.h) is its one caller.
// With `objects` (a scene file's; session is then its first object's) the
// record names the scene file and every object's files and values.
SceneRecord captureScene(const live::SceneSession& session, std::string program, const SceneState& scene,
                         const OutputSpec& output, const live::SceneObjects* objects = nullptr);

// "objects[2] texture wood" -> {2, "texture wood"}; nullopt for a role of no object.
std::optional<std::pair<std::size_t, std::string>> objectRoleOf(std::string_view role);

std::string toJson(const SceneRecord& record);
// Fails in words on text that is not a record: bad JSON, a missing field,
// a format newer than this program knows, a number outside what the command
// line would take (a negative sample count, a size of 0, a camera at NaN).
Result<SceneRecord> sceneRecordFromJson(std::string_view text);

// One line per file whose content differs from its hash now, or that is
// gone: "fragment shader /a/phong.frag has changed since the image was made".
std::vector<std::string> changedSources(const SceneRecord& record);

}  // namespace ps::exporting
