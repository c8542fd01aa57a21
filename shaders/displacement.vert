#version 330 core
// Displacement mapping: moves each vertex along its normal by a water-like
// height field h, then rebuilds the normal from finite differences of h, as
// the handout's Step 2 describes.
//
// h is a function of the surface point, not of its uv: the point's x and z
// stand where the plane's u and v would (x = 2u - 1, z = 1 - 2v), and its y
// is 0 on the plane, so there it is the handout's h(u, v) exactly. On a mesh whose uv squares meet
// at seams (each teapot patch has its own) the two copies of a seam vertex
// are at one point and move together, so no crack opens; and the waves keep
// the plane's size on any mesh instead of repeating in every patch. The
// differences are taken along the mesh's own tangent and bitangent, so the
// normal is right on any surface, not only on the plane.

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
// Object units; the plane's 2 units span uv's 1, so this is the handout's
// uv step of 1/1024 there.
const float DELTA = 2.0 / 1024.0;

vec2 planeUv(vec3 p) { return vec2(p.x * 0.5 + 0.5, 0.5 - p.z * 0.5); }

// Four travelling waves of falling weight and rising frequency, each in its
// own direction, so crests cross and no grid pattern shows. The weights sum
// to 1, so |h| <= heightAmplitude. Each wave also climbs with the point's
// height y (in the same units as x and z), which is 0 all over the plane:
// there h is the handout's h(u, v) unchanged, and on a curved mesh's upright
// sides (the teapot's walls) the crests slant instead of standing as
// vertical stripes.
float height(vec3 p) {
    vec3 q = vec3(planeUv(p), 0.5 * p.y) * heightFrequency;
    float h = 0.50 * sin(TAU * dot(q, vec3(0.96, 0.28, 0.61)) + 1.1 * time)
            + 0.28 * sin(TAU * 1.7 * dot(q, vec3(-0.42, 0.91, -0.55)) + 1.7 * time)
            + 0.15 * sin(TAU * 2.9 * dot(q, vec3(0.64, -0.77, 0.83)) + 2.3 * time + 1.3)
            + 0.07 * sin(TAU * 5.3 * dot(q, vec3(-0.98, -0.20, 0.47)) + 3.1 * time + 0.4);
    return heightAmplitude * h;
}

void main() {
    vec3 N = normalize(normal);
    vec3 T = normalize(tangent.xyz - N * dot(N, tangent.xyz));
    float handedness = tangent.w < 0.0 ? -1.0 : 1.0;
    vec3 B = cross(N, T) * handedness;

    float h = height(position);
    // Central differences along T and B: the same cost as the handout's
    // one-sided ones with a second-order error.
    float dhdt = (height(position + T * DELTA) - height(position - T * DELTA)) / (2.0 * DELTA);
    float dhdb = (height(position + B * DELTA) - height(position - B * DELTA)) / (2.0 * DELTA);

    // The displaced surface P = P0 + h N, differentiated along T and B;
    // cross(T, B) is N times the handedness.
    vec3 dPdt = T + N * dhdt;
    vec3 dPdb = B + N * dhdb;
    vec3 displacedNormal = normalize(cross(dPdt, dPdb)) * handedness;

    vec3 displaced = position + N * h;
    mat3 linear = mat3(modelMatrix);
    vWorldPosition = (modelMatrix * vec4(displaced, 1.0)).xyz;
    vNormal = worldNormalMatrix * displacedNormal;
    vTangent = vec4(linear * normalize(dPdt), tangent.w);
    vUv = uv;
    gl_Position = mvp * vec4(displaced, 1.0);
}
