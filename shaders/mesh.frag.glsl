#version 330 core
// A key light (the sun) with Blinn-Phong highlights, an ambient that is sky
// blue from above and ground green from below (a hemisphere light), and a
// soft fill from the camera's side so faces turned from the sun (the car's
// tail in the chase view, its shaded flank) keep their colour.
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_color;
uniform vec3 u_eye;
uniform float u_shininess;
uniform float u_specular;   // highlight strength (the material's Ks)
uniform float u_emissive;   // 1: a lamp, its own colour whatever the light
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  if (dot(n, to_eye) < 0.0) n = -n;  // two-sided
  vec3 sun = normalize(vec3(0.4, 0.3, 0.85));
  float lambert = max(dot(n, sun), 0.0);
  vec3 half_vector = normalize(sun + to_eye);
  float spec = u_shininess > 0.0 ? pow(max(dot(n, half_vector), 0.0), u_shininess) : 0.0;
  vec3 sky = vec3(0.62, 0.74, 0.92), ground = vec3(0.30, 0.34, 0.26);
  vec3 ambient = mix(ground, sky, 0.5 + 0.5 * n.z) * 0.45;
  float fill = 0.3 * max(dot(n, to_eye), 0.0);
  vec3 lit = u_color * (ambient + 0.75 * lambert * vec3(1.0, 0.97, 0.9) + fill * vec3(0.92, 0.95, 1.0)) +
             u_specular * spec * vec3(1.0);
  frag_color = vec4(mix(lit, u_color, u_emissive), 1.0);
}
