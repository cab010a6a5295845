#version 330 core
// Per-vertex colour; u_alpha < 1 for the translucent overlay (the trail).
in vec3 v_color;
uniform float u_alpha;
out vec4 frag_color;
void main() { frag_color = vec4(v_color, u_alpha); }
