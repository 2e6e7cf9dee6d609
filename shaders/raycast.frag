#version 450 core
// Fragment path of the ray caster: one fragment per pixel of a full-screen triangle.
#include "lib/raymarch.glsl"

layout(location = 0) out vec4 o_color;
#ifdef ID_OUTPUT
layout(location = 1) out uvec2 o_id; // segment index of the largest contribution, its depth in mm (float bits)
#endif

void main()
{
    RayResult r = marchRay(gl_FragCoord.xy);
    o_color = r.color;
#ifdef ID_OUTPUT
    o_id = r.id;
#endif
}
