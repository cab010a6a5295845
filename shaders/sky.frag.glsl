#version 330 core
// The sky: the view ray's elevation picks a colour between the hazy horizon
// and the deeper zenith.
in vec3 v_ray;
uniform vec3 u_horizon;
uniform vec3 u_zenith;
out vec4 frag_color;
void main() {
  float up = clamp(normalize(v_ray).z, 0.0, 1.0);
  frag_color = vec4(mix(u_horizon, u_zenith, sqrt(up)), 1.0);
}
