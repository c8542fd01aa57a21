#include "render/shader_contract.h"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/gpu_mesh.h"
#include "render/scene_textures.h"

namespace ps::render {

namespace {

using P = const gl::Program&;
using N = std::string_view;
using F = const FrameValues&;

std::span<const float> floats(const glm::vec3& v) { return {glm::value_ptr(v), 3}; }
std::span<const float> floats(const float& v) { return {&v, 1}; }

glm::mat4 modelView(F f) { return f.view * f.model; }

}  // namespace

const std::vector<ContractAttribute>& contractAttributes() {
  static const std::vector<ContractAttribute> rows = {
      {kAttribPosition, "position", "vec3",
       "object space; the plane spans -1..1 in x and z at y = 0; the teapot, sphere, cube, torus and an OBJ mesh "
       "(unless `--no-fit`) are centred and scaled to the same size; the quad spans -1..1 in x and y at z = 0"},
      {kAttribNormal, "normal", "vec3",
       "unit; (0,1,0) on the plane, (0,0,1) on the quad, analytic on the teapot (from its Bézier patches), sphere and "
       "torus, flat on each cube face; an OBJ mesh's own, or made smooth (area-weighted) where it has none"},
      {kAttribUv, "uv", "vec2",
       "in [0,1]; on the plane v grows towards -z; each teapot patch and cube face has its own 0..1 square; u runs "
       "round the sphere and torus; an OBJ mesh's own, (0,0) where it has none"},
      {kAttribTangent, "tangent", "vec4",
       "xyz: unit, along +u, perpendicular to the normal; w = ±1 handedness, so `B = cross(N, T.xyz) * T.w` points "
       "along +v"},
  };
  return rows;
}

const std::vector<ContractUniform>& contractUniforms() {
  using S = const SceneParams&;
  static const std::vector<ContractUniform> rows = {
      {"materialAmbient", "vec3", kGroupMaterial, SetBy::User, "M_a, the material's ambient colour", nullptr,
       [](S p) { return floats(p.material.ambient); }},
      {"materialDiffuse", "vec3", kGroupMaterial, SetBy::User, "M_d, the diffuse colour", nullptr,
       [](S p) { return floats(p.material.diffuse); }},
      {"materialSpecular", "vec3", kGroupMaterial, SetBy::User, "M_s, the specular colour", nullptr,
       [](S p) { return floats(p.material.specular); }},
      {"shininess", "float", kGroupMaterial, SetBy::User, "the Phong exponent", nullptr,
       [](S p) { return floats(p.material.shininess); }},
      {"lightPosition", "vec3", kGroupLight, SetBy::User, "one point light, world space", nullptr,
       [](S p) { return floats(p.light.position); }},
      {"lightAmbient", "vec3", kGroupLight, SetBy::User, "I_a, the light's ambient colour", nullptr,
       [](S p) { return floats(p.light.ambient); }},
      {"lightDiffuse", "vec3", kGroupLight, SetBy::User, "I_d, its diffuse colour", nullptr,
       [](S p) { return floats(p.light.diffuse); }},
      {"lightSpecular", "vec3", kGroupLight, SetBy::User, "I_s, its specular colour", nullptr,
       [](S p) { return floats(p.light.specular); }},
      {"heightAmplitude", "float", kGroupHeightField, SetBy::User, "the waves' height, world units", nullptr,
       [](S p) { return floats(p.height.amplitude); }},
      {"heightFrequency", "float", kGroupHeightField, SetBy::User, "wave crests across the plane", nullptr,
       [](S p) { return floats(p.height.frequency); }},
      {"time", "float", kGroupTime, SetBy::Program,
       "seconds: the Time panel's clock in the window, `--time` (plus frame / fps in a sequence) headless",
       [](P p, N n, F f) { p.set(n, f.time); }},
      {"frame", "int", kGroupTime, SetBy::Program,
       "frames drawn since the program was last built (0 on the first); in a sequence the frame's index, in a "
       "still 0",
       [](P p, N n, F f) { p.set(n, f.frame); }},
      {"modelMatrix", "mat4", kGroupApp, SetBy::Program,
       "object to world: the identity for the one mesh of the command line, the object's transform in a scene file "
       "(docs/scene-format.md)",
       [](P p, N n, F f) { p.set(n, f.model); }},
      {"worldNormalMatrix", "mat3", kGroupApp, SetBy::Program,
       "inverse transpose of the upper 3x3 of `modelMatrix`: object normals to world space, right under a "
       "scene object's uneven scale",
       [](P p, N n, F f) { p.set(n, glm::transpose(glm::inverse(glm::mat3(f.model)))); }},
      {"viewMatrix", "mat4", kGroupApp, SetBy::Program, "world to eye", [](P p, N n, F f) { p.set(n, f.view); }},
      {"projectionMatrix", "mat4", kGroupApp, SetBy::Program, "eye to clip",
       [](P p, N n, F f) { p.set(n, f.projection); }},
      {"modelViewMatrix", "mat4", kGroupApp, SetBy::Program, "`viewMatrix * modelMatrix`",
       [](P p, N n, F f) { p.set(n, modelView(f)); }},
      {"normalMatrix", "mat3", kGroupApp, SetBy::Program,
       "inverse transpose of the upper 3x3 of `modelViewMatrix`: object normals to eye space",
       [](P p, N n, F f) { p.set(n, glm::transpose(glm::inverse(glm::mat3(modelView(f))))); }},
      {"mvp", "mat4", kGroupApp, SetBy::Program, "`projectionMatrix * modelViewMatrix`",
       [](P p, N n, F f) { p.set(n, f.projection * modelView(f)); }},
      {"cameraPosition", "vec3", kGroupApp, SetBy::Program, "world space",
       [](P p, N n, F f) { p.set(n, f.cameraPosition); }},
      {"resolution", "vec2", kGroupApp, SetBy::Program,
       "the image's size in pixels: the viewport's in the window, the drawn size of an export (times its "
       "supersampling); a still drawn in tiles gets the whole image's size in every tile",
       [](P p, N n, F f) { p.set(n, f.resolution); }},
      {"mouse", "vec4", kGroupApp, SetBy::Program,
       "as Shadertoy's iMouse, in pixels from the image's bottom-left: xy where the cursor is while the left button "
       "is held over the viewport, zw where it was pressed, negated once it is released; 0 before a press and in "
       "exports",
       [](P p, N n, F f) { p.set(n, f.mouse); }},
      {kTileOriginUniform, "vec2", kGroupApp, SetBy::Program,
       "declared by the app, not by you, in a fragment shader that reads `gl_FragCoord`: a tile's bottom-left "
       "corner in the whole image, added to `gl_FragCoord` so that it counts from the image's corner in every tile "
       "of a large still; 0 otherwise",
       [](P p, N n, F f) { p.set(n, f.tileOrigin); }},
      {"normalMap", "sampler2D", kGroupApp, SetBy::Program,
       "unit 0: tangent-space normal map, RGB = n * 0.5 + 0.5", [](P p, N n, F) { p.set(n, kNormalMapUnit); }},
      {"lightProbe", "sampler2D", kGroupApp, SetBy::Program, "unit 1: orthographic mirror-ball probe",
       [](P p, N n, F) { p.set(n, kLightProbeUnit); }},
  };
  return rows;
}

const ContractUniform* findContractUniform(std::string_view name) {
  const auto& rows = contractUniforms();
  auto it = std::find_if(rows.begin(), rows.end(), [&](const ContractUniform& r) { return r.name == name; });
  return it == rows.end() ? nullptr : &*it;
}

void setProgramUniforms(const gl::Program& program, const FrameValues& frame) {
  for (const auto& row : contractUniforms()) {
    if (row.setBy == SetBy::Program) row.setFromFrame(program, row.name, frame);
  }
}

void setUserUniformsFromParams(const gl::Program& program, const SceneParams& params) {
  for (const auto& row : contractUniforms()) {
    if (row.setBy != SetBy::User) continue;
    const auto v = row.fromParams(params);
    program.setFloats(program.uniformLocation(row.name), int(v.size()), v);
  }
}

std::vector<double> paramValue(const ContractUniform& row, const SceneParams& params) {
  assert(row.setBy == SetBy::User);
  std::vector<double> out;
  for (float f : row.fromParams(params)) {
    char buffer[32];
    for (int precision = 6; precision <= 9; ++precision) {
      std::snprintf(buffer, sizeof buffer, "%.*g", precision, double(f));
      if (std::strtof(buffer, nullptr) == f) break;
    }
    out.push_back(std::strtod(buffer, nullptr));
  }
  return out;
}

}  // namespace ps::render
