#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "live/time_control.h"
#include "render/scene_params.h"
#include "ui/file_drop.h"
#include "ui/workspace.h"

namespace ps::ui {

// Every uniform the program declares, as a widget, grouped (Material, Light,
// Height field, Time, the rest), with a reset per uniform, the time controls,
// and preset save and load. Returns true when a value changed.
// drops (if given) learns where the texture fields are, for files dropped
// on the window.
// fixedFunction (if given) is the light and material a course shader reads
// from fixed-function state: shown as widgets when the program reads it.
bool drawUniformsPanel(Workspace& ws, live::TimeControl& time, DropTargets* drops = nullptr,
                       render::SceneParams* fixedFunction = nullptr);

// Loads `file` into texture field i (0 normal map, 1 light probe) as typing
// it there and pressing Enter does; the field shows the outcome.
void loadTextureField(Workspace& ws, std::size_t i, const std::string& file);

// Once the light probe's "Make a mirror-ball probe" is done, loads the new
// file into the slot, or shows why there is none; true when it finished.
// Call every frame: the Textures section may be closed meanwhile.
bool finishProbeConversion(Workspace& ws);

// Draws a sampler2D's texture slot (ui/texture_slot.h); true when it changed.
using TextureSlotDrawer = std::function<bool(const live::UniformEntry&)>;

// The panel's body without the window or the presets: the groups of widgets
// and the time controls. Needs only an ImGui frame, so it is testable with
// ImGui's null backend. Without a drawer a texture slot shows its unit.
bool drawUniformControls(live::UniformTable& table, live::TimeControl& time, bool shaderUsesTime,
                         const TextureSlotDrawer& textureSlot = {});

}  // namespace ps::ui
