#version 330 core
in vec2 v_local;
flat in vec2 v_dir;
flat in float v_len;
flat in float v_half_width;
flat in float v_alpha_scale;
flat in vec4 v_color;
uniform float u_px;
out vec4 o_color;
void main() {
    float t = clamp(dot(v_local, v_dir), 0.0, v_len);
    float d = length(v_local - v_dir * t) - v_half_width;
    float cover = clamp(0.5 - d / u_px, 0.0, 1.0) * v_alpha_scale;
    if (cover <= 0.0) discard;
    o_color = vec4(v_color.rgb, v_color.a * cover);
}
