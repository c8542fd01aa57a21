#pragma once
// Where each uniform goes in the Uniforms panel and what the app feeds, as
// the shader contract (render/shader_contract.h) says: its groups, the
// names the program sets every frame, and the defaults of the ones the user
// sets. Everything else is ordered by @group and source order.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "render/shader_contract.h"

namespace ps::live {

using AppDefaults = std::map<std::string, std::vector<double>>;

// The contract's User rows (materialAmbient ... heightFrequency) with their
// values in render::defaultSceneParams(), as the shortest decimals that
// read back as the same floats (0.1f is 0.1).
AppDefaults appDefaultValues();

// The contract's Program rows: the matrices, cameraPosition, resolution,
// mouse, frame, time and the samplers normalMap and lightProbe. The table
// shows them read-only and never sets them.
bool isAppFed(std::string_view name);
const std::vector<std::string>& appFedNames();

// Group names: the contract's, and Other for a uniform that is neither the
// contract's nor in a @group.
inline constexpr const char* kGroupMaterial = render::kGroupMaterial;
inline constexpr const char* kGroupLight = render::kGroupLight;
inline constexpr const char* kGroupHeightField = render::kGroupHeightField;
inline constexpr const char* kGroupTime = render::kGroupTime;
inline constexpr const char* kGroupOther = "Other";
inline constexpr const char* kGroupApp = render::kGroupApp;

// The group of a uniform without a @group: the contract's, else Set by the
// app for an app-fed name, else Other.
std::string defaultGroup(std::string_view name);

// Display order, group by group: the contract's groups up to Time, then
// @group names in the order they first appear in the source (customGroups),
// then Other, then Set by the app; within a group the contract's order
// (contractRank, 1000 for a name it does not have), then source order.
int groupRank(std::string_view group, const std::vector<std::string>& customGroups);
int contractRank(std::string_view name);

}  // namespace ps::live
