#version 330 core
// Phong reflection, equation (1) of the handout, with the normal taken from a
// tangent-space normal map (blue is up):
//   I = Ma Ia + max(L.N, 0) Md Id + max(R.V, 0)^shine Ms Is

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;
in vec4 vTangent;

uniform vec3 cameraPosition;
uniform vec3 lightPosition;    // @drag @step(0.02)
uniform vec3 lightAmbient;     // @color
uniform vec3 lightDiffuse;     // @color
uniform vec3 lightSpecular;    // @color
uniform vec3 materialAmbient;  // @color @label(ambient)
uniform vec3 materialDiffuse;  // @color @label(diffuse)
uniform vec3 materialSpecular; // @color @label(specular)
uniform float shininess;       // @range(1, 256) @log
uniform sampler2D normalMap;

out vec4 fragColor;

// The surface normal after the normal map: the map's value is a direction in
// the (T, B, N) frame of the surface, stored as n * 0.5 + 0.5.
vec3 mappedNormal() {
    vec3 N = normalize(vNormal);
    // Interpolation bends T away from N; Gram-Schmidt restores the right angle.
    vec3 T = normalize(vTangent.xyz - N * dot(N, vTangent.xyz));
    vec3 B = cross(N, T) * (vTangent.w < 0.0 ? -1.0 : 1.0);
    vec3 m = texture(normalMap, vUv).xyz * 2.0 - 1.0;
    return normalize(mat3(T, B, N) * m);
}

void main() {
    vec3 N = mappedNormal();
    vec3 L = normalize(lightPosition - vWorldPosition);
    vec3 V = normalize(cameraPosition - vWorldPosition);
    vec3 R = reflect(-L, N);

    vec3 ambient = materialAmbient * lightAmbient;
    vec3 diffuse = max(dot(L, N), 0.0) * materialDiffuse * lightDiffuse;
    vec3 specular = pow(max(dot(R, V), 0.0), shininess) * materialSpecular * lightSpecular;
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
