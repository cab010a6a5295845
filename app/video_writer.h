#pragma once
// MP4 export: raw RGBA frames piped to ffmpeg (H.264, yuv420p), written to a
// temporary name and renamed by Finish(); removed if Finish() never runs.
#include <cstdio>
#include <string>

#include "render/image.h"

namespace lksim {

class VideoWriter {
 public:
  VideoWriter(std::string path, int width, int height, double fps);  // throws if ffmpeg is missing
  ~VideoWriter();
  void Write(const Image& frame);
  void Finish();  // waits for ffmpeg, checks its status, renames into place

 private:
  std::string path_, tmp_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  bool done_ = false;
};

// True when `ffmpeg` is on PATH.
bool FfmpegAvailable();

}  // namespace lksim
