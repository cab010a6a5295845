#version 330 core
// Cb and Cr of BT.601 in limited range (16..240) for each 2x2 block of the
// frame (the mean of its four pixels: the conversion is linear), rows
// flipped as in yuv_luma.
uniform sampler2D u_frame;
out vec2 chroma;
void main() {
  ivec2 size = textureSize(u_frame, 0);
  ivec2 p = ivec2(gl_FragCoord.xy) * 2;
  int top = size.y - 1 - p.y;
  vec3 c = 0.25 * (texelFetch(u_frame, ivec2(p.x, top), 0).rgb + texelFetch(u_frame, ivec2(p.x + 1, top), 0).rgb +
                   texelFetch(u_frame, ivec2(p.x, top - 1), 0).rgb + texelFetch(u_frame, ivec2(p.x + 1, top - 1), 0).rgb);
  chroma = vec2(128.0 + dot(c, vec3(-37.797, -74.203, 112.0)), 128.0 + dot(c, vec3(112.0, -93.786, -18.214))) / 255.0;
}
