#version 330 core
// Y of BT.601 in limited range (16..235), from an RGBA frame stored bottom
// row first: target row y holds the frame's row h-1-y, so the readback is
// top row first, as H.264's input wants.
uniform sampler2D u_frame;
out float luma;
void main() {
  ivec2 size = textureSize(u_frame, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 c = texelFetch(u_frame, ivec2(p.x, size.y - 1 - p.y), 0).rgb;
  luma = (16.0 + dot(c, vec3(65.481, 128.553, 24.966))) / 255.0;
}
