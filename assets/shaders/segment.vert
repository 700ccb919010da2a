#version 330 core
// One instanced quad per segment (contact, force-chain bond, arrow stroke, plot line): a capsule
// with round caps, never a wide GL line (llvmpipe and core profiles limit those to 1 px).
layout(location = 0) in vec2 a_p0;          // world units
layout(location = 1) in vec2 a_p1;
layout(location = 2) in float a_half_width; // world units
layout(location = 3) in vec4 a_color;
uniform vec4 u_view;
uniform float u_px;
out vec2 v_local;
flat out vec2 v_dir;
flat out float v_len;
flat out float v_half_width;
flat out float v_alpha_scale;
flat out vec4 v_color;
void main() {
    vec2 d = a_p1 - a_p0;
    float len = length(d);
    vec2 u = len > 0.0 ? d / len : vec2(1.0, 0.0);
    vec2 n = vec2(-u.y, u.x);
    // Lines thinner than one pixel are drawn one pixel wide with proportionally less alpha, so
    // their ink (width x opacity) still follows the requested width.
    float hw = max(a_half_width, 0.5 * u_px);
    v_alpha_scale = a_half_width / hw;
    float ext = hw + 1.5 * u_px;
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    vec2 p = (corner.x < 0.0 ? a_p0 - u * ext : a_p1 + u * ext) + n * corner.y * ext;
    v_local = p - a_p0;
    v_dir = u;
    v_len = len;
    v_half_width = hw;
    v_color = a_color;
    gl_Position = vec4(p * u_view.xy + u_view.zw, 0.0, 1.0);
}
