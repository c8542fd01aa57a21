#version 330 core
// A fragment shader alone that draws the normal map of displacement.vert's
// height field over the plane, for docs/answers.md's second question: with
// it as the normal map, default.vert + phong.frag shades the flat plane as
// displacement.vert + phong.frag shades the displaced one, so the two
// pictures differ only where displacement moves geometry. The height
// function is displacement.vert's (same waves, weights and phases); its
// slopes are taken analytically. Drawn at a square size, gl_FragCoord /
// resolution is the plane's uv.

uniform vec2 resolution;
uniform float heightAmplitude;
uniform float heightFrequency;
uniform float time;

out vec4 fragColor;

const float TAU = 6.28318530718;

// d h / d uv of displacement.vert's height(), by the chain rule.
vec2 slope(vec2 uv) {
    vec2 q = uv * heightFrequency;
    vec2 g = vec2(0.0);
    vec2 d0 = vec2(0.96, 0.28), d1 = vec2(-0.42, 0.91), d2 = vec2(0.64, -0.77), d3 = vec2(-0.98, -0.20);
    g += 0.50 * cos(TAU * dot(q, d0) + 1.1 * time) * TAU * d0;
    g += 0.28 * cos(TAU * 1.7 * dot(q, d1) + 1.7 * time) * TAU * 1.7 * d1;
    g += 0.15 * cos(TAU * 2.9 * dot(q, d2) + 2.3 * time + 1.3) * TAU * 2.9 * d2;
    g += 0.07 * cos(TAU * 5.3 * dot(q, d3) + 3.1 * time + 0.4) * TAU * 5.3 * d3;
    return g * heightAmplitude * heightFrequency;
}

void main() {
    vec2 uv = gl_FragCoord.xy / resolution;
    vec2 dh = slope(uv);
    // The plane's tangent frame: T along u, B along v, two world units per
    // uv unit; the normal of P + h N in that frame.
    vec3 n = normalize(cross(vec3(2.0, 0.0, dh.x), vec3(0.0, 2.0, dh.y)));
    fragColor = vec4(n * 0.5 + 0.5, 1.0);
}
