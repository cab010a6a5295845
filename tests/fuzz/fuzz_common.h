#pragma once
// Shared by the libFuzzer harnesses: inputs go through the real, path-based
// loaders, so each harness writes its bytes to a private file in /dev/shm.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace lksim::fuzz {

inline std::string WriteInput(const uint8_t* data, size_t size, const char* ext) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/lksim_fuzz_" + std::to_string(getpid()) + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return path;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace lksim::fuzz
