#pragma once
// Reading a Wavefront OBJ file for the scene: the file's size is checked
// before it is read, and its text is refused if it is not text, so a wrong
// file given by mistake is named as such (render/obj_mesh.h parses it).
#include <cstdint>
#include <filesystem>

#include "base/result.h"
#include "render/obj_mesh.h"

namespace ps::live {

inline constexpr std::uintmax_t kMaxObjFileBytes = 256u << 20;

// "boat.obj: cannot read it: No such file or directory", "big.obj is 300 MiB;
// this program reads OBJ files of up to 256 MiB", or parseObj's words.
Result<render::ObjMesh> loadObjFile(const std::filesystem::path& file, const render::ObjOptions& options = {});

}  // namespace ps::live
