#version 450 core
// One label's text image as a screen-aligned quad; rectangle in target pixels, y down.
uniform vec4 u_rectPx; // x0, y0, x1, y1
uniform vec2 u_targetSizePx;
out vec2 v_uv;

void main()
{
    vec2 corner = vec2(gl_VertexID & 1, (gl_VertexID >> 1) & 1);
    vec2 p = mix(u_rectPx.xy, u_rectPx.zw, corner);
    v_uv = corner; // row 0 of the image is its top
    gl_Position = vec4(p.x / u_targetSizePx.x * 2.0 - 1.0, 1.0 - p.y / u_targetSizePx.y * 2.0, 0.0, 1.0);
}
