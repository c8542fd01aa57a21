#include "commands/scene_files.h"

#include "cli/data_paths.h"

namespace ps::commands {

Result<live::SceneFiles> resolveSceneFiles(const cli::SceneFiles& names) {
  const auto dirs = cli::defaultDataDirs();
  live::SceneFiles files;
  std::string problems;
  auto resolve = [&](const std::string& name, std::filesystem::path& out) {
    auto found = cli::resolveDataPath(name, dirs);
    if (found) {
      out = *found;
    } else {
      problems += (problems.empty() ? "" : "\n") + found.error();
    }
  };
  resolve(names.vertex, files.vertex);
  resolve(names.fragment, files.fragment);
  resolve(names.lightProbe, files.lightProbe);
  resolve(names.normalMap, files.normalMap);
  if (!names.mesh.empty()) resolve(names.mesh, files.mesh);
  if (!problems.empty()) return fail(problems);
  return files;
}

}  // namespace ps::commands
