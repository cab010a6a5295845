#include "run/columns.h"

namespace lksim {

const std::vector<Column>& TelemetryColumns() {
  using T = const Telemetry&;
  static const std::vector<Column> cols = {
      {"time_s", [](T t) { return t.time_s; }},
      {"x_m", [](T t) { return t.vehicle.x_m; }},
      {"y_m", [](T t) { return t.vehicle.y_m; }},
      {"yaw_rad", [](T t) { return t.vehicle.yaw_rad; }},
      {"vx_mps", [](T t) { return t.vehicle.vx_mps; }},
      {"vy_mps", [](T t) { return t.vehicle.vy_mps; }},
      {"yaw_rate_radps", [](T t) { return t.vehicle.yaw_rate_radps; }},
      {"road_wheel_angle_rad", [](T t) { return t.road_wheel_angle_rad; }},
      {"longitudinal_accel_mps2", [](T t) { return t.forces.ax_mps2; }},
      {"lateral_accel_mps2", [](T t) { return t.forces.ay_mps2; }},
      {"target_speed_mps", [](T t) { return t.target_speed_mps; }},
      {"drive_torque_front_nm", [](T t) { return t.drive_torque_front_nm; }},
#define LKSIM_WHEEL_COLUMNS(sfx, i)                                                     \
  {"wheel_speed_" sfx "_radps", [](T t) { return t.vehicle.wheel_speed_radps[i]; }},    \
      {"fz_" sfx "_n", [](T t) { return t.forces.wheel[i].fz_n; }},                      \
      {"fx_" sfx "_n", [](T t) { return t.forces.wheel[i].fx_n; }},                      \
      {"fy_" sfx "_n", [](T t) { return t.forces.wheel[i].fy_n; }},                      \
      {"mz_" sfx "_nm", [](T t) { return t.forces.wheel[i].mz_nm; }},                    \
      {"slip_angle_" sfx "_rad", [](T t) { return t.forces.wheel[i].alpha_rad; }},       \
      {"slip_ratio_" sfx, [](T t) { return t.forces.wheel[i].kappa; }},
      LKSIM_WHEEL_COLUMNS("fl", 0) LKSIM_WHEEL_COLUMNS("fr", 1)
      LKSIM_WHEEL_COLUMNS("rl", 2) LKSIM_WHEEL_COLUMNS("rr", 3)
#undef LKSIM_WHEEL_COLUMNS
  };
  return cols;
}

}  // namespace lksim
