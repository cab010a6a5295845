#include "lks/lane_keeping.h"

#include <algorithm>
#include <cmath>

#include "control/pi.h"
#include "lks/preview.h"
#include "sensing.h"
#include "tyre/magic_formula.h"
#include "vehicle/vehicle_model.h"

namespace lksim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The lateral loop's phase-margin target, and the share of the steering lock
// lane keeping may use (the end stop starts at the lock).
constexpr double kPhaseMarginRad = 45.0 * kPi / 180.0;
constexpr double kLockShare = 0.97;
constexpr double kMinSpeedMps = 1.0;  // below: curvature limits are taken at this speed
constexpr double kIntegralReachM = 0.5;  // the lateral integral runs within this of the lane

// Damping at the column seen by the motor, N m s/rad: mechanical (both
// columns) plus the back EMF's electrical damping (Gm Ka)(Gm KE) / R.
double ColumnDamping(const EpsParams& e) {
  return e.lower_damping_total() + e.steering_wheel_damping_nms +
         e.worm_gear_ratio * e.motor_torque_constant_nmpa * e.worm_gear_ratio * e.motor_back_emf_vspradps /
             e.motor_resistance_ohm;
}

// Stall torque at the column per volt, N m/V: Gm Ka / R.
double VoltageGain(const EpsParams& e) {
  return e.worm_gear_ratio * e.motor_torque_constant_nmpa / e.motor_resistance_ohm;
}

}  // namespace

LateralModel LateralModelOf(const VehicleParams& v) {
  const auto fz = StaticWheelLoads(v);
  LateralModel m;
  m.front_cornering_stiffness_nprad = 2 * std::fabs(MfCorneringStiffness(v.tyre_front, fz[kFL]));
  m.rear_cornering_stiffness_nprad = 2 * std::fabs(MfCorneringStiffness(v.tyre_rear, fz[kRL]));
  m.understeer_gradient_rad_s2pm =
      v.mass_kg / v.wheelbase_m() *
      (v.cg_to_rear_axle_m / m.front_cornering_stiffness_nprad - v.cg_to_front_axle_m / m.rear_cornering_stiffness_nprad);
  return m;
}

double SteeringForCurvature(const VehicleParams& v, const LateralModel& m, double speed, double curvature) {
  return v.steering_ratio * (v.wheelbase_m() + m.understeer_gradient_rad_s2pm * speed * speed) * curvature;
}

double VehicleLateralLag(const VehicleParams& v, const LateralModel& m, double speed) {
  // a_y / delta = G (1 + b1 s + b2 s^2) / (1 + a1 s + a2 s^2), b1 = b / v,
  // a1 = 2 zeta / w_n of the yaw-sideslip mode (single-track model).
  const double cf = m.front_cornering_stiffness_nprad, cr = m.rear_cornering_stiffness_nprad;
  const double a = v.cg_to_front_axle_m, b = v.cg_to_rear_axle_m, l = v.wheelbase_m();
  const double mass = v.mass_kg, jz = v.yaw_inertia_kgm2;
  const double vv = std::max(speed, kMinSpeedMps);
  const double den = cf * cr * l * l + mass * vv * vv * (b * cr - a * cf);
  if (den <= 0) return 1.0;  // beyond an oversteering car's critical speed: a long, safe lag
  const double a1 = vv * ((cf + cr) * jz + (a * a * cf + b * b * cr) * mass) / den;
  return a1 - b / vv;
}

PidGains DeriveAngleLoopGains(const EpsParams& e, double bandwidth) {
  // theta_d / U ~ gain / (s (J s + B)): below B / J the loop gain is
  // kp gain / (B w), so kp = w_c B / gain; the PI's zero sits at w_c / 5.
  PidGains g;
  g.kp = bandwidth * ColumnDamping(e) / VoltageGain(e);
  g.ki = g.kp * bandwidth / 5;
  g.kd = 0;
  g.derivative_filter_s = 0.02;
  return g;
}

namespace {

double LoopLag(const LksParams& p, const VehicleParams& v, const EpsParams& e, const LateralModel& m, double speed) {
  const double crossover = p.pid.kp * VoltageGain(e) / ColumnDamping(e);  // the angle loop's
  const double actuator_lag = crossover > 0 ? 1 / crossover : 1.0;
  return std::max(0.02, actuator_lag + VehicleLateralLag(v, m, speed));
}

double PreviewTimeForLag(const LksParams& p, double lag) {
  // Guo's preview is a PD on the lateral error, e'' = -(2/T^2) e - (2/T) e',
  // whose crossover is w_c = x / T with x^4 = 4 x^2 + 4 and whose phase
  // margin is atan(x) = 65.5 deg. A lag tau costs atan(w_c tau); keeping
  // kPhaseMarginRad needs T >= x tau / tan(atan(x) - margin).
  const double x = std::sqrt(2 + 2 * std::sqrt(2.0));
  const double needed = x * lag / std::tan(std::atan(x) - kPhaseMarginRad);
  return std::min(std::max(p.preview_time_s, needed), 10.0);
}

}  // namespace

