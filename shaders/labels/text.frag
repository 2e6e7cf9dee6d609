#version 450 core
// Text image: r = glyph coverage, g = halo coverage. The halo pass draws g in the halo colour, the
// text pass r in the text colour; both premultiplied.
layout(binding = 0) uniform sampler2D u_image;
uniform int u_channel; // 0 = text (r), 1 = halo (g)
uniform vec4 u_color;  // straight RGBA
in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main()
{
    vec2 rg = texture(u_image, v_uv).rg;
    float a = u_color.a * (u_channel == 0 ? rg.r : rg.g);
    if (a <= 0.0)
        discard;
    o_color = vec4(u_color.rgb * a, a);
}
