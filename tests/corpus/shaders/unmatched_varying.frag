#version 330 core
in vec3 vNothingLikeThis;
out vec4 c;
void main() { c = vec4(vNothingLikeThis, 1.0); }
