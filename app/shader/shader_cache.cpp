#include "shader/shader_cache.h"

#include <cstdlib>
#include <system_error>

namespace ps::live {

namespace {

constexpr const char* kDisable = "MESA_SHADER_CACHE_DISABLE";
constexpr const char* kDir = "MESA_SHADER_CACHE_DIR";

}  // namespace

ShaderCachePlan planShaderCache(const std::function<std::optional<std::string>(const char*)>& env) {
  ShaderCachePlan plan;
  std::filesystem::path root;
  const auto xdg = env("XDG_CACHE_HOME");
  const auto home = env("HOME");
  // The XDG rule: a relative XDG_CACHE_HOME is to be ignored.
  if (xdg && std::filesystem::path(*xdg).is_absolute()) {
    root = std::filesystem::path(*xdg) / "programmable-shading";
  } else if (home && std::filesystem::path(*home).is_absolute()) {
    root = std::filesystem::path(*home) / ".cache" / "programmable-shading";
  }
  const bool userChose = env(kDisable).has_value();
  if (root.empty()) {
    if (!userChose) plan.set.emplace_back(kDisable, "true");
    return plan;
  }
  plan.driverLogs = root / "driver-logs";
  plan.makeDirectory = root;
  if (!env(kDir)) plan.set.emplace_back(kDir, (root / "mesa").string());
  return plan;
}

std::filesystem::path setUpShaderCache() {
  ShaderCachePlan plan = planShaderCache([](const char* name) -> std::optional<std::string> {
    const char* value = std::getenv(name);
    return value ? std::optional<std::string>(value) : std::nullopt;
  });
  if (!plan.makeDirectory.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(plan.makeDirectory, ec);
    if (ec) {
      // Nowhere to keep the logs: a cache would lose warnings, so none.
      turnShaderCacheOff();
      return {};
    }
  }
  for (const auto& [name, value] : plan.set) setenv(name.c_str(), value.c_str(), 1);
  return plan.driverLogs;
}

void turnShaderCacheOff() { setenv(kDisable, "true", 1); }

}  // namespace ps::live