double LateralLoopLag(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed) {
  return LoopLag(p, v, e, LateralModelOf(v), speed);
}

double PreviewTime(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed) {
  return PreviewTimeForLag(p, LateralLoopLag(p, v, e, speed));
}

LaneView MakeLaneView(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed) {
  LaneView view;
  view.model = LateralModelOf(v);
  view.speed_mps = speed;
  view.loop_lag_s = LoopLag(p, v, e, view.model, speed);
  view.preview_time_s = PreviewTimeForLag(p, view.loop_lag_s);
  return view;
}

namespace {

// Guo's PD as a lateral acceleration: kappa_guo - kappa_road = -(2/T^2) e - (2/T) e'
// in the small-angle limit, so its crossover is x / T (PreviewTime).
double LateralCrossover(double preview_time_s) { return std::sqrt(2 + 2 * std::sqrt(2.0)) / preview_time_s; }

// The side the car is leaving the lane on right now (+1 left, -1 right), or
// 0: moving toward a boundary it is already past, or toward one that it can
// only stop short of with more than half the lateral-acceleration limit,
// v^2 / (2 margin) > a_max / 2 (the preview's PD is made for less).
double DepartingSide(const LksParams& p, const LaneView& view) {
  if (view.lateral_speed_mps == 0) return 0;
  const double side = view.lateral_speed_mps > 0 ? 1.0 : -1.0;
  const double margin = side > 0 ? view.left_margin_m : view.right_margin_m;
  const double v = view.lateral_speed_mps;
  return margin < 0 || v * v > p.max_lateral_accel_mps2 * margin ? side : 0;
}

// The kill's lateral acceleration relative to the road: the whole limit
// back toward the lane, tapering near the end to a P on the lateral speed
// with gain 1 / lag. A plain bang-bang to zero lateral speed would overshoot
// by the speed the car gains during the loop's lag (the car keeps turning
// for that long after the wheel straightens) and come back too fast.
double KillCorrection(const LksParams& p, const LaneView& view, double side) {
  const double outward = std::max(0.0, side * view.lateral_speed_mps);
  return -side * std::min(p.max_lateral_accel_mps2, outward / view.loop_lag_s);
}

}  // namespace

double ReturnSpeedCap(const LksParams& p, const VehicleParams& v, const Road& road, double station_m) {
  const LaneBoundaries b = road.BoundariesAt(station_m);
  const double room = std::max(0.1, 0.5 * (b.left_m - b.right_m) - EdgeHalfWidth(v, true));
  return std::sqrt(p.max_lateral_accel_mps2 * room);
}

void UpdateDepartureKill(const LksParams& p, const LaneView& view, double dt, LaneKeepingState& lk) {
  const bool holding = lk.kill_side != 0 && lk.kill_side * view.lateral_speed_mps > 0;  // still moving out
  if (!holding) {
    const double side = DepartingSide(p, view);
    if (side != lk.kill_side) lk.kill_trim_mps2 = 0;
    lk.kill_side = side;
  }
  if (lk.kill_side == 0) return;
  // The steady-state model under-predicts the steering near the tyres'
  // limit; the accelerometer tells how much of the asked correction arrives.
  // An integral on the shortfall, with its crossover at 1 / (2 lag) (60 deg
  // of phase against the loop's lag), makes up for it.
  const double limit = p.max_lateral_accel_mps2;
  const double achieved = view.lateral_accel_mps2 - view.speed_mps * view.speed_mps * view.road_curvature_1pm;
  const double shortfall = KillCorrection(p, view, lk.kill_side) - achieved;
  lk.kill_trim_mps2 = std::clamp(lk.kill_trim_mps2 + shortfall * dt / (2 * view.loop_lag_s),
                                 -limit, limit);
}

