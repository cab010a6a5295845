#pragma once
// PID with a first-order filtered derivative and conditional-integration
// anti-windup, run at the controller rate. Output clamped to [-limit, limit].
#include <algorithm>

#include "lks/lks_params.h"

namespace lksim {

struct PidState {
  double integral = 0;       // of the error, rad s
  double last_error = 0;
  double derivative = 0;     // filtered de/dt
  bool primed = false;       // false until the first update after a reset
};

inline double UpdatePid(const PidGains& g, PidState& s, double error, double dt_s, double limit) {
  if (!s.primed) {
    s.last_error = error;
    s.derivative = 0;
    s.primed = true;
  }
  const double raw = (error - s.last_error) / dt_s;
  const double alpha = dt_s / (g.derivative_filter_s + dt_s);
  s.derivative += alpha * (raw - s.derivative);
  s.last_error = error;
  const double unclamped = g.kp * error + g.ki * (s.integral + error * dt_s) + g.kd * s.derivative;
  const double out = std::clamp(unclamped, -limit, limit);
  // Integrate only while not pushing further into saturation.
  if (out == unclamped || (unclamped > 0) != (error > 0)) s.integral += error * dt_s;
  return out;
}

}  // namespace lksim
