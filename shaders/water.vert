#version 330 core
// Water (the handout's extensions 1 and 2): a sum of Gerstner waves on the
// plane. Each wave moves a point of the resting surface round a circle: up
// and down by its amplitude, and back and forth along its heading by the
// choppiness times that, so crests sharpen and troughs flatten. Deep
// water's dispersion relation, omega^2 = g k, sets each wave's speed from
// its length. The normal comes from the analytic derivatives of the moved
// point with respect to the resting one. displacement.vert keeps the
// handout's finite differences.
//
// app/render/water_waves.h computes the same waves on the CPU, so that an
// object can float on them; tests/gl/test_water.cpp holds the two equal.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;

uniform mat4 modelMatrix;
uniform mat3 worldNormalMatrix;  // normals to world space, right under uneven scale
uniform mat4 mvp;
uniform float heightAmplitude;  // @range(0, 0.2) @label(amplitude) world units; the waves' heights sum to this
uniform float heightFrequency;  // @range(0.5, 16) @label(frequency) crests of the longest wave across the plane
uniform float time;             // seconds
uniform float windAngle;   // @range(-180, 180) @default(30) @group(Water) @label(wind heading, degrees)
uniform float choppiness;  // @range(0, 1) @default(0.5) @group(Water) 0: sines, 1: the sharpest crests that do not fold

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

const float TAU = 6.28318530718;
// The plane (2 units across) reads as a pool 20 m across.
const float GRAVITY = 9.81 / 10.0;
const int WAVES = 4;
// length (times the longest), share of the amplitude, heading from the
// wind's (degrees), phase (radians).
const vec4 SPECTRUM[WAVES] = vec4[](vec4(1.00, 0.50, 0.0, 0.0), vec4(0.61, 0.27, 23.0, 1.3),
                                    vec4(0.37, 0.15, -31.0, 2.1), vec4(0.22, 0.08, 57.0, 0.4));

struct Wave {
    vec2 direction;
    float k;  // radians per world unit
    float amplitude;
    float omega;
    float phase;
};

Wave wave(int i) {
    vec4 s = SPECTRUM[i];
    float heading = radians(windAngle + s.z);
    float k = TAU / (2.0 / heightFrequency * s.x);
    return Wave(vec2(cos(heading), -sin(heading)), k, heightAmplitude * s.y, sqrt(GRAVITY * k), s.w);
}

void main() {
    // At most the choppiness that keeps the surface from folding over.
    float steepness = 0.0;
    for (int i = 0; i < WAVES; ++i) {
        Wave w = wave(i);
        steepness += w.k * w.amplitude;
    }
    float q = clamp(choppiness, 0.0, 1.0);
    if (steepness > 0.0) q = min(q, 1.0 / steepness);

    vec2 rest = position.xz;
    vec3 p = position;
    vec3 dx = vec3(1.0, 0.0, 0.0);  // d p / d rest.x
    vec3 dz = vec3(0.0, 0.0, 1.0);  // d p / d rest.y
    for (int i = 0; i < WAVES; ++i) {
        Wave w = wave(i);
        float theta = w.k * dot(w.direction, rest) - w.omega * time + w.phase;
        float c = cos(theta), s = sin(theta);
        float side = q * w.amplitude;
        p += vec3(side * w.direction.x * c, w.amplitude * s, side * w.direction.y * c);
        float ka = w.k * w.amplitude, ks = w.k * side;
        dx += vec3(-ks * w.direction.x * w.direction.x * s, ka * w.direction.x * c,
                   -ks * w.direction.y * w.direction.x * s);
        dz += vec3(-ks * w.direction.x * w.direction.y * s, ka * w.direction.y * c,
                   -ks * w.direction.y * w.direction.y * s);
    }
    vec3 n = normalize(cross(dz, dx));

    mat3 linear = mat3(modelMatrix);
    vWorldPosition = (modelMatrix * vec4(p, 1.0)).xyz;
    vNormal = worldNormalMatrix * n;
    // Along +u (the plane's +x), on the moved surface.
    vTangent = vec4(linear * normalize(dx), tangent.w);
    vUv = uv;
    gl_Position = mvp * vec4(p, 1.0);
}
