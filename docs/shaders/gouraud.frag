#version 330 core
// The colour gouraud.vert computed at the triangle's three vertices, as the
// rasteriser interpolates it (perspective-correct, barycentric).

in vec3 vColour;
out vec4 fragColor;

void main() { fragColor = vec4(vColour, 1.0); }
