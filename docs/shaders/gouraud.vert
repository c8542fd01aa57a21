#version 330 core
// Gouraud shading, for docs/answers.md's first question: the handout's
// equation (1) evaluated once per vertex, and only the colour interpolated.
// Pair it with gouraud.frag; phong.frag evaluates the same equation per
// fragment from the interpolated position and normal.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 modelMatrix;
uniform mat4 mvp;
uniform vec3 cameraPosition;
uniform vec3 lightPosition;
uniform vec3 lightAmbient;
uniform vec3 lightDiffuse;
uniform vec3 lightSpecular;
uniform vec3 materialAmbient;
uniform vec3 materialDiffuse;
uniform vec3 materialSpecular;
uniform float shininess;

out vec3 vColour;

void main() {
    vec3 P = (modelMatrix * vec4(position, 1.0)).xyz;
    vec3 N = normalize(mat3(modelMatrix) * normal);
    vec3 L = normalize(lightPosition - P);
    vec3 V = normalize(cameraPosition - P);
    vec3 R = reflect(-L, N);
    vColour = materialAmbient * lightAmbient + max(dot(L, N), 0.0) * materialDiffuse * lightDiffuse +
              pow(max(dot(R, V), 0.0), shininess) * materialSpecular * lightSpecular;
    gl_Position = mvp * vec4(position, 1.0);
}
