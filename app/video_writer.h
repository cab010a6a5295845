#pragma once
// MP4 export: raw RGBA frames piped to ffmpeg (H.264, yuv420p), written to a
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
};

// True when `ffmpeg` is on PATH.
bool FfmpegAvailable();

}  // namespace lksim
