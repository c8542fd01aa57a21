#pragma once
#include <filesystem>
#include <string>

#include "base/result.h"

namespace ps::live {

// The whole file as text; the error names the file and says why it failed.
Result<std::string> readTextFile(const std::filesystem::path& path);

}  // namespace ps::live
