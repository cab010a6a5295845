#pragma once
// The one anti-windup rule of lksim's controllers (speed PI, traction
// control, current loop, lane keeping's angle loop): a PI with a
// feed-forward term, its output clamped to [lo, hi], and conditional
// integration. The integral of the error advances unless the output is
// clamped and the error would drive it further into the clamp; so it never
// winds up, and it starts to unwind the moment the error changes sign.
#include <algorithm>

namespace lksim {

struct PiGains {
  double kp = 0;  // output per unit of error
  double ki = 0;  // output per unit of error integral (error x s)
};

// Returns clamp(feedforward + kp e + ki (integral + e dt), lo, hi) and
// advances `integral` (error x s) by the rule above. Requires ki >= 0.
inline double UpdateClampedPi(const PiGains& g, double error, double dt_s, double lo, double hi,
                              double& integral, double feedforward = 0) {
  const double unclamped = feedforward + g.kp * error + g.ki * (integral + error * dt_s);
  const double out = std::clamp(unclamped, lo, hi);
  const bool pushes_further = (unclamped > hi && error > 0) || (unclamped < lo && error < 0);
  if (!pushes_further) integral += error * dt_s;
  return out;
}

}  // namespace lksim
