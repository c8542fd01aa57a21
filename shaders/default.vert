#version 330 core
// The default vertex shader: transforms the vertex and hands the fragment
// shader everything it needs in world space.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;  // w: handedness, B = cross(N, T) * w

uniform mat4 modelMatrix;
uniform mat3 worldNormalMatrix;  // normals to world space, right under uneven scale
uniform mat4 mvp;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

void main() {
    // Tangents follow the surface (the model matrix), normals stay
    // perpendicular to it (its inverse transpose), under any scale.
    mat3 linear = mat3(modelMatrix);
    vWorldPosition = (modelMatrix * vec4(position, 1.0)).xyz;
    vNormal = worldNormalMatrix * normal;
    vTangent = vec4(linear * tangent.xyz, tangent.w);
    vUv = uv;
    gl_Position = mvp * vec4(position, 1.0);
}
