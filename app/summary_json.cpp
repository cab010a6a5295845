#include "summary_json.h"

namespace lksim {

nlohmann::json SummaryToJson(const Scenario& sc, const Summary& s) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["source"] = sc.source;
  j["duration_s"] = s.duration_s;
  j["dt_s"] = sc.params.dt_s;
  j["samples"] = s.samples;
  j["steps"] = s.steps;
  j["max_abs_lateral_accel_mps2"] = s.max_abs_lateral_accel_mps2;
  j["max_abs_yaw_rate_radps"] = s.max_abs_yaw_rate_radps;
  j["max_abs_road_wheel_angle_rad"] = s.max_abs_road_wheel_angle_rad;
  j["final_speed_mps"] = s.final_speed_mps;
  j["final_x_m"] = s.final_x_m;
  j["final_y_m"] = s.final_y_m;
  j["final_yaw_rad"] = s.final_yaw_rad;
  j["final_lateral_accel_mps2"] = s.final_lateral_accel_mps2;
  j["final_yaw_rate_radps"] = s.final_yaw_rate_radps;
  return j;
}

}  // namespace lksim
