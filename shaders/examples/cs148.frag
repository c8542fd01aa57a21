#version 330 core
// The word "CS148" drawn from signed distances: each letter is a few line
// segments and circular arcs, and a pixel's colour depends only on how far
// it is from the nearest stroke, so the edges stay smooth at any size and
// a glow comes for free. A fragment shader alone: `ProgrammableShading
// shaders/examples/cs148.frag`.
//
// Layout, in text units (the test tests/gl/test_fragment_examples.cpp
// relies on it): letters are 1 high, centred on y = 0, at x = -1.9, -0.95,
// 0, 0.95, 1.9; the text is centred on the image, and one unit is
// min(resolution.x / 5.2, resolution.y / 2) pixels.

uniform vec2 resolution;
uniform float time;

out vec4 fragColor;

const float kStroke = 0.07;  // half the stroke's width
const float kSpacing = 0.95;

float segment(vec2 p, vec2 a, vec2 b) {
    vec2 pa = p - a, ba = b - a;
    float h = clamp(dot(pa, ba) / dot(ba, ba), 0.0, 1.0);
    return length(pa - h * ba);
}

// The arc of the circle (centre c, radius r) from angle a0 to a1 (radians,
// counter-clockwise, a0 < a1 < a0 + 2 pi).
float arc(vec2 p, vec2 c, float r, float a0, float a1) {
    vec2 d = p - c;
    float angle = atan(d.y, d.x);
    if (angle < a0) angle += 6.2831853;
    if (angle <= a1) return abs(length(d) - r);
    vec2 e0 = c + r * vec2(cos(a0), sin(a0));
    vec2 e1 = c + r * vec2(cos(a1), sin(a1));
    return min(length(p - e0), length(p - e1));
}

float ring(vec2 p, vec2 c, float r) { return abs(length(p - c) - r); }

float letterC(vec2 p) {
    float d = arc(p, vec2(0.0, 0.15), 0.35, radians(30.0), radians(180.0));
    d = min(d, arc(p, vec2(0.0, -0.15), 0.35, radians(180.0), radians(330.0)));
    return min(d, segment(p, vec2(-0.35, 0.15), vec2(-0.35, -0.15)));
}

float letterS(vec2 p) {
    float d = arc(p, vec2(0.0, 0.25), 0.25, radians(30.0), radians(270.0));
    return min(d, arc(p, vec2(0.0, -0.25), 0.25, radians(-150.0), radians(90.0)));
}

float digit1(vec2 p) {
    float d = segment(p, vec2(0.0, -0.5), vec2(0.0, 0.5));
    d = min(d, segment(p, vec2(0.0, 0.5), vec2(-0.18, 0.32)));
    return min(d, segment(p, vec2(-0.18, -0.5), vec2(0.18, -0.5)));
}

float digit4(vec2 p) {
    float d = segment(p, vec2(0.12, -0.5), vec2(0.12, 0.5));
    d = min(d, segment(p, vec2(0.12, 0.5), vec2(-0.3, -0.15)));
    return min(d, segment(p, vec2(-0.3, -0.15), vec2(0.3, -0.15)));
}

float digit8(vec2 p) { return min(ring(p, vec2(0.0, 0.25), 0.22), ring(p, vec2(0.0, -0.22), 0.27)); }

float text(vec2 p) {
    float d = letterC(p - vec2(-2.0 * kSpacing, 0.0));
    d = min(d, letterS(p - vec2(-kSpacing, 0.0)));
    d = min(d, digit1(p));
    d = min(d, digit4(p - vec2(kSpacing, 0.0)));
    return min(d, digit8(p - vec2(2.0 * kSpacing, 0.0))) - kStroke;
}

void main() {
    float unit = min(resolution.x / 5.2, resolution.y / 2.0);
    vec2 p = (gl_FragCoord.xy - 0.5 * resolution) / unit;
    float d = text(p);
    float pixel = 1.0 / unit;
    vec3 background = mix(vec3(0.02, 0.02, 0.06), vec3(0.1, 0.05, 0.15), gl_FragCoord.y / resolution.y);
    vec3 glowColour = 0.5 + 0.5 * cos(time + vec3(0.0, 2.0, 4.0));
    vec3 colour = background + glowColour * 0.6 * exp(-12.0 * max(d, 0.0));
    colour = mix(colour, vec3(1.0, 0.97, 0.9), 1.0 - smoothstep(-pixel, pixel, d));
    fragColor = vec4(colour, 1.0);
}
