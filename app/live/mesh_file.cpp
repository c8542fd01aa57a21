#include "live/mesh_file.h"

#include "watch/text_file.h"

namespace ps::live {

Result<render::ObjMesh> loadObjFile(const std::filesystem::path& file, const render::ObjOptions& options) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) return fail(file.string() + ": there is no such file");
  if (!std::filesystem::is_regular_file(status)) return fail(file.string() + " is not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec) return fail(file.string() + ": cannot tell its size: " + ec.message());
  if (bytes > kMaxObjFileBytes)
    return fail(file.string() + " is " + std::to_string(bytes >> 20) + " MiB; this program reads OBJ files of up to " +
                std::to_string(kMaxObjFileBytes >> 20) + " MiB");
  auto text = readTextFileAs(file, "a Wavefront OBJ text");
  if (!text) return fail(text.error());
  return render::parseObj(*text, file.string(), options);
}

}  // namespace ps::live
