#include "commands/scene_files.h"

#include "cli/data_paths.h"

namespace ps::commands {

Result<live::SceneFiles> resolveSceneFiles(const cli::SceneFiles& names, StreamCopies& copies) {
  const auto dirs = cli::defaultDataDirs();
  live::SceneFiles files;
  std::string problems;
  auto resolve = [&](const std::string& name, std::filesystem::path& out, std::string_view role,
                     std::string_view extension) {
    // Only the name as given, not the data folders: a pipe is always a
    // path the shell (or the user) just made.
    auto found = !name.empty() && live::isStream(name) ? copies.copy(name, role, extension)
                                                      : cli::resolveDataPath(name, dirs);
    if (found) {
      out = *found;
    } else {
      problems += (problems.empty() ? "" : "\n") + found.error();
    }
  };
  resolve(names.vertex, files.vertex, "vertex shader", ".vert");
  resolve(names.fragment, files.fragment, "fragment shader", ".frag");
  resolve(names.lightProbe, files.lightProbe, "light probe", "");
  resolve(names.normalMap, files.normalMap, "normal map", "");
  if (!names.mesh.empty()) resolve(names.mesh, files.mesh, "mesh", ".obj");
  if (!problems.empty()) return fail(problems);
  return files;
}

}  // namespace ps::commands
