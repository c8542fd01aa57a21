#include "ui/file_drop.h"

#include <system_error>

#include "ui/file_listing.h"

namespace ps::ui {

DropKind classifyDrop(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return DropKind::Folder;
  const auto filters = standardFilters();
  if (filters[kShaderFilter].accepts(file)) return DropKind::Shader;
  if (filters[kImageFilter].accepts(file)) return DropKind::Image;
  if (filters[kMeshFilter].accepts(file)) return DropKind::Mesh;
  return DropKind::Other;
}

namespace {

// Where an image dropped at x, y goes: a field (its index) or a slot (its
// uniform's name).
struct Target {
  std::size_t field = 0;
  std::string uniform;
};

std::optional<Target> targetUnder(float x, float y, const DropTargets& targets) {
  for (std::size_t i = 0; i < targets.textureFields.size(); ++i) {
    if (targets.textureFields[i] && targets.textureFields[i]->contains(x, y)) return Target{i, {}};
  }
  for (const auto& [uniform, rect] : targets.textureSlots)
    if (rect.contains(x, y)) return Target{0, uniform};
  return std::nullopt;
}

DropStep message(const std::filesystem::path& file, std::string why) {
  return {DropStep::What::Message, file, 0, file.filename().string() + ": " + std::move(why)};
}

}  // namespace

std::vector<DropStep> routeDrop(const std::vector<std::filesystem::path>& files, float x, float y,
                                const DropTargets& targets) {
  std::vector<DropStep> steps;
  const auto field = targetUnder(x, y, targets);
  bool fieldTaken = false;
  for (const auto& file : files) {
    switch (classifyDrop(file)) {
      case DropKind::Shader: steps.push_back({DropStep::What::OpenInEditor, file, 0, {}}); break;
      case DropKind::Image:
        if (field && !fieldTaken) {
          if (field->uniform.empty()) steps.push_back({DropStep::What::SetTexture, file, field->field, {}});
          else steps.push_back({DropStep::What::SetUserTexture, file, 0, {}, field->uniform});
          fieldTaken = true;
        } else if (field) {
          steps.push_back(message(file, "not loaded: a texture field takes one image, and another was dropped first"));
        } else {
          steps.push_back(message(file, "is an image; drop it on a sampler2D's texture slot, or on the normal map or "
                                        "light probe field (Uniforms panel, Textures), to use it there"));
        }
        break;
      case DropKind::Mesh: steps.push_back({DropStep::What::SetMesh, file, 0, {}}); break;
      case DropKind::Folder: steps.push_back(message(file, "is a folder; drop shader, image or OBJ files instead")); break;
      case DropKind::Other:
        steps.push_back(message(file, "was not opened: it is neither a shader (.vert .frag .glsl), an image "
                                      "(.png .jpg .jpeg .exr .hdr .tif .tiff) nor a mesh (.obj)"));
        break;
    }
  }
  return steps;
}

}  // namespace ps::ui
