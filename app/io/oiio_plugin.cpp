#include "io/oiio_plugin.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace ps::io::detail {

namespace fs = std::filesystem;

namespace {

fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::string listed(const std::vector<fs::path>& paths) {
  std::string out;
  for (std::size_t i = 0; i < paths.size(); ++i)
    out += (i == 0 ? "" : i + 1 == paths.size() ? " or " : ", ") + paths[i].string();
  return out;
}

}  // namespace

std::vector<fs::path> pluginCandidates() {
  const char* chosen = std::getenv(kPluginVariable);
  if (chosen != nullptr && *chosen != '\0') return {fs::path(chosen)};
  std::vector<fs::path> out;
  const fs::path dir = executableDir();
  if (!dir.empty()) {
    out.push_back(dir / kPluginFileName);
    out.push_back((dir / PS_PLUGIN_INSTALL_RELATIVE / kPluginFileName).lexically_normal());
  }
  const fs::path built = PS_OIIO_BUILD_PATH;
  if (std::find(out.begin(), out.end(), built) == out.end()) out.push_back(built);
  return out;
}

Result<const plugin::OiioBackend*> oiioBackend(const std::string& need) {
  const std::string lead = need + " needs OpenImageIO, which this program loads from its plugin " + kPluginFileName;
  const std::vector<fs::path> candidates = pluginCandidates();
  fs::path found;
  std::error_code ec;
  for (const fs::path& candidate : candidates)
    if (fs::is_regular_file(candidate, ec)) {
      found = candidate;
      break;
    }
  if (found.empty()) {
    const bool chosen = std::getenv(kPluginVariable) != nullptr && *std::getenv(kPluginVariable) != '\0';
    return fail(lead + "; there is none at " + listed(candidates) +
                (chosen ? std::string(" (named by ") + kPluginVariable + ")"
                        : std::string(" (") + kPluginVariable + " may name it)"));
  }
  void* module = ::dlopen(found.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr) {
    const char* why = ::dlerror();
    return fail(lead + ", and " + found.string() + " could not be loaded: " + (why ? why : "unknown reason") +
                " (is OpenImageIO installed? On Debian: libopenimageio2.4)");
  }
  auto entry = reinterpret_cast<PsOiioEntryPoint>(::dlsym(module, plugin::kOiioEntryPoint));
  const plugin::OiioBackend* backend = entry != nullptr ? entry() : nullptr;
  if (backend == nullptr) return fail(lead + ", and " + found.string() + " is not that plugin");
  if (backend->abiVersion != plugin::kOiioAbiVersion)
    return fail(lead + ", and " + found.string() + " is from another build (plugin interface " +
                std::to_string(backend->abiVersion) + ", this program's " + std::to_string(plugin::kOiioAbiVersion) +
                ")");
  return backend;
}

}  // namespace ps::io::detail
