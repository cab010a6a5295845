#pragma once
// The video's frames as H.264 takes them, made on the GPU: planar YUV 4:2:0,
// BT.601 limited range (Y 16..235, Cb and Cr 16..240 from the mean of each
// 2x2 block), top row first. What ffmpeg's own rgba -> yuv420p conversion
// would do on its side, with 40 % of the bytes through the pipe.
#include <cstdint>
#include <vector>

#include "render/gl.h"

namespace lksim {

class YuvConverter {
 public:
  YuvConverter();  // a GL context must be current
  ~YuvConverter();
  YuvConverter(const YuvConverter&) = delete;
  YuvConverter& operator=(const YuvConverter&) = delete;

  // `frame` is an RGBA8 texture of width x height (both even), bottom row
  // first (Renderer::color_texture). `out` gets the Y plane (width*height
  // bytes), then Cb and Cr (width/2*height/2 each).
  void Convert(GLuint frame, int width, int height, std::vector<std::uint8_t>* out);

 private:
  void Resize(int width, int height);
  GLuint luma_program_ = 0, chroma_program_ = 0, vao_ = 0;
  GLuint luma_fbo_ = 0, luma_rb_ = 0, chroma_fbo_ = 0, chroma_rb_ = 0;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> chroma_;  // interleaved Cb Cr, as read back
};

}  // namespace lksim
