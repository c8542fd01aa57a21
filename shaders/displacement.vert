#version 330 core
// Displacement mapping: moves each vertex along its normal by a water-like
// height field h(u, v, t), then rebuilds the normal from finite differences
// of h, as the handout's Step 2 describes.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;

uniform mat4 modelMatrix;
uniform mat3 worldNormalMatrix;  // normals to world space, right under uneven scale
uniform mat4 mvp;
uniform float heightAmplitude;  // @range(0, 0.2) @label(amplitude) world units; |h| <= amplitude
uniform float heightFrequency;  // @range(0.5, 16) @label(frequency) wave crests across the plane
uniform float time;             // seconds

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

const float TAU = 6.28318530718;
// The plane maps one unit of uv to two world units (it spans -1..1).
const float WORLD_PER_UV = 2.0;
const float DELTA = 1.0 / 1024.0;

// Four travelling waves of falling weight and rising frequency, each in its
// own direction, so crests cross and no grid pattern shows. The weights sum
// to 1, so |h| <= heightAmplitude.
float height(vec2 p) {
    vec2 q = p * heightFrequency;
    float h = 0.50 * sin(TAU * dot(q, vec2(0.96, 0.28)) + 1.1 * time)
            + 0.28 * sin(TAU * 1.7 * dot(q, vec2(-0.42, 0.91)) + 1.7 * time)
            + 0.15 * sin(TAU * 2.9 * dot(q, vec2(0.64, -0.77)) + 2.3 * time + 1.3)
            + 0.07 * sin(TAU * 5.3 * dot(q, vec2(-0.98, -0.20)) + 3.1 * time + 0.4);
    return heightAmplitude * h;
}

void main() {
    vec3 N = normalize(normal);
    vec3 T = normalize(tangent.xyz - N * dot(N, tangent.xyz));
    vec3 B = cross(N, T) * (tangent.w < 0.0 ? -1.0 : 1.0);

    float h = height(uv);
    // Central differences: the same cost as the handout's one-sided ones
    // with a second-order error.
    float dhdu = (height(uv + vec2(DELTA, 0.0)) - height(uv - vec2(DELTA, 0.0))) / (2.0 * DELTA);
    float dhdv = (height(uv + vec2(0.0, DELTA)) - height(uv - vec2(0.0, DELTA))) / (2.0 * DELTA);

    // dP/du and dP/dv of P(u, v) = P0(u, v) + h(u, v) N.
    vec3 dPdu = T * WORLD_PER_UV + N * dhdu;
    vec3 dPdv = B * WORLD_PER_UV + N * dhdv;
    vec3 displacedNormal = normalize(cross(dPdu, dPdv));

    vec3 displaced = position + N * h;
    mat3 linear = mat3(modelMatrix);
    vWorldPosition = (modelMatrix * vec4(displaced, 1.0)).xyz;
    vNormal = worldNormalMatrix * displacedNormal;
    vTangent = vec4(linear * normalize(dPdu), tangent.w);
    vUv = uv;
    gl_Position = mvp * vec4(displaced, 1.0);
}
