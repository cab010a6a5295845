// Soak: an hour of simulated time in the window's real-time loop (Session,
// 60 Hz frames, driven headless at full speed), with the driver steering on
// and off. No NaN, no growth in memory once the buffers are full, and the
// invariants that must not drift: the lane keeping keeps the car in the lane
// and the speed controller holds the speed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "io/scenario_loader.h"
#include "session.h"

namespace lksim {
namespace {

long RssKib() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(1 << 12, '\n');
  }
  return 0;
}

TEST(Soak, OneHourInTheWindowLoop) {
  Session s(LoadScenario("paper_case1_straight", {"duration_s=3600",
                                                 R"(road.segments=[{"type":"arc","length_m":30000,"radius_m":500}])"}));
  s.input.use_script = false;
  const double frame = 1.0 / 60;
  long rss_at_10min = 0, peak = 0;
  double worst_offset = 0, worst_speed_error = 0;
  for (long k = 0; s.state().time_s < 3600; ++k) {
    // Every 40 s the driver nudges the wheel for 0.5 s, alternating sides.
    const double t = s.state().time_s;
    const double phase = std::fmod(t, 40.0);
    s.input.key_direction = phase > 20 && phase < 20.5 ? ((static_cast<long>(t / 40) % 2) ? 1 : -1) : 0;
    s.input.key_level_nm = 1.5;
    s.Advance(frame);
    const Telemetry& now = s.Now();
    ASSERT_TRUE(std::isfinite(now.vehicle.x_m) && std::isfinite(now.eps.motor_current_a)) << "t=" << t;
    if (t > 5) {
      worst_offset = std::max(worst_offset, std::fabs(now.lateral_offset_m));
      worst_speed_error = std::max(worst_speed_error, std::fabs(now.vehicle.vx_mps - 20 / 3.6));
    }
    if (k % 3600 == 0) {
      const long rss = RssKib();
      peak = std::max(peak, rss);
      if (rss_at_10min == 0 && t >= 600) rss_at_10min = rss;
    }
  }
  const long rss_end = RssKib();
  RecordProperty("peak_rss_kib", static_cast<int>(peak));
  std::printf("soak: 3600 s simulated, peak RSS %ld KiB, RSS at 10 min %ld KiB, at 60 min %ld KiB, "
              "max |offset| %.3f m, max |speed error| %.3f m/s\n",
              peak, rss_at_10min, rss_end, worst_offset, worst_speed_error);
  // The history (60 s) and rewind (10 s) buffers are full after a minute:
  // from 10 to 60 minutes memory must not grow (1 MiB allowance for the
  // allocator). Under AddressSanitizer RSS grows by its quarantine of freed
  // blocks instead, so there LeakSanitizer's verdict at exit is the check.
#ifndef __SANITIZE_ADDRESS__
  EXPECT_LT(rss_end - rss_at_10min, 1024);
#endif
  EXPECT_LT(worst_offset, 1.0);       // never left the lane (edge margin ~0.95 m)
  EXPECT_LT(worst_speed_error, 0.3);  // the speed held for an hour
  EXPECT_LE(s.History().size(), 6600u);
}

}  // namespace
}  // namespace lksim
