#version 330 core
#include "cycle_b.glsl"
out vec4 c;
void main() { c = vec4(1.0); }
