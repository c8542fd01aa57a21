#pragma once
// Replacing a file's contents so that no reader ever sees half of them: the
// text goes to a temporary file in the same directory (same file system, so
// the rename is atomic), is flushed to disk, takes the old file's mode, and
// is renamed over the original.
#include <filesystem>
#include <string_view>

#include "base/result.h"

namespace ps::live {

Status writeFileAtomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace ps::live
