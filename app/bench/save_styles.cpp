#include "bench/save_styles.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <thread>

#include "watch/atomic_write.h"

namespace ps::bench {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The pause between the three pieces of the "pieces" style.
constexpr auto kPieceGap = 2ms;

std::string errnoText(const fs::path& path, const char* what) {
  return std::string(what) + " " + path.string() + ": " + std::strerror(errno);
}

Status writeAll(int fd, std::string_view data, const fs::path& path) {
  while (!data.empty()) {
    const ssize_t n = ::write(fd, data.data(), data.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errnoText(path, "cannot write"));
    }
    data.remove_prefix(std::size_t(n));
  }
  return {};
}

Status closeFd(int fd, const fs::path& path) {
  if (::close(fd) != 0) return fail(errnoText(path, "cannot close"));
  return {};
}

// Writes `text` into an open descriptor in `pieces` parts, `gap` apart.
Status writeAndClose(int fd, const fs::path& path, std::string_view text, int pieces, std::chrono::milliseconds gap) {
  const std::size_t step = (text.size() + pieces - 1) / pieces;
  for (int i = 0; i < pieces && !text.empty(); ++i) {
    if (i > 0) std::this_thread::sleep_for(gap);
    const std::string_view part = text.substr(0, std::min(step, text.size()));
    if (auto written = writeAll(fd, part, path); !written) {
      ::close(fd);
      return written;
    }
    text.remove_prefix(part.size());
  }
  return closeFd(fd, path);
}

}  // namespace

const char* styleKey(SaveStyle s) {
  switch (s) {
    case SaveStyle::InPlace: return "in_place";
    case SaveStyle::Rename: return "rename";
    case SaveStyle::Pieces: return "pieces";
    case SaveStyle::Recreate: return "recreate";
    case SaveStyle::Undo: return "undo";
  }
  return "?";
}

const char* styleLabel(SaveStyle s) {
  switch (s) {
    case SaveStyle::InPlace: return "in place (truncate, write, close)";
    case SaveStyle::Rename: return "temp file + rename";
    case SaveStyle::Pieces: return "truncate + 3 writes 2 ms apart";
    case SaveStyle::Recreate: return "delete + recreate";
    case SaveStyle::Undo: return "undo: in place, back to a text seen before";
  }
  return "?";
}

Status save(SaveStyle style, const fs::path& path, const std::string& text) {
  switch (style) {
    case SaveStyle::InPlace:
    case SaveStyle::Undo:
    case SaveStyle::Pieces: {
      const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
      if (fd < 0) return fail(errnoText(path, "cannot open"));
      return style == SaveStyle::Pieces ? writeAndClose(fd, path, text, 3, kPieceGap)
                                        : writeAndClose(fd, path, text, 1, 0ms);
    }
    case SaveStyle::Rename:
      return live::writeFileAtomically(path, text);
    case SaveStyle::Recreate: {
      if (::unlink(path.c_str()) != 0) return fail(errnoText(path, "cannot delete"));
      const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
      if (fd < 0) return fail(errnoText(path, "cannot create"));
      return writeAndClose(fd, path, text, 1, 0ms);
    }
  }
  return fail("unknown save style");
}

std::string savedText(const std::string& base, std::uint32_t run, SaveStyle style, int save) {
  if (style == SaveStyle::Undo) save %= 2;
  std::string text = base;
  const std::string stamp = "// bench reload: run " + std::to_string(run) + ", " + styleKey(style) + ", save " +
                            std::to_string(save) + "\n";
  const auto firstLineEnd = text.find('\n');
  text.insert(firstLineEnd == std::string::npos ? text.size() : firstLineEnd + 1, stamp);
  const std::string line = "fragColor = vec4(ambient + diffuse + specular, 1.0);";
  if (const auto at = text.find(line); at != std::string::npos) {
    char factor[16];
    std::snprintf(factor, sizeof factor, "%.3f", 0.5 + 0.5 * double((save * 37 + int(style) * 11) % 1000) / 1000.0);
    text.replace(at, line.size(), "fragColor = vec4((ambient + diffuse + specular) * " + std::string(factor) + ", 1.0);");
  }
  return text;
}

}  // namespace ps::bench
