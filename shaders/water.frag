#version 330 core
// Water's colour (pair it with water.vert): the light probe's reflection and
// a deep-water colour, mixed by Fresnel's reflectance in Schlick's
// approximation (about 2% looking straight down, all of it at grazing
// angles), plus the Phong highlight of the light:
//   F = F0 + (1 - F0) (1 - N.V)^5
//   colour = mix(deep, probe(R), F) + max(R_L.V, 0)^shine Ms Is
// The probe is the mirror ball of lightprobe.frag, looked up the same way.

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform mat4 viewMatrix;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;     // @drag @step(0.02)
uniform vec3 lightSpecular;     // @color
uniform vec3 materialSpecular;  // @color @label(specular)
uniform float shininess;        // @range(1, 256) @log
uniform vec3 deepColour;        // @color @default(0.02, 0.09, 0.13) @group(Water) @label(deep water)
uniform sampler2D lightProbe;

out vec4 fragColor;

// Water's reflectance looking straight down: ((1.33 - 1) / (1.33 + 1))^2.
const float F0 = 0.02;

// The mirror ball's texel that reflects the eye-space direction R to the
// camera (lightprobe.frag says why).
vec3 probe(vec3 R) {
    vec3 halfway = R + vec3(0.0, 0.0, 1.0);
    float len = length(halfway);
    vec3 n = len > 1e-6 ? halfway / len : vec3(0.0, 1.0, 0.0);
    return texture(lightProbe, n.xy * 0.5 + 0.5).rgb;
}

void main() {
    vec3 N = normalize(vNormal);
    vec3 V = normalize(cameraPosition - vWorldPosition);
    // Seen from below (a wave's back face at a grazing view), the surface
    // faces the viewer.
    if (dot(N, V) < 0.0) N = -N;
    float fresnel = F0 + (1.0 - F0) * pow(1.0 - max(dot(N, V), 0.0), 5.0);

    mat3 toEye = mat3(viewMatrix);
    vec3 reflected = probe(normalize(toEye * reflect(-V, N)));

    vec3 L = normalize(lightPosition - vWorldPosition);
    vec3 highlight = pow(max(dot(reflect(-L, N), V), 0.0), shininess) * materialSpecular * lightSpecular;
    fragColor = vec4(mix(deepColour, reflected, fresnel) + highlight, 1.0);
}
