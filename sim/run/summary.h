#pragma once
// Scalar results of a run, accumulated sample by sample (the JSON summary).
#include <string>

#include "simulation.h"

namespace lksim {

struct Summary {
  std::string scenario;
  double duration_s = 0;
  long samples = 0;
  long steps = 0;
  double max_abs_lateral_accel_mps2 = 0;
  double max_abs_yaw_rate_radps = 0;
  double max_abs_road_wheel_angle_rad = 0;
  double final_speed_mps = 0;
  double final_x_m = 0, final_y_m = 0, final_yaw_rad = 0;
  double final_lateral_accel_mps2 = 0;
  double final_yaw_rate_radps = 0;

  void Add(const Telemetry& t);
};

}  // namespace lksim
