#version 330 core
// A plasma: three sine waves over the image, coloured through a rotating
// rainbow. A fragment shader alone: `ProgrammableShading
// shaders/examples/plasma.frag` draws it on a full-screen quad. While the
// left button is held over the viewport the circular wave follows the
// cursor (the contract's `mouse`). tests/gl/test_fragment_examples.cpp
// computes this formula on the CPU and compares every pixel.

uniform vec2 resolution;  // pixels
uniform float time;       // seconds
uniform vec4 mouse;       // Shadertoy's iMouse

out vec4 fragColor;

const float PI = 3.14159265;

void main() {
    // Image space: y from -0.5 to 0.5, x as far as the aspect ratio goes.
    vec2 p = (gl_FragCoord.xy - 0.5 * resolution) / resolution.y;
    vec2 centre = 0.5 * vec2(sin(time / 5.0), cos(time / 3.0));
    if (mouse.z > 0.0) centre = (mouse.xy - 0.5 * resolution) / resolution.y;
    float v = sin(10.0 * p.x + time);
    v += sin(10.0 * (p.x * sin(time / 2.0) + p.y * cos(time / 3.0)) + time);
    vec2 c = p - centre;
    v += sin(sqrt(100.0 * dot(c, c) + 1.0) + time);
    v /= 3.0;
    vec3 colour = 0.5 + 0.5 * vec3(sin(PI * v), sin(PI * v + 2.0 * PI / 3.0), sin(PI * v + 4.0 * PI / 3.0));
    fragColor = vec4(colour, 1.0);
}
