#version 330 core
// Environment mapping with a spherical (mirror-ball) light probe, following
// the handout's Step 3: the reflected view ray R, in eye space, is found on
// the orthographic image of a chrome ball. The ball point that reflects R to
// the camera (at +z in eye space) has the normal halfway between R and +z.
// An HDR probe (EXR, Radiance HDR) stays in floats; `exposure` scales it by
// 2^stops, as a camera's exposure would. The sampler picks its mipmap level
// from how fast the lookup moves across the screen (texture()'s implicit
// derivatives of probeUv, a function of R), so a curved mirror blurs the
// probe instead of sparkling.

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform mat4 viewMatrix;
uniform vec3 cameraPosition;
uniform sampler2D normalMap;
uniform sampler2D lightProbe;
uniform float exposure;  // @range(-8, 8) @default(0) @group(Light probe) @label(exposure in stops)

out vec4 fragColor;

vec3 mappedNormal() {
    vec3 N = normalize(vNormal);
    vec3 T = normalize(vTangent.xyz - N * dot(N, vTangent.xyz));
    vec3 B = cross(N, T) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    vec3 m = texture(normalMap, vUv).xyz * 2.0 - 1.0;
    return normalize(mat3(T, B, N) * m);
}

void main() {
    mat3 toEye = mat3(viewMatrix);
    vec3 N = normalize(toEye * mappedNormal());
    vec3 I = normalize(toEye * (vWorldPosition - cameraPosition));
    vec3 R = reflect(I, N);

    // R = -z (straight away from the camera) is the ball's whole rim; any rim
    // point is right, and this one avoids normalising a zero vector.
    vec3 halfway = R + vec3(0.0, 0.0, 1.0);
    float len = length(halfway);
    vec3 n = len > 1e-6 ? halfway / len : vec3(0.0, 1.0, 0.0);
    // n.z >= 0 always, so n.xy lies in the unit disc and the lookup stays
    // inside the ball's image.
    vec2 probeUv = n.xy * 0.5 + 0.5;
    fragColor = vec4(texture(lightProbe, probeUv).rgb * exp2(exposure), 1.0);
}
