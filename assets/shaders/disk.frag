#version 330 core
// Signed-distance antialiasing: coverage = clamp(0.5 - d/px), a box filter one pixel wide, whose
// integral over the image equals the disk area to O(px^2), which the area-fraction test relies on.
in vec2 v_local;
flat in float v_radius;
flat in float v_line_width;
flat in vec4 v_fill;
flat in vec4 v_line;
uniform float u_px;
out vec4 o_color;
void main() {
    float d = length(v_local) - v_radius;
    float cover = clamp(0.5 - d / u_px, 0.0, 1.0);
    if (cover <= 0.0) discard;
    float inner = v_line_width > 0.0 ? clamp(0.5 - (d + v_line_width) / u_px, 0.0, 1.0) : 1.0;
    vec4 c = mix(v_line, v_fill, inner);
    o_color = vec4(c.rgb, c.a * cover);
}
