#version 330 core
// Textured, vertex-coloured triangles in pixel coordinates (origin top-left, y down): ImGui draw
// data (ImDrawVert layout) and image quads (heat maps, colour bars).
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
uniform vec4 u_view;   // clip = pixel * u_view.xy + u_view.zw
out vec2 v_uv;
out vec4 v_color;
void main() {
    v_uv = a_uv;
    v_color = a_color;
    gl_Position = vec4(a_pos * u_view.xy + u_view.zw, 0.0, 1.0);
}
