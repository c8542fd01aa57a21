#version 120
// A course shader as it was written for fixed-function OpenGL: the matrices
// and the vertex's attributes come from GL state (gl_ModelViewMatrix,
// gl_Vertex, gl_Normal, gl_MultiTexCoord0). On a compatibility-profile
// context the program feeds that state from the scene, so this runs as
// written; shaders/README.md lists what it reads.
varying vec3 eyePosition;
varying vec3 eyeNormal;
varying vec2 texCoord;  // unused by phong120.frag; a texture lookup would take it

void main() {
  eyePosition = vec3(gl_ModelViewMatrix * gl_Vertex);
  eyeNormal = gl_NormalMatrix * gl_Normal;
  texCoord = gl_MultiTexCoord0.st;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
