#include "commands/stream_copies.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace ps::commands {

namespace fs = std::filesystem;

namespace {

fs::path cacheRoot() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return fs::path(xdg) / "ProgrammableShading" / "from-pipes";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return fs::path(home) / ".cache" / "ProgrammableShading" / "from-pipes";
  std::error_code ec;
  return fs::temp_directory_path(ec) / "ProgrammableShading-from-pipes";
}

bool startsWith(std::string_view bytes, std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; }

std::string nameOf(std::string_view role) {
  std::string name(role);
  for (char& c : name)
    if (c == ' ') c = '-';
  return name;
}

}  // namespace

std::string imageExtensionOf(std::string_view bytes) {
  if (startsWith(bytes, "\x89PNG\r\n\x1a\n")) return ".png";
  if (startsWith(bytes, "\xff\xd8\xff")) return ".jpg";
  if (startsWith(bytes, std::string_view("\x76\x2f\x31\x01", 4))) return ".exr";
  if (startsWith(bytes, "#?RADIANCE") || startsWith(bytes, "#?RGBE")) return ".hdr";
  if (startsWith(bytes, std::string_view("II*\0", 4)) || startsWith(bytes, std::string_view("MM\0*", 4))) return ".tif";
  return "";
}

StreamCopies::StreamCopies(fs::path root, bool removeAtEnd, live::StreamLimits limits)
    : root_(std::move(root)), removeAtEnd_(removeAtEnd), limits_(limits) {}

StreamCopies StreamCopies::temporary(live::StreamLimits limits) {
  std::error_code ec;
  return StreamCopies(fs::temp_directory_path(ec), true, limits);
}

StreamCopies StreamCopies::kept(live::StreamLimits limits) { return StreamCopies(cacheRoot(), false, limits); }

StreamCopies::StreamCopies(StreamCopies&& other) noexcept
    : root_(std::move(other.root_)),
      dir_(std::exchange(other.dir_, {})),
      removeAtEnd_(other.removeAtEnd_),
      limits_(other.limits_),
      count_(other.count_),
      notes_(std::move(other.notes_)) {}

StreamCopies::~StreamCopies() {
  if (!removeAtEnd_ || dir_.empty()) return;
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

Result<fs::path> StreamCopies::folder() {
  if (!dir_.empty()) return dir_;
  std::error_code ec;
  fs::create_directories(root_, ec);
  // mkdtemp: a fresh folder of our own, so that two runs never share copies
  // and nobody can place a file where we are about to write.
  std::string pattern = (root_ / "ProgrammableShading-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr)
    return fail("cannot make a folder for piped input under " + root_.string() + ": " + std::strerror(errno));
  dir_ = pattern;
  return dir_;
}

Result<fs::path> StreamCopies::copy(const fs::path& stream, std::string_view role, std::string_view extension) {
  auto bytes = live::readStream(stream, limits_);
  if (!bytes) return fail("the " + std::string(role) + ": " + bytes.error());
  auto dir = folder();
  if (!dir) return fail(dir.error());
  const std::string ext = extension.empty() ? imageExtensionOf(*bytes) : std::string(extension);
  const fs::path target = *dir / (nameOf(role) + "-" + std::to_string(++count_) + ext);
  std::ofstream out(target, std::ios::binary);
  out.write(bytes->data(), static_cast<std::streamsize>(bytes->size()));
  out.close();
  if (!out) return fail("cannot write " + target.string() + " (the copy of " + stream.string() + ")");
  notes_.push_back("the " + std::string(role) + " " + stream.string() + " is a pipe; it was read once into " +
                   target.string() +
                   (removeAtEnd_ ? " (removed at the end, so an image's record cannot find it again)" : ""));
  return target;
}

}  // namespace ps::commands
