#pragma once
// A scene of several objects, as a scene file describes it
// (docs/scene-format.md): plain values, paths absolute. parseSceneFile reads
// the JSON, checking every size against the limits below (a scene file may
// be a stranger's), and sceneFileJson writes it back with paths relative to
// the file's folder.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "base/result.h"
#include "base/scene_state.h"

namespace ps::scene {

// What a scene file may hold; past any of them the file is refused in words.
struct SceneLimits {
  static constexpr std::size_t kFileBytes = 1 << 20;  // the whole file
  static constexpr int kDepth = 10;                   // JSON nesting, the top object being 1
  static constexpr std::size_t kObjects = 64;
  static constexpr std::size_t kString = 4096;        // a name or a path, in bytes
  static constexpr std::size_t kTextures = 16;        // per object
  static constexpr std::size_t kUniforms = 256;       // per object
  static constexpr std::size_t kUniformNumbers = 4096;  // numbers in one uniform value
};

// Applied to the object as scale, then rotation about X, then Y, then Z
// (world axes), then translation: model = T * Rz * Ry * Rx * S.
struct Transform {
  glm::vec3 translate{0.0f};
  glm::vec3 rotateDegrees{0.0f};
  glm::vec3 scale{1.0f};
};

glm::mat4 modelMatrix(const Transform& transform);

struct TextureBinding {
  std::string uniform;  // a sampler2D of the object's shaders
  std::filesystem::path file;
};

struct SceneObject {
  std::string name;
  MeshKind mesh = MeshKind::Sphere;
  std::filesystem::path meshFile;  // MeshKind::Obj only
  bool fitMesh = true;             // an OBJ file is centred and scaled to the plane's size first
  Transform transform;
  std::filesystem::path vertex;
  std::filesystem::path fragment;
  std::vector<TextureBinding> textures;
  // The object's own normal map; empty: the scene's (environment.normalMap).
  std::filesystem::path normalMap;
  // Another object's name: this one rides that object's water (the waves
  // of shaders/water.vert, from its uniform values), its translation's
  // height kept above the surface and its up axis along the surface's
  // normal. Empty: it stays where its transform puts it.
  std::string floatOn;
  // The object's uniform values as a preset's JSON object text
  // (uniforms/preset.h); "{}" when the file gives none.
  std::string uniforms = "{}";
};

// The one point light; a field the file leaves out keeps each shader's default.
struct SceneLight {
  std::optional<glm::vec3> position, ambient, diffuse, specular;
};

// As the file writes it, angles in degrees; cameraPose and lensOf give the
// scene value's radians, and sceneCameraOf turns a moved camera back.
struct SceneCamera {
  glm::vec3 target{0.0f};
  float distance = 3.0f;
  float yawDegrees = 0.0f;
  float pitchDegrees = 35.0f;
  float fovDegrees = 45.0f;
  float nearPlane = 0.05f;
  float farPlane = 100.0f;
};

CameraPose cameraPose(const SceneCamera& camera);
Lens lensOf(const SceneCamera& camera);
SceneCamera sceneCameraOf(const CameraPose& pose, const Lens& lens);

struct SceneFile {
  std::filesystem::path path;  // the file itself, absolute: paths in it are relative to its folder
  SceneCamera camera;
  SceneLight light;
  // The environment: empty means the program's default image.
  std::filesystem::path lightProbe;
  std::filesystem::path normalMap;
  int planeQuads = 256;
  std::vector<SceneObject> objects;

  const SceneObject* find(std::string_view name) const;
};

// `path` names the file in messages and is where relative paths start. Every
// error starts with it and names the JSON path:
//   "scenes/a.json: objects[2].mesh: 'boat' is no built-in mesh (plane, ...) and no .obj file"
Result<SceneFile> parseSceneFile(std::string_view text, const std::filesystem::path& path);
// Reads the file (at most SceneLimits::kFileBytes) and parses it.
Result<SceneFile> loadSceneFile(const std::filesystem::path& path);

// The scene as a file's JSON text (with a final newline), every path
// relative to the folder of scene.path ("../shaders/phong.frag"), so that
// parseSceneFile of it gives the same scene.
std::string sceneFileJson(const SceneFile& scene);

}  // namespace ps::scene
