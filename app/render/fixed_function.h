#pragma once
// Course shaders written for fixed-function OpenGL (#version 110/120) read
// their matrices, light and material from GL state, not from uniforms:
// gl_ModelViewMatrix, gl_ProjectionMatrix, gl_NormalMatrix,
// gl_LightSource[0], gl_FrontMaterial, and the attributes gl_Vertex,
// gl_Normal and gl_MultiTexCoord0. On a compatibility-profile context this
// feeds that state from the same values the shader contract's uniforms get,
// so such a shader draws the picture its #version 330 core twin draws.
// A core-profile context keeps none of it: there these do nothing, and the
// Log says what the shader reads (shader/legacy_builtins.h).
#include "render/scene_params.h"
#include "render/shader_contract.h"

namespace ps::render {

// The matrices (projection; modelview = view * model), light 0 and the front
// and back material, for a program that reads them
// (gl::Program::readsFixedFunctionState). The light's position goes in
// through the view matrix alone, as glLightfv would have stored it: in eye
// space. The global ambient light (gl_LightModel.ambient) is zero, so the
// contract's one light is the only light.
void feedFixedFunctionState(const FrameValues& values, const SceneParams& params);

}  // namespace ps::render
