#include "simulation.h"

#include <algorithm>
#include <cmath>

namespace lksim {

SpeedControlParams DefaultSpeedControl(const VehicleParams& v, double target_speed_mps) {
  SpeedControlParams c;
  c.target_speed_mps = target_speed_mps;
  // Torque for 1 m/s^2 per m/s of error, at the wheel radius: tau ~ 1 s.
  const double radius = v.tyre_front.UNLOADED_RADIUS;
  c.kp_nm_per_mps = v.mass_kg * radius * 1.0;
  c.ki_nm_per_m = v.mass_kg * radius * 0.25;
  return c;
}

State InitialState(const Params& p, double initial_speed_mps) {
  State s;
  const double v0 = initial_speed_mps >= 0 ? initial_speed_mps : p.speed.target_speed_mps;
  s.vehicle = VehicleAtSpeed(p.vehicle, v0);
  return s;
}

namespace {

double RoadWheelAngle(const Params& p, const Inputs& in, double t) {
  return in.override_road_wheel_angle ? in.road_wheel_angle_rad : p.road_wheel_angle_rad.At(t);
}

double TargetSpeed(const Params& p, double t) {
  return p.speed.target_speed_mps + p.speed.target_ramp_mps2 * t;
}

}  // namespace

void Step(const Params& p, State& s, const Inputs& in) {
  const double t = static_cast<double>(s.step_index) * p.dt_s;
  VehicleInputs u;
  u.friction = p.friction;
  u.road_wheel_angle_rad = RoadWheelAngle(p, in, t + 0.5 * p.dt_s);

  // PI speed control on the front (driven) wheels at the controller rate,
  // clamped with anti-windup; the torque is held between updates.
  const bool control_tick = s.step_index % p.control_every_steps == 0;
  if (control_tick && p.speed.enabled) {
    const double period = p.dt_s * p.control_every_steps;
    const double err = TargetSpeed(p, t) - s.vehicle.vx_mps;
    const double limit = p.vehicle.max_drive_torque_nm;
    const double unclamped = p.speed.kp_nm_per_mps * err + p.speed.ki_nm_per_m * s.speed_error_integral_m;
    const double drive_total = std::clamp(unclamped, -limit, limit);
    if (drive_total == unclamped || (unclamped > limit) != (err > 0))
      s.speed_error_integral_m += err * period;
    s.drive_torque_front_nm = drive_total / 2;
  }
  u.drive_torque_nm[kFL] = u.drive_torque_nm[kFR] = s.drive_torque_front_nm;

  StepVehicleRk4(p.vehicle, s.vehicle, u, p.dt_s);
  s.step_index += 1;
  s.time_s = static_cast<double>(s.step_index) * p.dt_s;
}

Telemetry Observe(const Params& p, const State& s, const Inputs& in) {
  Telemetry tel;
  tel.time_s = s.time_s;
  tel.vehicle = s.vehicle;
  VehicleInputs u;
  u.friction = p.friction;
  u.road_wheel_angle_rad = RoadWheelAngle(p, in, s.time_s);
  u.drive_torque_nm[kFL] = u.drive_torque_nm[kFR] = s.drive_torque_front_nm;
  VehicleDerivative(p.vehicle, s.vehicle, u, &tel.forces);
  tel.road_wheel_angle_rad = u.road_wheel_angle_rad;
  tel.drive_torque_front_nm = s.drive_torque_front_nm;
  tel.target_speed_mps = TargetSpeed(p, s.time_s);
  return tel;
}

std::string FirstNonFinite(const State& s) {
  static const char* const kNames[VehicleState::kSize] = {
      "vx_mps", "vy_mps", "yaw_rate_radps", "wheel_speed_fl_radps", "wheel_speed_fr_radps",
      "wheel_speed_rl_radps", "wheel_speed_rr_radps", "x_m", "y_m", "yaw_rad",
      "kappa_fl", "kappa_fr", "kappa_rl", "kappa_rr",
      "tan_alpha_fl", "tan_alpha_fr", "tan_alpha_rl", "tan_alpha_rr",
      "load_transfer_ax_mps2", "load_transfer_ay_mps2"};
  const VehicleState::Vec v = s.vehicle.Pack();
  for (int i = 0; i < VehicleState::kSize; ++i)
    if (!std::isfinite(v[i])) return kNames[i];
  if (!std::isfinite(s.speed_error_integral_m)) return "speed_error_integral_m";
  return "";
}

}  // namespace lksim
