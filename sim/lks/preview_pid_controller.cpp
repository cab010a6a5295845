#include "lks/preview_pid_controller.h"

#include <algorithm>
#include <cmath>

#include "control/pi.h"
#include "lks/coordinator.h"
#include "lks/preview.h"
#include "sensing.h"

namespace lksim {
namespace {

constexpr double kIntegralReachM = 0.5;
// Outside the lane (a recovery), the return may be faster by the speed from
// which a quarter of the limit stops the car over the distance still
// outside, v^2 = 2 (a / 4) d (ReturnSpeedCap keeps the lane's own room).
constexpr double kOutsideShare = 0.5;  // the lateral integral runs within this of the lane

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

void UpdateDepartureKill(const LksParams& p, const LaneView& view, double dt, PreviewPidState& lk) {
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
                          double station_m, const LaneView& view, const PreviewPidState& lk, double outside_m) {
  const double speed = view.speed_mps;
  const PreviewParams pp{v.steering_ratio, v.wheelbase_m(), view.preview_time_s, p.min_preview_distance_m};
  // Guo's angle is i L kappa: its curvature; the correction beyond the road's
  // own curvature, plus the integral action, limited in lateral acceleration.
  const double guo_curvature = PreviewSteeringWheelAngle(pp, road, s, station_m) / (v.steering_ratio * v.wheelbase_m());
  const double vv = std::max(speed, kMinControlSpeedMps);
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
    const double speed_cap = outside_m > 0 ? std::hypot(ReturnSpeedCap(p, v, road, station_m),
                                                         std::sqrt(kOutsideShare * p.max_lateral_accel_mps2 * outside_m))
                                           : ReturnSpeedCap(p, v, road, station_m);
    const double cap = (2 / t) * (speed_cap - inward);
    if (to_centre * correction > cap) correction = to_centre * cap;
    correction = std::clamp(correction, -limit, limit);
  }
  const double curvature = view.road_curvature_1pm + correction / (vv * vv);
  const double lock = kSteeringLockShare * v.steering_lock_rad;
  return std::clamp(SteeringForCurvature(v, view.model, speed, curvature), -lock, lock);
}

void IntegrateLateralError(const LksParams& p, const LaneView& view, double dt, PreviewPidState& lk) {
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

void BeginLaneKeeping(const LksParams& p, const EpsParams& e, PreviewPidState& s, double angle, double rate,
                      double voltage) {
  s = PreviewPidState{};
  s.target_angle_rad = angle;
  s.target_rate_radps = rate;
  // The PI's output then starts at the present voltage: ff + ki I = U.
  const double ff = ColumnDamping(e) / VoltageGain(e) * rate;
  s.angle_integral_rad_s = p.pid.ki > 0 ? (voltage - ff) / p.pid.ki : 0;
}

double LaneKeepingVoltage(const LksParams& p, const EpsParams& e, PreviewPidState& s, double command,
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

void Begin(const LateralPlant& plant, PreviewPidState& s, const LateralInputs& in) {
  BeginLaneKeeping(plant.lks, plant.eps, s, in.eps.lower_column_angle_rad, in.eps.lower_column_rate_radps,
                   in.voltage_v);
}

double Command(const LateralPlant& plant, const PreviewPidState& s, const LateralInputs& in) {
  return LaneKeepingCommand(plant.lks, plant.vehicle, plant.road, in.vehicle, in.station_m, in.lane, s);
}

double Voltage(const LateralPlant& plant, PreviewPidState& s, const LateralInputs& in) {
  UpdateDepartureKill(plant.lks, in.lane, in.dt_s, s);
  IntegrateLateralError(plant.lks, in.lane, in.dt_s, s);
  return LaneKeepingVoltage(plant.lks, plant.eps, s, Command(plant, s, in), in.eps.lower_column_angle_rad, in.dt_s);
}

double Target(const PreviewPidState& s) { return s.target_angle_rad; }

bool MayRelease(const LateralPlant& plant, const PreviewPidState& s, const LateralInputs& in) {
  ReleaseView r;
  r.lateral_offset_m = in.lane.lateral_offset_m;
  r.heading_error_rad = in.heading_error_rad;
  r.lateral_speed_mps = in.lane.lateral_speed_mps;
  r.target_angle_rad = Command(plant, s, in);
  r.tlc_wheels_straight_s = in.tlc_wheels_straight_s;
  return Settled(plant.lks, r);
}

PreviewPoint Preview(const LateralPlant&, const PreviewPidState&, const LateralInputs& in) {
  // Guo's preview point: where the car is in T on its present velocity.
  const VehicleState& v = in.vehicle;
  const double c = std::cos(v.yaw_rad), sn = std::sin(v.yaw_rad), t = in.lane.preview_time_s;
  return {v.x_m + t * (c * v.vx_mps - sn * v.vy_mps), v.y_m + t * (sn * v.vx_mps + c * v.vy_mps)};
}

}  // namespace lksim
