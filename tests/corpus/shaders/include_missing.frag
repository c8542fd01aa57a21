#version 330 core
#include "not_there.glsl"
out vec4 c;
void main() { c = vec4(1.0); }
