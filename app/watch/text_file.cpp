#include "watch/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace ps::live {

Result<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return fail("cannot read " + path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return fail("cannot read " + path.string() + ": it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("cannot read " + path.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return fail("cannot read " + path.string() + ": read error");
  return text.str();
}

}  // namespace ps::live
