#version 330 core
// Two-sided Lambert from a fixed sun, plus ambient.
in vec3 v_normal;
uniform vec3 u_color;
out vec4 frag_color;
void main() {
  vec3 sun = normalize(vec3(0.4, 0.3, 0.85));
  float lambert = abs(dot(normalize(v_normal), sun));
  frag_color = vec4(u_color * (0.35 + 0.65 * lambert), 1.0);
}
