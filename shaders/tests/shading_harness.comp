#version 450 core
// Evaluates the GLSL shading functions on a buffer of inputs (stability suite harness).
// Input per case (12 floats): N.xyz, V.xyz, colour.rgb, |g|, pad, pad.
// Output per case (8 floats): Blinn-Phong rgb, tone rgb, silhouetteness(|g|, V.N), pad.
#include "lib/shading.glsl"
#include "lib/compositing.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Inputs { float inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { float outputs[]; };
uniform uint u_count;
uniform Lighting u_lighting;
uniform ToneParameters u_tone;
uniform vec3 u_silhouette; // s1, s2, p

void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count)
        return;
    uint b = i * 12u;
    vec3 n = vec3(inputs[b], inputs[b + 1u], inputs[b + 2u]);
    vec3 v = vec3(inputs[b + 3u], inputs[b + 4u], inputs[b + 5u]);
    vec3 c = vec3(inputs[b + 6u], inputs[b + 7u], inputs[b + 8u]);
    vec3 phong = shadeBlinnPhong(c, n, v, u_lighting);
    vec3 tone = shadeTone(c, n, v, u_lighting, u_tone);
    float sil = silhouetteness(inputs[b + 9u], dot(v, n), u_silhouette.x, u_silhouette.y, u_silhouette.z);
    uint o = i * 8u;
    outputs[o] = phong.r;
    outputs[o + 1u] = phong.g;
    outputs[o + 2u] = phong.b;
    outputs[o + 3u] = tone.r;
    outputs[o + 4u] = tone.g;
    outputs[o + 5u] = tone.b;
    outputs[o + 6u] = sil;
    outputs[o + 7u] = 0.0;
}
