#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lksim {

Progress::Progress(std::string command, std::string units, long total)
    : command_(std::move(command)), units_(std::move(units)), total_(total), tty_(isatty(2)) {}

void Progress::Update(long done) {
  const int pct = static_cast<int>(100 * done / std::max(1L, total_));
  if (tty_) {
    const int bars = pct / 4;
    std::fprintf(stderr, "\r[%-25s] %3d%% (%ld/%ld %s)", std::string(bars, '#').c_str(), pct, done, total_,
                 units_.c_str());
    if (done == total_) std::fprintf(stderr, "\n");
  } else if (pct / 10 != last_ / 10 || done == total_) {
    std::fprintf(stderr, "lksim: %s: %d%% (%ld/%ld %s)\n", command_.c_str(), pct, done, total_, units_.c_str());
  }
  last_ = pct;
}

}  // namespace lksim
