#version 330 core
// One instanced quad per disk; the fragment shader cuts the circle out by its signed distance.
layout(location = 0) in vec2 a_center;      // world units (sigma_S)
layout(location = 1) in float a_radius;     // world units
layout(location = 2) in float a_line_width; // outline width inward from the rim, world units
layout(location = 3) in vec4 a_fill;        // non-premultiplied RGBA; a = 0 draws it hollow
layout(location = 4) in vec4 a_line;
uniform vec4 u_view;   // clip = world * u_view.xy + u_view.zw
uniform float u_px;    // world length of one pixel
out vec2 v_local;
flat out float v_radius;
flat out float v_line_width;
flat out vec4 v_fill;
flat out vec4 v_line;
void main() {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
    float ext = a_radius + 1.5 * u_px;  // room for the antialiasing ramp
    v_local = corner * ext;
    v_radius = a_radius;
    v_line_width = a_line_width;
    v_fill = a_fill;
    v_line = a_line;
    gl_Position = vec4((a_center + v_local) * u_view.xy + u_view.zw, 0.0, 1.0);
}
