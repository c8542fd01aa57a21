#version 330 core
// A deliberately slow fragment shader, for measuring the window while its
// scene is expensive (bench/README.md, "UI frame time while typing"): every
// pixel iterates `loops` times, so a frame's cost grows with loops times the
// viewport's pixels. It reads neither `time` nor `frame`, so nothing but
// input changes the picture. Use it with shaders/default.vert.

in vec2 vUv;

uniform int loops;  // @range(1, 1000) @default(10)
uniform float hue;  // @range(0, 1) @default(0.3)

out vec4 fragColor;

void main() {
    vec2 c = vUv * 2.0 - 1.0;
    vec2 z = c;
    float acc = 0.0;
    for (int i = 0; i < loops; ++i) {
        z = vec2(z.x * z.x - z.y * z.y, 2.0 * z.x * z.y) * 0.5 + c;
        acc += sin(z.x + acc) * 0.002;
    }
    vec3 base = 0.5 + 0.5 * cos(6.2832 * (hue + vec3(0.0, 0.33, 0.67)) + acc * 20.0);
    // A checkerboard on the plane, so the camera's movement shows.
    float check = mod(floor(vUv.x * 8.0) + floor(vUv.y * 8.0), 2.0);
    fragColor = vec4(base * (0.7 + 0.3 * check), 1.0);
}
