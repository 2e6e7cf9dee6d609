#version 450 core
// The selection outline: drawn around the selected structure's visible pixels, outside
// them, so the structure keeps its own colour. From the structure outwards: a dark line one pixel
// wide, the selection colour u_widthPx wide, and a soft dark rim one pixel wide, so the outline
// reads on light and dark neighbours and on a structure of the selection colour itself.
// Distances are in target pixels, from this pixel's centre to the nearest pixel centre of the
// structure; the mask may have a lower resolution than the target (frames during interaction).
layout(binding = 0) uniform usampler2D u_mask; // 1 where the ID map shows the structure, rows bottom first
uniform vec2 u_targetSizePx;
uniform float u_widthPx;   // width of the coloured band, target pixels
uniform vec3 u_color;      // the selection colour
uniform vec3 u_darkColor;  // the contrast lines
layout(location = 0) out vec4 o_color; // premultiplied

bool inStructure(vec2 pixelCentre)
{
    vec2 maskSize = vec2(textureSize(u_mask, 0));
    ivec2 texel = ivec2(floor(pixelCentre * maskSize / u_targetSizePx));
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, ivec2(maskSize))))
        return false;
    return texelFetch(u_mask, texel, 0).r != 0u;
}

void main()
{
    vec2 p = gl_FragCoord.xy;
    if (inStructure(p))
        discard; // the structure itself keeps its colour
    float reach = 2.0 + u_widthPx;
    int r = int(ceil(reach));
    float nearest = 1e9;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            float d = length(vec2(dx, dy));
            if (d < nearest && d <= reach && inStructure(p + vec2(dx, dy)))
                nearest = d;
        }
    if (nearest > reach)
        discard;
    vec4 c;
    if (nearest <= 1.0)
        c = vec4(u_darkColor, 0.85);
    else if (nearest <= 1.0 + u_widthPx)
        c = vec4(u_color, 1.0);
    else
        c = vec4(u_darkColor, 0.5);
    o_color = vec4(c.rgb * c.a, c.a);
}
