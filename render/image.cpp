#include "render/image.h"

#include <cstdint>

#include <algorithm>
#include <cstdlib>
#include <cstring>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

namespace lksim {

void FlipRows(Image& img) {
  const size_t row = static_cast<size_t>(img.width) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < img.height / 2; ++y) {
    std::uint8_t* a = img.rgba.data() + row * y;
    std::uint8_t* b = img.rgba.data() + row * (img.height - 1 - y);
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

std::string EncodePng(const Image& img) {
  std::string out;
  stbi_write_png_to_func(
      [](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); },
      &out, img.width, img.height, 4, img.rgba.data(), img.width * 4);
  return out;
}

namespace {

// stb_image copies an IDAT chunk of length 0 into a buffer it has not yet
// allocated (memcpy to a null pointer: undefined behaviour, which fuzz_png
// found). Such a chunk carries nothing, so it is dropped before decoding;
// past the first malformed chunk the bytes go on unchanged (stb rejects them).
std::string WithoutEmptyIdat(const std::string& b) {
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (b.size() < 8 || b.compare(0, 8, kSignature, 8) != 0) return b;
  auto be32 = [&](size_t at) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) << 24 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3]));
  };
  std::string out = b.substr(0, 8);
  size_t i = 8;
  while (i + 12 <= b.size()) {  // length, type, data, CRC
    const std::uint32_t length = be32(i);
    if (length > b.size() - i - 12) break;
    if (length != 0 || b.compare(i + 4, 4, "IDAT") != 0) out.append(b, i, 12 + length);
    i += 12 + length;
  }
  out.append(b, i, std::string::npos);
  return out;
}

}  // namespace

bool DecodePng(const std::string& raw, Image* out, std::string* error) {
  const std::string bytes = WithoutEmptyIdat(raw);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (!data) {
    if (error) *error = stbi_failure_reason() ? stbi_failure_reason() : "cannot decode";
    return false;
  }
  out->width = w;
  out->height = h;
  out->rgba.assign(data, data + static_cast<size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

ImageDiff CompareImages(const Image& a, const Image& b) {
  ImageDiff d;
  d.visual = a;
  double sum = 0;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int diff = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
      worst = std::max(worst, diff);
      sum += diff;
    }
    d.max_diff = std::max(d.max_diff, worst);
    std::uint8_t* px = &d.visual.rgba[4 * i];
    const std::uint8_t grey = static_cast<std::uint8_t>((px[0] + px[1] + px[2]) / 6);
    if (worst > 40) ++d.strong_pixels;
    if (worst > 0) {
      ++d.differing_pixels;
      px[0] = static_cast<std::uint8_t>(std::min(255, 128 + worst));
      px[1] = px[2] = 0;
    } else {
      px[0] = px[1] = px[2] = grey;
    }
    px[3] = 255;
  }
  d.mean_diff = n ? sum / (4.0 * n) : 0;
  return d;
}

bool IsUniform(const Image& img) {
  for (size_t i = 4; i < img.rgba.size(); i += 4)
    if (std::memcmp(&img.rgba[i], &img.rgba[0], 3) != 0) return false;
  return true;
}

}  // namespace lksim
