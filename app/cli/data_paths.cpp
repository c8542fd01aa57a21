#include "cli/data_paths.h"

namespace ps::cli {

namespace {

// Why `candidate`, which exists, is no file to read; "" for a regular file.
// Said as soon as one is met, so that "cannot find" is kept for paths that
// are truly missing.
std::string whyNotAFile(const std::string& path, const std::filesystem::path& candidate) {
  std::error_code ec;
  const auto status = std::filesystem::status(candidate, ec);
  if (ec || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) return {};
  const std::string where = candidate.string() == path ? "" : " (" + candidate.string() + ")";
  if (std::filesystem::is_directory(status)) return path + " is a directory, not a file" + where;
  return path + " is not a regular file" + where;
}

}  // namespace

std::vector<std::filesystem::path> defaultDataDirs() {
  std::vector<std::filesystem::path> dirs;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "ProgrammableShading");
  dirs.emplace_back(PS_INSTALL_DATADIR);
  dirs.emplace_back(PS_SOURCE_DIR);
  return dirs;
}

Result<std::filesystem::path> resolveDataPath(const std::string& path,
                                              const std::vector<std::filesystem::path>& dataDirs) {
  if (path.empty()) return fail("an empty file name was given");
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.is_absolute()) {
    if (std::filesystem::is_regular_file(p, ec)) return p;
    if (auto why = whyNotAFile(path, p); !why.empty()) return fail(why);
    return fail("cannot find " + path);
  }
  std::vector<std::filesystem::path> candidates{p};
  for (const auto& dir : dataDirs) candidates.push_back(dir / p);
  std::string tried;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto& candidate = candidates[i];
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
    if (auto why = whyNotAFile(path, candidate); !why.empty()) return fail(why);
    tried += "\n  " + (i == 0 ? std::filesystem::current_path(ec) / p : candidate).string();
  }
  return fail("cannot find " + path + "; looked in:" + tried);
}

}  // namespace ps::cli
