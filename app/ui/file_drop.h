#pragma once
// Files dropped on the window: what each one is (by its extension, the Open
// dialog's filters) and what dropping it where it landed does. No ImGui
// here, so that tests can route drops without a window.
#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ps::ui {

enum class DropKind { Shader, Image, Mesh, Folder, Other };
DropKind classifyDrop(const std::filesystem::path& file);

struct ScreenRect {
  float minX = 0, minY = 0, maxX = 0, maxY = 0;
  bool contains(float x, float y) const { return x >= minX && x < maxX && y >= minY && y < maxY; }
};

// Where the Uniforms panel drew its normal-map and light-probe fields and
// the texture slots of the shader's own sampler2D uniforms this frame
// (ui/uniforms_panel.cpp, ui/texture_slot.cpp fill it); unset or absent
// where they are not shown.
struct DropTargets {
  std::array<std::optional<ScreenRect>, 2> textureFields;
  std::vector<std::pair<std::string, ScreenRect>> textureSlots;  // uniform, where
};

struct DropStep {
  enum class What { OpenInEditor, SetTexture, SetUserTexture, SetMesh, Message } what = What::Message;
  std::filesystem::path file;
  std::size_t textureField = 0;  // SetTexture: 0 normal map, 1 light probe
  std::string message;           // Message: what happened to file, in words
  std::string uniform = {};      // SetUserTexture: the sampler2D whose slot takes it
};

// x, y: where the pointer was, in window coordinates. Shaders open in the
// editor wherever they land; an image over a texture field or slot is
// loaded there (one per field); an OBJ file becomes the mesh drawn (the last one dropped,
// if several); everything else becomes a message that says why not.
std::vector<DropStep> routeDrop(const std::vector<std::filesystem::path>& files, float x, float y,
                                const DropTargets& targets);

}  // namespace ps::ui
