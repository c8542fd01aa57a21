#pragma once
// A texture slot in a preset's JSON ({"texture": FILE, "hash": ...}) and
// the paths it holds. Part of the presets (preset.h).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "base/result.h"
#include "uniforms/preset.h"

namespace ps::live {

nlohmann::ordered_json textureJson(const TextureChoice& choice);
// Fails in words ("wood: a texture slot is {"texture": FILE, "hash": ...}")
// on an object without a "texture" string.
Result<TextureChoice> textureFromJson(const std::string& uniform, const nlohmann::ordered_json& value);

// file relative to folder where it can be written so (both made absolute);
// the absolute path otherwise.
std::filesystem::path relativeTo(const std::filesystem::path& file, const std::filesystem::path& folder);

}  // namespace ps::live