double LaneKeepingCommand(const LksParams& p, const VehicleParams& v, const Road& road, const VehicleState& s,
                          double station_m, const LaneView& view, const LaneKeepingState& lk) {
  const double speed = view.speed_mps;
  const PreviewParams pp{v.steering_ratio, v.wheelbase_m(), view.preview_time_s, p.min_preview_distance_m};
  // Guo's angle is i L kappa: its curvature; the correction beyond the road's
  // own curvature, plus the integral action, limited in lateral acceleration.
  const double guo_curvature = PreviewSteeringWheelAngle(pp, road, s, station_m) / (v.steering_ratio * v.wheelbase_m());
  const double vv = std::max(speed, kMinSpeedMps);
  const double t = pp.preview_time_s;
  const double limit = p.max_lateral_accel_mps2;
  double correction = KillCorrection(p, view, lk.kill_side) + lk.kill_trim_mps2;
  if (lk.kill_side == 0) {
    const double integral = std::clamp(LateralCrossover(t) / 10 * lk.lateral_error_integral_mps, -limit / 2, limit / 2);
    correction = (guo_curvature - view.road_curvature_1pm) * vv * vv + integral;
    // Guo's PD is a = (2/T) (v_want - e') with v_want = -e / T: far out it
    // would come back at e / T. The return speed is capped at the speed from
    // which max_lateral_accel_mps2 / 2 stops the car within the lane.
    const double to_centre = view.lateral_offset_m > 0 ? -1.0 : 1.0;
    const double inward = to_centre * view.lateral_speed_mps;
    const double cap = (2 / t) * (ReturnSpeedCap(p, v, road, station_m) - inward);
    if (to_centre * correction > cap) correction = to_centre * cap;
    correction = std::clamp(correction, -limit, limit);
  }
  const double curvature = view.road_curvature_1pm + correction / (vv * vv);
  const double lock = kLockShare * v.steering_lock_rad;
  return std::clamp(SteeringForCurvature(v, view.model, speed, curvature), -lock, lock);
}

void IntegrateLateralError(const LksParams& p, const LaneView& view, double dt, LaneKeepingState& lk) {
  // An integral on the offset with its zero a tenth of the crossover below
  // it (5.7 deg of phase): a_i = -w_i (2/T^2) integral(e). It is there for
  // the steady state, so it only runs near the lane (no wheel more than
  // kIntegralReachM past a boundary: a long way back from outside would wind
  // it up) and not in the kill, and it stops at its clamp, half the
  // correction's limit, by the one anti-windup rule.
  if (lk.kill_side != 0 || view.left_margin_m < -kIntegralReachM || view.right_margin_m < -kIntegralReachM) return;
  const double t = view.preview_time_s;
  const double limit = p.max_lateral_accel_mps2 / 2;
  UpdateClampedPi({0, LateralCrossover(t) / 10}, -(2 / (t * t)) * view.lateral_offset_m, dt, -limit, limit,
                  lk.lateral_error_integral_mps);
}

void BeginLaneKeeping(const LksParams& p, const EpsParams& e, LaneKeepingState& s, double angle, double rate,
                      double voltage) {
  s = LaneKeepingState{};
  s.target_angle_rad = angle;
  s.target_rate_radps = rate;
  // The PI's output then starts at the present voltage: ff + ki I = U.
  const double ff = ColumnDamping(e) / VoltageGain(e) * rate;
  s.angle_integral_rad_s = p.pid.ki > 0 ? (voltage - ff) / p.pid.ki : 0;
}

double LaneKeepingVoltage(const LksParams& p, const EpsParams& e, LaneKeepingState& s, double command,
                          double angle, double dt) {
  // The target approaches the command at the fastest rate from which it can
  // still stop at the acceleration cap, within the rate cap; close to it, at
  // gap / (3 dt), a first-order approach that does not chatter in discrete
  // time (the time-optimal rule alone would flip the rate by a dt every tick).
  const double vmax = p.max_target_rate_radps, amax = p.max_target_accel_radps2;
  const double gap = command - s.target_angle_rad;
  const double want =
      std::copysign(std::min({vmax, std::sqrt(2 * amax * std::fabs(gap)), std::fabs(gap) / (3 * dt)}), gap);
  s.target_rate_radps += std::clamp(want - s.target_rate_radps, -amax * dt, amax * dt);
  s.target_angle_rad += s.target_rate_radps * dt;

  // PI on the column angle, with the voltage that moves the column at the
  // target's rate against its damping as feed-forward, and a filtered D.
  const double error = s.target_angle_rad - angle;
  const double alpha = dt / (p.pid.derivative_filter_s + dt);
  s.derivative_radps += alpha * ((error - s.last_error_rad) / dt - s.derivative_radps);
  s.last_error_rad = error;
  const double ff = ColumnDamping(e) / VoltageGain(e) * s.target_rate_radps + p.pid.kd * s.derivative_radps;
  const double limit = std::min(p.max_voltage_v, e.supply_voltage_v);
  return UpdateClampedPi({p.pid.kp, p.pid.ki}, error, dt, -limit, limit, s.angle_integral_rad_s, ff);
}

}  // namespace lksim
