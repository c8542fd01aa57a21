#include "uniforms/uniform_groups.h"

#include <algorithm>

namespace ps::live {

AppDefaults appDefaultValues() {
  const render::SceneParams params = render::defaultSceneParams();
  AppDefaults out;
  for (const auto& row : render::contractUniforms()) {
    if (row.setBy == render::SetBy::User) out.emplace(std::string(row.name), render::paramValue(row, params));
  }
  return out;
}

const std::vector<std::string>& appFedNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& row : render::contractUniforms()) {
      if (row.setBy == render::SetBy::Program) out.emplace_back(row.name);
    }
    return out;
  }();
  return names;
}

bool isAppFed(std::string_view name) {
  const auto* row = render::findContractUniform(name);
  return row && row->setBy == render::SetBy::Program;
}

std::string defaultGroup(std::string_view name) {
  if (const auto* row = render::findContractUniform(name)) return std::string(row->group);
  return kGroupOther;
}

int groupRank(std::string_view group, const std::vector<std::string>& customGroups) {
  // The contract's groups in its order; Set by the app goes last, after the
  // user's own groups and Other.
  int rank = 0;
  std::vector<std::string_view> contractGroups;
  for (const auto& row : render::contractUniforms()) {
    if (row.group == kGroupApp) continue;
    if (std::find(contractGroups.begin(), contractGroups.end(), row.group) == contractGroups.end())
      contractGroups.push_back(row.group);
  }
  for (auto g : contractGroups) {
    if (g == group) return rank;
    ++rank;
  }
  if (auto it = std::find(customGroups.begin(), customGroups.end(), group); it != customGroups.end())
    return rank + int(it - customGroups.begin());
  constexpr int kLast = 1000000;
  return group == kGroupApp ? kLast + 1 : kLast;  // Other, or a group nobody named
}

int contractRank(std::string_view name) {
  const auto* row = render::findContractUniform(name);
  if (!row) return 1000;
  int rank = 0;
  for (const auto& r : render::contractUniforms()) {
    if (&r == row) return rank;
    if (r.group == row->group) ++rank;
  }
  return rank;
}

}  // namespace ps::live
