#version 330 core
out vec4 c;
void helper() { c = vec4(1.0); }
