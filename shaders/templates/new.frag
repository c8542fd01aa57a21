#version 330 core
// A new fragment shader (File > New fragment shader): diffuse lighting from
// the scene's one point light. It reads what default.vert hands on and the
// contract's uniforms (shaders/README.md); each uniform below shows up in
// the Uniforms panel, and the comments after them are its annotations.

in vec3 vWorldPosition;
in vec3 vNormal;
in vec2 vUv;

uniform vec3 lightPosition;    // @drag @step(0.02)
uniform vec3 lightDiffuse;     // @color
uniform vec3 materialAmbient;  // @color @label(ambient)
uniform vec3 materialDiffuse;  // @color @label(diffuse)

out vec4 fragColor;

void main() {
    vec3 N = normalize(vNormal);
    vec3 L = normalize(lightPosition - vWorldPosition);
    vec3 diffuse = max(dot(L, N), 0.0) * materialDiffuse * lightDiffuse;
    fragColor = vec4(materialAmbient + diffuse, 1.0);
}
