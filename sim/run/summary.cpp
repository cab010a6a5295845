#include "run/summary.h"

#include <algorithm>
#include <cmath>

namespace lksim {

void Summary::Add(const Telemetry& t) {
  ++samples;
  duration_s = t.time_s;
  max_abs_lateral_accel_mps2 = std::max(max_abs_lateral_accel_mps2, std::fabs(t.forces.ay_mps2));
  max_abs_yaw_rate_radps = std::max(max_abs_yaw_rate_radps, std::fabs(t.vehicle.yaw_rate_radps));
  max_abs_road_wheel_angle_rad = std::max(max_abs_road_wheel_angle_rad, std::fabs(t.road_wheel_angle_rad));
  final_speed_mps = std::hypot(t.vehicle.vx_mps, t.vehicle.vy_mps);
  final_x_m = t.vehicle.x_m;
  final_y_m = t.vehicle.y_m;
  final_yaw_rad = t.vehicle.yaw_rad;
  final_lateral_accel_mps2 = t.forces.ay_mps2;
  final_yaw_rate_radps = t.vehicle.yaw_rate_radps;
}

}  // namespace lksim
