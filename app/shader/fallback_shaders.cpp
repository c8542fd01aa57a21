#include "shader/fallback_shaders.h"

namespace ps::live {

std::string_view fallbackVertexShader() {
  return R"glsl(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)glsl";
}

std::string_view fallbackFragmentShader() {
  return R"glsl(#version 330 core
out vec4 fragColor;
void main() {
    // Screen-space stripes: they stay put while the camera moves, which no
    // real material does.
    float band = mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 16.0), 2.0);
    fragColor = vec4(mix(vec3(0.0), vec3(1.0, 0.0, 1.0), band), 1.0);
}
)glsl";
}

}  // namespace ps::live
