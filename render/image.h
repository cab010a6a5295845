#pragma once
// RGBA8 images: the one row-flip (GL's origin is bottom-left, files' top-left),
// PNG encoding and decoding, and the comparison the golden tests and
// `lksim imgdiff` share.
#include <cstdint>
#include <string>
#include <vector>

namespace lksim {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row-major, top row first, 4 bytes per pixel
};

// Reverses the order of rows in place (bottom-up <-> top-down).
void FlipRows(Image& img);

std::string EncodePng(const Image& img);           // PNG file bytes
bool DecodePng(const std::string& bytes, Image* out, std::string* error);

struct ImageDiff {
  int max_diff = 0;           // largest |a - b| over all channels, 0..255
  double mean_diff = 0;       // mean |a - b| over all channels
  long differing_pixels = 0;  // pixels where any channel differs
  long strong_pixels = 0;     // pixels where a channel differs by more than 40 (of 255)
  Image visual;               // the diff picture: grey copy of a, differences in red
};

// Requires equal sizes.
ImageDiff CompareImages(const Image& a, const Image& b);

// True when the image is all one colour (a black or blank frame).
bool IsUniform(const Image& img);

}  // namespace lksim
