#version 330 core
// café
out vec4 c;
void main() { c = vec4(1.0); }
