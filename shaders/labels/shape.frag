#version 450 core
// Coverage of a capsule from the distance to its centre segment: a one-pixel anti-aliased rim.
in vec2 v_positionPx;
flat in vec4 v_segmentPx;
flat in float v_radiusPx;
flat in vec4 v_color;
layout(location = 0) out vec4 o_color; // premultiplied

void main()
{
    vec2 p0 = v_segmentPx.xy, p1 = v_segmentPx.zw;
    vec2 d = p1 - p0;
    float lengthSquared = dot(d, d);
    float t = lengthSquared > 0.0 ? clamp(dot(v_positionPx - p0, d) / lengthSquared, 0.0, 1.0) : 0.0;
    float distancePx = length(v_positionPx - (p0 + t * d));
    float coverage = clamp(v_radiusPx + 0.5 - distancePx, 0.0, 1.0);
    if (coverage <= 0.0)
        discard;
    float a = v_color.a * coverage;
    o_color = vec4(v_color.rgb * a, a);
}
