#pragma once
// Finding shaders and images from anywhere: a relative path is tried in the
// current directory first, then in each data directory, so the program runs
// from the build tree, from an install, or from the user's own folder.
#include <filesystem>
#include <string>
#include <vector>

#include "base/result.h"

namespace ps::cli {

// Next to the executable (../share/ProgrammableShading), the install prefix,
// and the source tree the binary was built from, in that order.
std::vector<std::filesystem::path> defaultDataDirs();

// The first place that has something by that name decides: a regular file
// there is the answer; a directory (or a device, a socket) there is an error
// that says so ("adir is a directory, not a file"), not a reason to look on.
// Only when no place has the name: "cannot find NAME; looked in: ...".
Result<std::filesystem::path> resolveDataPath(const std::string& path,
                                              const std::vector<std::filesystem::path>& dataDirs);

}  // namespace ps::cli
