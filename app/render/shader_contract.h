#pragma once
// The shader contract: every attribute and uniform the program feeds the
// shaders, in one table. The scene renderer sets the uniforms from it, the
// uniform table takes its groups, its app-fed names and its defaults from
// it, the program builder binds the attribute locations from it, and
// shaders/README.md lists exactly its rows (tests/unit/test_shader_contract.cpp
// checks that the README and this table agree).
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gl/gl.h"
#include "gl/program.h"
#include "render/scene_params.h"

namespace ps::render {

struct ContractAttribute {
  GLuint location;
  std::string_view name;
  std::string_view type;  // GLSL
  std::string_view meaning;
};

const std::vector<ContractAttribute>& contractAttributes();

// Who gives a uniform its value.
enum class SetBy {
  Program,  // the program, every frame; shown read-only and never set by the user
  User,     // the user, through a widget (or --set) that starts from a default
};

// What the program computes for one frame; the Program rows are set from it.
struct FrameValues {
  glm::mat4 model{1.0f};
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 cameraPosition{0.0f};
  float time = 0.0f;
  int frame = 0;
  glm::vec2 resolution{0.0f};
  glm::vec4 mouse{0.0f};
  glm::vec2 tileOrigin{0.0f};  // a tile's bottom-left corner in the whole image, pixels
};

// The uniform the program builder declares in a fragment shader that reads
// gl_FragCoord, so that gl_FragCoord counts from the whole image's corner in
// every tile of a large still (shader/tile_origin.h).
inline constexpr const char* kTileOriginUniform = "ps_tileOrigin";

struct ContractUniform {
  std::string_view name;
  std::string_view type;   // GLSL
  std::string_view group;  // the Uniforms panel's section, in the table's order
  SetBy setBy;
  std::string_view meaning;
  // Program rows: sets the uniform (by name) from the frame's values.
  void (*setFromFrame)(const gl::Program& program, std::string_view name, const FrameValues& frame) = nullptr;
  // User rows: the value in the scene parameters, which is the widget's
  // default and what draws when no uniform table sets it. All floats.
  std::span<const float> (*fromParams)(const SceneParams& params) = nullptr;
};

// The uniform sections the contract uses besides the user's @group ones,
// in display order; kGroupApp holds what the program sets besides the clock.
inline constexpr const char* kGroupMaterial = "Material";
inline constexpr const char* kGroupLight = "Light";
inline constexpr const char* kGroupHeightField = "Height field";
inline constexpr const char* kGroupTime = "Time";
inline constexpr const char* kGroupApp = "Set by the app";

// In display order: by group, and within a group in the order the panel
// lists them.
const std::vector<ContractUniform>& contractUniforms();

// nullptr when the contract has no uniform of that name.
const ContractUniform* findContractUniform(std::string_view name);

// Sets every Program row from the frame's values; names the program lacks
// are skipped. The program must be bound.
void setProgramUniforms(const gl::Program& program, const FrameValues& frame);

// Sets every User row from the scene parameters, for a draw that has no
// uniform table (tests, the fallback program). The program must be bound.
void setUserUniformsFromParams(const gl::Program& program, const SceneParams& params);

// A User row's value in `params` as the shortest decimals that read back as
// the same floats (0.1f is 0.1, not 0.10000000149): what the Uniforms panel
// shows as its default and what the README lists.
std::vector<double> paramValue(const ContractUniform& row, const SceneParams& params);

}  // namespace ps::render
