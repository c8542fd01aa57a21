#pragma once
// A scene file's objects (scene/scene_file.h), each loaded as a SceneSession
// of its own: its program, mesh, textures and uniform table, so that one
// object's broken shader or reload touches no other. They share the
// scene's environment images and its camera and light.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "base/result.h"
#include "live/scene_session.h"
#include "render/scene_renderer.h"
#include "scene/scene_file.h"

namespace ps::live {

struct ObjectSession {
  std::string name;
  std::string where;  // "scenes/a.json: objects[1] 'boat'", for messages
  MeshKind mesh = MeshKind::Sphere;
  glm::mat4 model{1.0f};
  SceneSession session;
};

// Values recorded for one object (an image's scene record), applied in place
// of the scene file's uniforms and textures.
struct RecordedObject {
  std::string name;
  std::string uniforms;                  // a preset's JSON object text
  std::vector<TextureChoice> textures;
};

class SceneObjects {
 public:
  // Loads every object: `shared` gives what they have in common (plane
  // tessellation, shader reader, image checker, texture defaults, streaming);
  // its files.lightProbe and files.normalMap are used where the scene names
  // none. Fails on the first object whose images or OBJ file do not load,
  // naming it; a shader that does not build is not a failure here (see
  // each session's shaders()).
  static Result<SceneObjects> load(const scene::SceneFile& scene, const SceneConfig& shared,
                                   const ImageLoader& loadImage);

  const scene::SceneFile& scene() const { return scene_; }
  std::vector<std::unique_ptr<ObjectSession>>& objects() { return objects_; }
  const std::vector<std::unique_ptr<ObjectSession>>& objects() const { return objects_; }

  // The scene file's values into each object's table: the light first (only
  // where the shaders have its uniforms), then the object's uniforms and its
  // textures; with `recorded`, those objects' recorded values instead of the
  // file's. One line per problem, each naming the object.
  std::vector<std::string> applySceneValues(const std::vector<RecordedObject>& recorded = {});

  // Object i's model matrix at `time` (seconds): its transform's, or, for an
  // object that floats on another (scene::SceneObject::floatOn), on that
  // object's water then, the waves taken from its current uniform values
  // (render/water_waves.h: the surface water.vert draws). An object named
  // to float on one whose shaders have no waves stays where it is.
  glm::mat4 modelAt(std::size_t i, float time) const;

  // The draws of every object after the first (the first is the frame's
  // own, render::FrameInputs), each with its mesh, textures, model matrix at
  // `time` and its table's values (none for the fallback program, which has
  // none of them). `frame` is the contract's frame for all of them (an
  // export's index); unset, each object counts its own program's frames
  // (ShaderSession::nextFrame, which the window's draws advance). The draws
  // refer to the sessions: they must not outlive them.
  std::vector<render::ObjectDraw> drawsAfterFirst(float time, std::optional<int> frame = std::nullopt) const;

  // The scene as it is now, for writing back (scene::sceneFileJson): the
  // file's scene with `camera`, and each object's shader files, mesh, images
  // and uniform values as its session has them. A light uniform that still
  // has the scene light's value is left to the light, so that an edit of
  // the light in the file reaches every object again.
  scene::SceneFile currentFile(const scene::SceneCamera& camera) const;

 private:
  explicit SceneObjects(scene::SceneFile scene) : scene_(std::move(scene)) {}

  scene::SceneFile scene_;
  std::vector<std::unique_ptr<ObjectSession>> objects_;
};

}  // namespace ps::live
