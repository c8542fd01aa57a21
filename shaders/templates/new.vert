#version 330 core
// A new vertex shader (File > New vertex shader). It follows the shader
// contract (shaders/README.md): the app binds position, normal, uv and
// tangent at locations 0-3 and sets the matrices below before each draw.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;  // w: handedness, B = cross(N, T) * w

uniform mat4 modelMatrix;
uniform mat4 mvp;

// What phong.frag and the other fragment shaders read, in world space.
out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

void main() {
    mat3 linear = mat3(modelMatrix);
    vWorldPosition = (modelMatrix * vec4(position, 1.0)).xyz;
    vNormal = linear * normal;
    vTangent = vec4(linear * tangent.xyz, tangent.w);
    vUv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
