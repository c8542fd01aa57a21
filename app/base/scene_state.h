#pragma once
// What a picture shows, as plain values: where the camera is and what lens
// it has, which mesh, how finely the plane is cut, and the time. No GL
// object lives here, so the command line, the export core, the window and
// an image's metadata all describe a scene in this one form; render turns
// it into an OrbitCamera (render/camera.h) and live into a mesh to draw.
#include <glm/vec3.hpp>

namespace ps {

struct CameraPose {
  glm::vec3 target{0.0f};
  float distance = 3.0f;
  float yaw = 0.0f;      // radians, around world +y; 0 looks down -z
  float pitch = 0.611f;  // radians above the horizon (35 degrees)
};

struct Lens {
  float fovY = 0.785398f;  // radians, vertical (45 degrees)
  float nearPlane = 0.05f;
  float farPlane = 100.0f;
};

// The built-in meshes, and Obj: a Wavefront OBJ file, whose path travels
// with the scene's other files (live::SceneFiles::mesh), not here.
enum class MeshKind { Plane, Teapot, Quad, Sphere, Cube, Torus, Obj };

struct SceneState {
  CameraPose camera;
  Lens lens;
  MeshKind mesh = MeshKind::Plane;
  int planeQuads = 256;  // plane tessellation, quads per side
  // An OBJ mesh is centred and scaled to the plane's size; false keeps the
  // file's own units. Built-in meshes ignore it.
  bool fitMesh = true;
  float time = 0.0f;     // seconds: the 'time' uniform (a sequence's first frame)
};

}  // namespace ps
