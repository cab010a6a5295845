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
  const std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-f", "rawvideo",
                                         "-pix_fmt", "rgba", "-s", size, "-r", rate, "-i", "-", "-c:v", "libx264",
                                         "-preset", "veryfast", "-pix_fmt", "yuv420p", "-movflags", "+faststart", tmp_};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg must give an error, not kill us
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe for ffmpeg");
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

void VideoWriter::Feed() {
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, all written
    Image f = std::move(queue_.front());
    lock.unlock();
    const bool ok = fwrite(f.rgba.data(), 1, f.rgba.size(), pipe_) == f.rgba.size();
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
