#include "uniforms/preset_textures.h"

#include <cctype>

#include "uniforms/glsl_declarations.h"

namespace ps::live {

nlohmann::ordered_json textureJson(const TextureChoice& choice) {
  nlohmann::ordered_json out = {{"texture", choice.file.generic_string()}};
  if (!choice.hash.empty()) out["hash"] = choice.hash;
  return out;
}

Result<TextureChoice> textureFromJson(const std::string& uniform, const nlohmann::ordered_json& value) {
  const auto file = value.find("texture");
  if (file == value.end() || !file->is_string() || file->get<std::string>().empty())
    return fail(uniform + ": a texture slot is {\"texture\": \"FILE\", \"hash\": \"...\"}, and this one names no file");
  TextureChoice out;
  out.uniform = uniform;
  out.file = file->get<std::string>();
  const auto hash = value.find("hash");
  if (hash != value.end() && hash->is_string()) out.hash = hash->get<std::string>();
  return out;
}

std::filesystem::path relativeTo(const std::filesystem::path& file, const std::filesystem::path& folder) {
  std::error_code ec;
  const auto absoluteFile = std::filesystem::absolute(file, ec).lexically_normal();
  const auto absoluteFolder = std::filesystem::absolute(folder.empty() ? "." : folder, ec).lexically_normal();
  auto relative = absoluteFile.lexically_relative(absoluteFolder);
  return relative.empty() ? absoluteFile : relative;
}

std::string setArgumentName(std::string_view argument) {
  const auto equals = argument.find('=');
  if (equals == std::string_view::npos) return {};
  return std::string(glsl::trim(argument.substr(0, equals)));
}

Result<std::pair<std::string, std::filesystem::path>> parseTextureSetArgument(std::string_view argument) {
  const std::string quoted = "--set " + std::string(argument);
  const auto equals = argument.find('=');
  if (equals == std::string_view::npos) return fail(quoted + ": expected NAME=FILE, e.g. --set wood=textures/wood.png");
  const std::string name = setArgumentName(argument);
  if (name.empty()) return fail(quoted + ": the uniform name before '=' is missing");
  // The file as the shell gave it: spaces inside a name are the file's own.
  const std::string_view file = argument.substr(equals + 1);
  if (glsl::trim(file).empty()) return fail(quoted + ": no image file after '='");
  return std::pair(name, std::filesystem::path(std::string(file)));
}

}  // namespace ps::live
