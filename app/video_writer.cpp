#include "video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace lksim {

bool FfmpegAvailable() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && access((dir + "/ffmpeg").c_str(), X_OK) == 0) return true;
  return false;
}

VideoWriter::VideoWriter(std::string path, int w, int h, double fps) : path_(std::move(path)), width_(w), height_(h) {
  if (!FfmpegAvailable())
    throw std::runtime_error("ffmpeg not found on PATH: install it (tools/setup does) or use --frames DIR");
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  tmp_ = path_ + ".tmp-" + std::to_string(getpid()) + ".mp4";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps);
  const std::string size = std::to_string(w) + "x" + std::to_string(h);
  // Frames of even size go as YUV 4:2:0, converted on the writer thread
  // (ToYuv420): ffmpeg's own conversion cost more, and the pipe carries 1.5
  // bytes a pixel instead of 4. x264's veryfast preset with the macroblock
  // search cut down (no sub-partitions, diamond search, one subpixel
  // refinement): the moving ground's detail made its analysis the export's
  // largest cost; the file is about a fifth larger at the same quality
  // target (docs/performance.md).
  yuv_ = w % 2 == 0 && h % 2 == 0;
  const std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
                                         "-pix_fmt", yuv_ ? "yuv420p" : "rgba", "-s", size, "-r", rate, "-i", "-",
                                         "-c:v", "libx264", "-preset", "veryfast", "-x264-params",
                                         "partitions=none:subme=1:me=dia", "-pix_fmt", "yuv420p", "-movflags",
                                         "+faststart", tmp_};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give an error, not kill us
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe for ffmpeg");
  // A 1 MB pipe (the default limit) instead of 64 KB: fewer switches between
  // the writer and ffmpeg per frame. Best effort: a smaller pipe still works.
  (void)fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);
  // The child reads the pipe as its stdin; neither end leaks into it otherwise (O_CLOEXEC).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  const int rc = posix_spawnp(&child_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    child_ = -1;
    throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(rc));
  }
  pipe_ = fdopen(fds[1], "w");
  if (!pipe_) {
    close(fds[1]);
    ClosePipeAndWait();
    throw std::runtime_error("cannot open the pipe to ffmpeg");
  }
  writer_ = std::thread([this] { Feed(); });
}

VideoWriter::~VideoWriter() {
  StopFeeding();
  if (done_) return;
  ClosePipeAndWait();
  std::filesystem::remove(tmp_);
}

int VideoWriter::ClosePipeAndWait() {
  if (pipe_) fclose(pipe_);  // ffmpeg sees the end of its input
  pipe_ = nullptr;
  int status = -1;
  if (child_ > 0)
    while (waitpid(child_, &status, 0) < 0 && errno == EINTR) {
    }
  child_ = -1;
  return status;
}

// BT.601 limited range, as ffmpeg converts RGB for H.264: Y from each pixel,
// U and V from each 2x2 block's mean (the sums of four, hence >> 10).
void ToYuv420(const Image& f, std::vector<std::uint8_t>* out) {
  const int w = f.width, h = f.height;
  out->resize(static_cast<size_t>(w) * h * 3 / 2);
  std::uint8_t* y_plane = out->data();
  std::uint8_t* u_plane = y_plane + static_cast<size_t>(w) * h;
  std::uint8_t* v_plane = u_plane + static_cast<size_t>(w / 2) * (h / 2);
  const std::uint8_t* px = f.rgba.data();
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* row = px + static_cast<size_t>(y) * w * 4;
    std::uint8_t* yr = y_plane + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const int r = row[4 * x], g = row[4 * x + 1], b = row[4 * x + 2];
      yr[x] = static_cast<std::uint8_t>(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
    }
  }
  for (int y = 0; y < h / 2; ++y) {
    const std::uint8_t* r0 = px + static_cast<size_t>(2 * y) * w * 4;
    const std::uint8_t* r1 = r0 + static_cast<size_t>(w) * 4;
    std::uint8_t* ur = u_plane + static_cast<size_t>(y) * (w / 2);
    std::uint8_t* vr = v_plane + static_cast<size_t>(y) * (w / 2);
    for (int x = 0; x < w / 2; ++x) {
      const int i = 8 * x;
      const int r = r0[i] + r0[i + 4] + r1[i] + r1[i + 4];
      const int g = r0[i + 1] + r0[i + 5] + r1[i + 1] + r1[i + 5];
      const int b = r0[i + 2] + r0[i + 6] + r1[i + 2] + r1[i + 6];
      ur[x] = static_cast<std::uint8_t>(((-38 * r - 74 * g + 112 * b + 512) >> 10) + 128);
      vr[x] = static_cast<std::uint8_t>(((112 * r - 94 * g - 18 * b + 512) >> 10) + 128);
    }
  }
}

void VideoWriter::Feed() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, all written
    Image f = std::move(queue_.front());
    lock.unlock();
    bool ok;
    if (yuv_) {
      ToYuv420(f, &yuv_buffer_);
      ok = fwrite(yuv_buffer_.data(), 1, yuv_buffer_.size(), pipe_) == yuv_buffer_.size();
    } else {
      ok = fwrite(f.rgba.data(), 1, f.rgba.size(), pipe_) == f.rgba.size();
    }
    lock.lock();
    queue_.pop_front();
    if (!ok) {
      failed_ = true;
      queue_.clear();
    }
    cv_.notify_all();
    if (failed_) return;
  }
}

void VideoWriter::StopFeeding() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
}

void VideoWriter::Write(Image f) {
  if (f.width != width_ || f.height != height_) throw std::runtime_error("video frame size changed");
  std::unique_lock<std::mutex> lock(mu_);
  // The frame being written stays at the queue's front: two means one waits.
  cv_.wait(lock, [&] { return failed_ || queue_.size() < 2; });
  if (failed_) throw std::runtime_error(path_ + ": ffmpeg stopped accepting frames");
  queue_.push_back(std::move(f));
  cv_.notify_all();
}

void VideoWriter::Finish() {
  StopFeeding();
  if (failed_) {
    ClosePipeAndWait();
    done_ = true;
    std::filesystem::remove(tmp_);
    throw std::runtime_error(path_ + ": ffmpeg stopped accepting frames");
  }
  const int status = ClosePipeAndWait();
  done_ = true;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(tmp_);
    throw std::runtime_error(path_ + ": ffmpeg failed (exit status " + std::to_string(status) + ")");
  }
  std::filesystem::rename(tmp_, path_);
}

}  // namespace lksim
