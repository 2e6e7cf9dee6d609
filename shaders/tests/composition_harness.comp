#version 450 core
// Evaluates the GLSL composition functions on a buffer of inputs (stability suite harness).
// Input per case (12 floats): C.rgb, A, J, c.rgb, a, I, mode (0 front-to-back, 1 importance), pad.
// Output per case (8 floats): C.rgb, A, J, silhouetteness(a, I - J, ...), pad, pad.
#include "lib/compositing.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Inputs { float inputs[]; };
layout(std430, binding = 1) writeonly buffer Outputs { float outputs[]; };
uniform uint u_count;

void main()
{
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count)
        return;
    uint b = i * 12u;
    vec4 acc = vec4(inputs[b], inputs[b + 1u], inputs[b + 2u], inputs[b + 3u]);
    float J = inputs[b + 4u];
    vec3 c = vec3(inputs[b + 5u], inputs[b + 6u], inputs[b + 7u]);
    float a = inputs[b + 8u];
    float I = inputs[b + 9u];
    if (inputs[b + 10u] == 0.0)
        compositeFrontToBack(acc, c, a);
    else
        compositeImportanceAware(acc, J, c, a, I);
    uint o = i * 8u;
    outputs[o] = acc.r;
    outputs[o + 1u] = acc.g;
    outputs[o + 2u] = acc.b;
    outputs[o + 3u] = acc.a;
    outputs[o + 4u] = J;
    outputs[o + 5u] = silhouetteness(inputs[b + 5u], inputs[b + 6u], 0.4, 3.0, 0.5);
    outputs[o + 6u] = 0.0;
    outputs[o + 7u] = 0.0;
}
