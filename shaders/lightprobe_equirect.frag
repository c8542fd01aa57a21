#version 330 core
// Environment mapping with an equirectangular (latitude-longitude) probe,
// the layout HDR environments come in (assets/hdri/courtyard.exr): the
// reflected view ray R, in eye space as lightprobe.frag takes it, is looked
// up by its longitude and latitude. The frame is lightprobe.frag's, so a
// probe converted by `ProgrammableShading probe` from this layout to the
// mirror ball shows the same reflections there (base/probe_mapping.h):
//   u = 0.5 + atan(R.x, -R.z) / 2pi   (0.5 straight ahead, the seam behind the camera)
//   v = 0.5 + atan(R.y, |R.xz|) / pi  (1 straight up)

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

const float PI = 3.14159265359;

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

    float u = 0.5 + atan(R.x, -R.z) / (2.0 * PI);
    float v = 0.5 + atan(R.y, length(R.xz)) / PI;
    // Where the reflections cross the seam, u jumps from 1 to 0 between
    // neighbouring pixels, and the sampler would take that jump for a fast
    // change and blur a line to the coarsest mipmap. u shifted by half a
    // turn has its jump elsewhere: of the two, the one that changes less is
    // the true rate.
    float shifted = fract(u + 0.5);
    float dux = abs(dFdx(u)) <= abs(dFdx(shifted)) ? dFdx(u) : dFdx(shifted);
    float duy = abs(dFdy(u)) <= abs(dFdy(shifted)) ? dFdy(u) : dFdy(shifted);
    vec3 c = textureGrad(lightProbe, vec2(u, v), vec2(dux, dFdx(v)), vec2(duy, dFdy(v))).rgb;
    fragColor = vec4(c * exp2(exposure), 1.0);
}
