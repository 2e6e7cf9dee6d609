#version 450 core
// Compute path of the ray caster: one invocation per pixel, writing images. On GPUs where only a
// small part of the chip runs fragment shaders (an H100) this path uses all of it.
#include "lib/raymarch.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(rgba8, binding = VES_IMAGE_COLOR) uniform writeonly image2D u_colorImage;
#ifdef ID_OUTPUT
layout(rg32ui, binding = VES_IMAGE_ID) uniform writeonly uimage2D u_idImage;
#endif
uniform ivec4 u_tile; // x, y, width, height in pixels: the invocations cover this rectangle

void main()
{
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy) + u_tile.xy;
    if (any(greaterThanEqual(pixel, min(u_tile.xy + u_tile.zw, textureSize(u_exit, 0)))))
        return;
    RayResult r = marchRay(vec2(pixel) + 0.5);
    imageStore(u_colorImage, pixel, r.color);
#ifdef ID_OUTPUT
    imageStore(u_idImage, pixel, uvec4(r.id, 0u, 0u));
#endif
}
