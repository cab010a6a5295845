// Fuzzes the PNG decoder behind lksim imgdiff, and the comparison.
#include "render/image.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lksim::Image img;
  if (lksim::DecodePng(std::string(reinterpret_cast<const char*>(data), size), &img, nullptr) &&
      static_cast<size_t>(img.width) * img.height < (1u << 22)) {
    (void)lksim::CompareImages(img, img);
    (void)lksim::IsUniform(img);
  }
  return 0;
}
