#version 330 core
// Ground-plane geometry with per-vertex colour (road, markings, posts, trail,
// path), and distance fog toward the horizon's sky colour, per vertex (the
// ground is finely tessellated: 1 m road strips, 20 m grass tiles).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view_projection;
uniform vec3 u_eye;
uniform vec3 u_fog_color;
uniform float u_fog_start_m;
uniform float u_fog_end_m;
out vec3 v_color;
void main() {
  float fog = clamp((distance(a_position, u_eye) - u_fog_start_m) / (u_fog_end_m - u_fog_start_m), 0.0, 1.0);
  v_color = mix(a_color, u_fog_color, fog * fog);
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
