#version 330 core
// A triangle that covers the whole target (no vertex buffer): for passes
// that compute one value per target pixel from gl_FragCoord.
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.0, 1.0);
}
