#version 330 core
// The vertex shader of a fragment shader alone (`ProgrammableShading
// shader.frag`, or --mesh quad with this file): the quad's corners are
// already in clip space, so it fills the image whatever the camera, and
// gl_FragCoord.xy / resolution runs from (0,0) at the bottom-left to (1,1)
// at the top-right. The outputs are default.vert's, so any fragment shader
// that pairs with default.vert links with this one too.

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 tangent;

out vec3 vWorldPosition;
out vec3 vNormal;
out vec2 vUv;
out vec4 vTangent;

void main() {
    vWorldPosition = position;
    vNormal = normal;
    vTangent = tangent;
    vUv = uv;
    gl_Position = vec4(position.xy, 0.0, 1.0);
}
