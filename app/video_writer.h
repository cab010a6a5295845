#pragma once
// MP4 export: raw RGBA frames piped to ffmpeg (H.264, yuv420p), written to a
// temporary name and renamed by Finish(); removed if Finish() never runs.
// A writer thread feeds the pipe, so that the caller renders the next frame
// while ffmpeg takes this one (at most two frames wait).
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"

namespace lksim {

// What the caller hands in: RGBA images (ffmpeg converts them), or planar
// YUV 4:2:0 frames already converted (render/yuv_converter.h).
enum class VideoInput { kRgba, kYuv420 };

class VideoWriter {
 public:
  // Throws if ffmpeg is missing.
  VideoWriter(std::string path, int width, int height, double fps, VideoInput input = VideoInput::kRgba);
  ~VideoWriter();
  // Queue a frame (throw if ffmpeg has stopped accepting frames): an RGBA
  // image, or Y, Cb, Cr planes (width*height*3/2 bytes), as constructed.
  void Write(Image frame);
  void WriteYuv(std::vector<std::uint8_t> planes);
  void Finish();  // writes what is queued, waits for ffmpeg, checks its status, renames into place

 private:
  void Queue(std::vector<std::uint8_t> bytes);
  void Feed();          // the writer thread
  void StopFeeding();   // joins it
  std::string path_, tmp_;
  int width_, height_;
  VideoInput input_;
  FILE* pipe_ = nullptr;
  bool done_ = false;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<std::uint8_t>> queue_;
  bool closing_ = false, failed_ = false;
  std::thread writer_;
};

// True when `ffmpeg` is on PATH.
bool FfmpegAvailable();

}  // namespace lksim
