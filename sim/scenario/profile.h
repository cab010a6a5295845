#pragma once
// A scalar input as a function of time: the open-loop road-wheel angle, or a
// driver torque table. Values are SI (rad, N m); the scenario file may use
// other units and converts at load time.

#include <utility>
#include <vector>

namespace lksim {

struct Profile {
  enum class Kind { kZero, kStep, kRamp, kSine, kTable };
  Kind kind = Kind::kZero;
  double start_s = 0;    // step, ramp, sine: time the input starts
  double amplitude = 0;  // step: final value; sine: peak value
  double rise_s = 0;     // step: linear rise time (0 = ideal step)
  double rate_per_s = 0; // ramp: slope
  double limit = 0;      // ramp: |value| is capped here (0 = no cap)
  double frequency_hz = 0;  // sine
  double cycles = 0;        // sine: number of periods, then 0 (0 = forever)
  std::vector<std::pair<double, double>> table;  // [time_s, value], linear, held at the ends

  double At(double t_s) const;
};

}  // namespace lksim
