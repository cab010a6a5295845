#pragma once
// MP4 export: frames piped to ffmpeg (H.264, yuv420p; converted to YUV 4:2:0
// here when their size is even, else sent as RGBA), written to a
// temporary name and renamed by Finish(); removed if Finish() never runs.
// ffmpeg is started with an argument vector (posix_spawnp), no shell: any
// character in the path is the path's.
// A writer thread feeds the pipe, so that the caller renders the next frame
// while ffmpeg takes this one (at most two frames wait).
#include <sys/types.h>

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <cstdint>

#include "render/image.h"

namespace lksim {

class VideoWriter {
 public:
  VideoWriter(std::string path, int width, int height, double fps);  // throws if ffmpeg is missing
  ~VideoWriter();
  // Queues the frame; throws if ffmpeg has stopped accepting frames.
  void Write(Image frame);
  void Finish();  // writes what is queued, waits for ffmpeg, checks its status, renames into place

 private:
  void Feed();          // the writer thread
  void StopFeeding();   // joins it
  std::string path_, tmp_;
  int width_, height_;
  int ClosePipeAndWait();  // the child's wait status
  FILE* pipe_ = nullptr;
  pid_t child_ = -1;
  bool done_ = false;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Image> queue_;
  bool closing_ = false, failed_ = false;
  std::thread writer_;
  bool yuv_ = false;
  std::vector<std::uint8_t> yuv_buffer_;
};

// An RGBA frame of even width and height as planar YUV 4:2:0 (BT.601 limited
// range: Y 16-235, U and V 16-240, chroma the mean of each 2x2 block).
void ToYuv420(const Image& f, std::vector<std::uint8_t>* out);

// True when `ffmpeg` is on PATH.
bool FfmpegAvailable();

}  // namespace lksim
