#pragma once
// An offscreen OpenGL 3.3 core context through OSMesa (llvmpipe here). Only
// the headless binary links OSMesa; the window app links libGL instead.
#include <vector>

namespace lksim {

class OsMesaContext {
 public:
  OsMesaContext(int width_px, int height_px);  // throws std::runtime_error on failure
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

 private:
  void* ctx_ = nullptr;
  std::vector<unsigned char> buffer_;  // OSMesa's default framebuffer (unused: we draw into FBOs)
};

}  // namespace lksim
