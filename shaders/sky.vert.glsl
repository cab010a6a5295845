#version 330 core
// A full-screen triangle behind everything (no vertex buffer). The view ray
// is computed per vertex: it is linear across the screen, so interpolating
// it is exact and the fragments only normalise it.
uniform mat4 u_inverse_view_projection;
out vec3 v_ray;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  vec4 near = u_inverse_view_projection * vec4(p, -1.0, 1.0);
  vec4 far = u_inverse_view_projection * vec4(p, 1.0, 1.0);
  v_ray = far.xyz / far.w - near.xyz / near.w;
  gl_Position = vec4(p, 1.0, 1.0);
}
