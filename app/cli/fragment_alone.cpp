#include "cli/fragment_alone.h"

#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string_view>

namespace ps::cli {

namespace {

// Enough of any shader to find gl_Position in; a larger file is no shader.
constexpr std::size_t kSniffBytes = 1u << 20;

bool hasExtension(std::string extension, std::initializer_list<std::string_view> of) {
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (std::string_view e : of)
    if (extension == e) return true;
  return false;
}

}  // namespace

bool isFragmentShaderFile(const std::string& path) {
  const std::string extension = std::filesystem::path(path).extension().string();
  if (hasExtension(extension, {".frag", ".fs", ".fsh"})) return true;
  if (hasExtension(extension, {".vert", ".vs", ".vsh"})) return false;
  // Not a pipe or a device, which reading could block on.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string text(kSniffBytes, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  return text.find("gl_Position") == std::string::npos;
}

}  // namespace ps::cli
