#pragma once
// A shader or image given as a pipe (`<(generate.sh)`, /dev/stdin, a FIFO)
// can be read only once, but everything after the command line reads its
// inputs by path, more than once: the compiler, the watcher, the record's
// hash, the editor. So each such input is read whole (watch/stream_read.h)
// into a regular file, and the rest of the program gets that file's path.
//
// `render` copies into a private temporary folder that goes when the
// command ends. The window keeps its copies in the user's cache folder,
// because the editor opens them and a user's edits must outlive the
// session; it says where they are.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "watch/stream_read.h"

namespace ps::commands {

class StreamCopies {
 public:
  // Copies under the system's temporary folder, removed by the destructor.
  static StreamCopies temporary(live::StreamLimits limits = {});
  // Copies under $XDG_CACHE_HOME (or ~/.cache)/ProgrammableShading/from-pipes,
  // kept.
  static StreamCopies kept(live::StreamLimits limits = {});

  StreamCopies(StreamCopies&& other) noexcept;
  StreamCopies& operator=(StreamCopies&&) = delete;
  StreamCopies(const StreamCopies&) = delete;
  StreamCopies& operator=(const StreamCopies&) = delete;
  ~StreamCopies();

  // Reads `stream` to its end and writes it to a new file named after the
  // role ("fragment-shader-1.frag"); images get the extension their first
  // bytes say (PNG, JPEG, EXR, HDR, TIFF), so any decoder can tell them.
  // Fails in words when the stream cannot be read (readStream's errors) or
  // the copy cannot be written.
  Result<std::filesystem::path> copy(const std::filesystem::path& stream, std::string_view role,
                                     std::string_view extension);

  // "the fragment shader /dev/fd/63 is a pipe, read once into <copy>", one
  // line per copy, for the caller to say.
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  StreamCopies(std::filesystem::path root, bool removeAtEnd, live::StreamLimits limits);
  Result<std::filesystem::path> folder();

  std::filesystem::path root_;  // where folder() makes this run's own folder
  std::filesystem::path dir_;   // this run's folder; empty until the first copy
  bool removeAtEnd_ = true;
  live::StreamLimits limits_;
  int count_ = 0;
  std::vector<std::string> notes_;
};

// ".png", ".jpg", ".exr", ".hdr", ".tif" by the file's first bytes; "" when
// none matches.
std::string imageExtensionOf(std::string_view bytes);

}  // namespace ps::commands
