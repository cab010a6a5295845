#include "smoothness.h"

#include <cmath>

#include "sensing.h"

namespace lksim::test {

Smoothness SmoothnessOf(const Params& p, const std::vector<Telemetry>& rows, double from_s) {
  Smoothness out;
  const size_t n = rows.size();
  if (n < 3) return out;
  const double dt = rows[1].time_s - rows[0].time_s;
  // The correction's lateral acceleration: relative to the road's curvature at the car.
  std::vector<double> accel(n), bar(n);
  for (size_t i = 0; i < n; ++i) {
    const Telemetry& t = rows[i];
    const double v = std::hypot(t.vehicle.vx_mps, t.vehicle.vy_mps);
    const double kappa = SenseRoad(p.road, p.vehicle, t.vehicle, t.station_m).cg.curvature_1pm;
    accel[i] = t.forces.ay_mps2 - v * v * kappa;
    bar[i] = t.torsion_bar_torque_nm;
  }
  auto lane_keep = [&](size_t i) { return rows[i].mode == Mode::kLaneKeep && rows[i].time_s >= from_s; };
  const long half_mean = std::lround(0.1 / dt), half_jerk = std::lround(0.25 / dt);
  for (size_t i = 0; i < n; ++i) {
    if (!lane_keep(i)) continue;
    // The centred 0.2 s mean, its window inside lane keeping (what the
    // assist or a driver did before it is not lane keeping's ringing).
    if (i >= static_cast<size_t>(half_mean) && i + half_mean < n && lane_keep(i - half_mean) &&
        lane_keep(i + half_mean)) {
      double mean = 0;
      for (size_t k = i - half_mean; k <= i + half_mean; ++k) mean += bar[k];
      mean /= static_cast<double>(2 * half_mean + 1);
      if (std::fabs(bar[i] - mean) > out.torsion_bar_deviation_nm)
        out.torsion_bar_deviation_nm = std::fabs(bar[i] - mean), out.torsion_bar_at_s = rows[i].time_s;
    }
    if (std::fabs(accel[i]) > out.correction_accel_mps2)
      out.correction_accel_mps2 = std::fabs(accel[i]), out.accel_at_s = rows[i].time_s;
    if (std::fabs(rows[i].forces.ay_mps2) > out.lateral_accel_mps2)
      out.lateral_accel_mps2 = std::fabs(rows[i].forces.ay_mps2), out.lateral_accel_at_s = rows[i].time_s;
    // A jerk window inside lane keeping.
    if (i < static_cast<size_t>(half_jerk) || i + half_jerk >= n) continue;
    if (!lane_keep(i - half_jerk) || !lane_keep(i + half_jerk)) continue;
    const double jerk = (accel[i + half_jerk] - accel[i - half_jerk]) / (2 * half_jerk * dt);
    if (std::fabs(jerk) > out.jerk_mps3) out.jerk_mps3 = std::fabs(jerk), out.jerk_at_s = rows[i].time_s;
  }
  return out;
}

}  // namespace lksim::test
