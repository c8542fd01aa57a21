#version 330 core
// A small ray-marched scene: a red ball resting on a checkered floor under a
// blue sky, lit by one sun with a soft shadow. The camera circles the ball
// with `time`; dragging with the left button held turns it (the contract's
// `mouse`). A fragment shader alone: `ProgrammableShading
// shaders/examples/raymarch.frag`.

uniform vec2 resolution;
uniform float time;
uniform vec4 mouse;

out vec4 fragColor;

const int kSteps = 96;
const float kFar = 40.0;

// The scene's signed distance; id 1 is the ball, 2 the floor.
vec2 scene(vec3 p) {
    float ball = length(p - vec3(0.0, 1.0, 0.0)) - 1.0;
    float floorPlane = p.y;
    return ball < floorPlane ? vec2(ball, 1.0) : vec2(floorPlane, 2.0);
}

vec3 normalAt(vec3 p) {
    const vec2 e = vec2(1e-3, 0.0);
    return normalize(vec3(scene(p + e.xyy).x - scene(p - e.xyy).x, scene(p + e.yxy).x - scene(p - e.yxy).x,
                          scene(p + e.yyx).x - scene(p - e.yyx).x));
}

// Distance along the ray to the first hit and what it hit (id 0: nothing).
vec2 march(vec3 origin, vec3 dir) {
    float t = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        vec2 d = scene(origin + t * dir);
        if (d.x < 1e-3 * t) return vec2(t, d.y);
        t += d.x;
        if (t > kFar) break;
    }
    return vec2(t, 0.0);
}

float softShadow(vec3 origin, vec3 dir) {
    float light = 1.0;
    float t = 0.02;
    for (int i = 0; i < 48 && t < 10.0; ++i) {
        float d = scene(origin + t * dir).x;
        light = min(light, 8.0 * d / t);
        if (light < 1e-3) break;
        t += clamp(d, 0.02, 0.5);
    }
    return clamp(light, 0.0, 1.0);
}

void main() {
    vec2 p = (2.0 * gl_FragCoord.xy - resolution) / resolution.y;
    float angle = 0.3 * time + (mouse.z > 0.0 ? 6.0 * mouse.x / resolution.x : 0.0);
    vec3 eye = vec3(4.0 * sin(angle), 2.0, 4.0 * cos(angle));
    vec3 forward = normalize(vec3(0.0, 0.8, 0.0) - eye);
    vec3 right = normalize(cross(forward, vec3(0.0, 1.0, 0.0)));
    vec3 up = cross(right, forward);
    vec3 dir = normalize(p.x * right + p.y * up + 1.8 * forward);

    vec3 sky = mix(vec3(0.55, 0.7, 0.9), vec3(0.15, 0.3, 0.7), clamp(dir.y * 2.0, 0.0, 1.0));
    vec2 hit = march(eye, dir);
    vec3 colour = sky;
    if (hit.y > 0.0) {
        vec3 at = eye + hit.x * dir;
        vec3 n = normalAt(at);
        vec3 sun = normalize(vec3(0.6, 0.9, 0.3));
        vec3 albedo = vec3(0.8, 0.1, 0.08);
        if (hit.y == 2.0) albedo = mod(floor(at.x) + floor(at.z), 2.0) < 1.0 ? vec3(0.85) : vec3(0.25);
        float diffuse = max(dot(n, sun), 0.0) * softShadow(at + 1e-2 * n, sun);
        colour = albedo * (0.15 + 0.85 * diffuse);
        colour = mix(colour, sky, smoothstep(15.0, kFar, hit.x));
    }
    fragColor = vec4(colour, 1.0);
}
