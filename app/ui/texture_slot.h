#pragma once
// A sampler2D's texture slot in the Uniforms panel: a thumbnail of its
// image, the file's name, Open..., Clear, how it is sampled, and why the
// file did not load. Images dropped on it load there (ui/file_drop.h).
#include <string>

#include "ui/file_drop.h"
#include "ui/workspace.h"
#include "uniforms/uniform_entry.h"

namespace ps::ui {

// Draws the slot of one table entry (WidgetKind::Texture). Open... leaves
// its request in ws.textureBrowse for the File commands' dialog; drops (if
// given) learns where the slot is.
void drawTextureSlot(Workspace& ws, const live::UniformEntry& entry, DropTargets* drops);

// Binds file to the uniform's slot, as Open... and a drop do; a file that
// does not load stays a warning in the slot and the Log, and the slot keeps
// what it showed.
void loadUserTexture(Workspace& ws, const std::string& uniform, const std::string& file);

// "mipmap, repeat", with ", sRGB" when @srgb: how a slot samples.
std::string samplingText(const TextureSampling& sampling);

}  // namespace ps::ui
