#version 450 core
// Label shapes (leader lines and anchor dots) as capsules: the segment p0-p1 widened by a radius.
// A dot is a capsule with p0 == p1. One instance per shape, four vertices per instance; positions
// in target pixels with y down (the label layout's convention).
layout(location = 0) in vec4 a_segmentPx; // p0.xy, p1.xy
layout(location = 1) in float a_radiusPx;  // half the line width, or the dot radius
layout(location = 2) in vec4 a_color;      // straight (not premultiplied) RGBA
uniform vec2 u_targetSizePx;
out vec2 v_positionPx;
flat out vec4 v_segmentPx;
flat out float v_radiusPx;
flat out vec4 v_color;

void main()
{
    // A box around the capsule, one pixel larger for the anti-aliased rim.
    vec2 p0 = a_segmentPx.xy, p1 = a_segmentPx.zw;
    vec2 along = p1 - p0;
    float len = length(along);
    vec2 u = len > 1e-6 ? along / len : vec2(1.0, 0.0);
    vec2 n = vec2(-u.y, u.x);
    float r = a_radiusPx + 1.0;
    vec2 corner = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1) * 2.0 - 1.0;
    vec2 p = (corner.x < 0.0 ? p0 - u * r : p1 + u * r) + n * (corner.y * r);
    v_positionPx = p;
    v_segmentPx = a_segmentPx;
    v_radiusPx = a_radiusPx;
    v_color = a_color;
    gl_Position = vec4(p.x / u_targetSizePx.x * 2.0 - 1.0, 1.0 - p.y / u_targetSizePx.y * 2.0, 0.0, 1.0);
}
