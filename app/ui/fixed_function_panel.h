#pragma once
// The light and material a course shader reads from fixed-function state
// (gl_LightSource[0], gl_FrontMaterial; render/fixed_function.h), as widgets
// in the Uniforms panel. Such a shader declares none of the contract's
// uniforms, so these are the values it is fed: the scene's own light and
// material, which also go to `render` and the export record's defaults.
#include "render/scene_params.h"

namespace ps::ui {

// A "Fixed-function state" section; true when a value changed.
bool drawFixedFunctionState(render::SceneParams& params);

}  // namespace ps::ui
