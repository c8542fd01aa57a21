#version 330 core
#include "a_folder.glsl"
out vec4 c;
void main() { c = vec4(1.0); }
