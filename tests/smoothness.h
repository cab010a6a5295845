#pragma once
// How smoothly lane keeping acts, from a trace alone (the metrics of the
// driveability issue, computed here, not by the code under test):
//   torsion_bar_deviation_nm  the torsion-bar torque's largest distance from
//                             its own 0.2 s centred moving mean, the window
//                             inside lane_keep
//   jerk_mps3                 the correction's lateral jerk as a 0.5 s moving
//                             average, (a(t + 0.25) - a(t - 0.25)) / 0.5, over
//                             windows inside lane_keep; a = ay - v^2 kappa_road
//   correction_accel_mps2     the largest |ay - v^2 kappa_road| in lane_keep
//   lateral_accel_mps2        the largest |ay| in lane_keep
// Samples before `from_s` are left out (a driver's own release ringing the
// wheel is not lane keeping's).
#include <vector>

#include "simulation.h"

namespace lksim::test {

struct Smoothness {
  double torsion_bar_deviation_nm = 0, torsion_bar_at_s = 0;
  double jerk_mps3 = 0, jerk_at_s = 0;
  double correction_accel_mps2 = 0, accel_at_s = 0;
  double lateral_accel_mps2 = 0, lateral_accel_at_s = 0;
};

Smoothness SmoothnessOf(const Params& p, const std::vector<Telemetry>& rows, double from_s = 0);

}  // namespace lksim::test
