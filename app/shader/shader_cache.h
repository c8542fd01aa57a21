#pragma once
// Turns Mesa's shader cache on for this program, in a directory of its own,
// with our memory of the driver's logs beside it (driver_log_memory.h).
//
// Why a directory of its own: a warning is kept only for a text we compiled.
// In Mesa's shared cache a text first compiled by another program would come
// back empty with nobody having kept its words; in ours, every text was
// compiled by us, its log filed. Deleting the one directory forgets both.
// A choice the user made in the environment (MESA_SHADER_CACHE_DISABLE or
// MESA_SHADER_CACHE_DIR) is kept.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ps::live {

struct ShaderCachePlan {
  // Variables to set before the first GL context, name and value.
  std::vector<std::pair<std::string, std::string>> set;
  // The directory to make first: Mesa makes only the last part of its path.
  std::filesystem::path makeDirectory;
  // Where the driver's logs go; empty when the cache stays off.
  std::filesystem::path driverLogs;
};

// From the environment, read through `env` (nullopt: not set): the cache
// lives in $XDG_CACHE_HOME/programmable-shading, else
// $HOME/.cache/programmable-shading; with neither, Mesa's cache is turned
// off, as it was before this memory existed.
ShaderCachePlan planShaderCache(const std::function<std::optional<std::string>(const char*)>& env);

// Carries out planShaderCache() on this process's environment. Call before
// any GL context is made. Returns where the driver's logs go (empty: the
// cache is off, because no directory could be made or none is known).
std::filesystem::path setUpShaderCache();

// Turns Mesa's cache off for this process, whatever the environment said
// (the benchmarks that must not time the cache, the GL tests).
void turnShaderCacheOff();

}  // namespace ps::live
