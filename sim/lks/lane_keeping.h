#pragma once
// The lane keeping controller (paper section 3: preview driver + PID to PWM
// voltage), designed for the whole speed range. docs/model.md, "Lane keeping
// across the envelope", derives every number; in short:
//
// 1. Target curvature: Guo's single-point preview (preview.h) gives
//    kappa = 2 [f(t+T) - y - T y'] / d^2, the road's curvature plus a PD on
//    the lateral error. The correction beyond the road's curvature is limited
//    to max_lateral_accel_mps2 / v^2.
// 2. Preview time: T(v) = max(preview_time_s, the smallest T that leaves the
//    lateral loop 45 deg of phase margin against the vehicle's and the
//    actuator's lags at speed v).
// 3. Steering: the single-track model's steady state with understeer,
//    theta = i (L + K_us v^2) kappa (not Guo's neutral-steer i L kappa), and
//    never more than 97 % of the steering lock.
// 4. Target shaping: the column's target moves toward that angle within rate
//    and acceleration caps set by what the motor can do.
// 5. Angle loop: PI on the lower column angle (the motor's position sensor,
//    collocated with the motor) to PWM voltage, with a rate feed-forward;
//    gains from the column's own model (DeriveAngleLoopGains).
#include "eps/eps_params.h"
#include "lks/lks_params.h"
#include "road/road.h"
#include "vehicle/vehicle_params.h"
#include "vehicle/vehicle_state.h"

namespace lksim {

// The linear single-track model of the vehicle at its static axle loads.
struct LateralModel {
  double front_cornering_stiffness_nprad = 0;  // Cf, both front tyres
  double rear_cornering_stiffness_nprad = 0;   // Cr
  double understeer_gradient_rad_s2pm = 0;     // K_us = (m / L) (b / Cf - a / Cr): delta = (L + K_us v^2) kappa
};
LateralModel LateralModelOf(const VehicleParams& v);

// Column angle (steering-wheel units, theta_d) that holds curvature kappa in
// the steady state at speed v.
double SteeringForCurvature(const VehicleParams& v, const LateralModel& m, double speed_mps, double curvature_1pm);

// Equivalent lag of the lateral acceleration behind the road-wheel angle at
// low frequency, s (the single-track model's a1 - b1; negative is a lead).
double VehicleLateralLag(const VehicleParams& v, const LateralModel& m, double speed_mps);

// Gains of the column-angle loop for a crossover of `bandwidth_radps`.
PidGains DeriveAngleLoopGains(const EpsParams& e, double bandwidth_radps = 15.0);

// The lag of the lateral acceleration behind the lane keeping command at
// speed v: the angle loop's 1 / w_c plus the vehicle's lateral lag, s.
double LateralLoopLag(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed_mps);

// The preview time used at speed v (item 2 above), s.
double PreviewTime(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed_mps);

struct LaneKeepingState {
  double kill_side = 0;              // +1 / -1: in the departure kill on the left / right
  double kill_trim_mps2 = 0;         // the kill's correction for what the steady-state model misses
  double lateral_error_integral_mps = 0;  // the lateral loop's integral of -(2/T^2) e, m/s
  double target_angle_rad = 0;      // the shaped target of theta_d
  double target_rate_radps = 0;
  double angle_integral_rad_s = 0;  // the angle PI's integral
  double last_error_rad = 0;
  double derivative_radps = 0;      // filtered d(error)/dt, for kd
  double release_left_s = 0;        // > 0 while lane keeping lets go (the voltage ramps down)
  double release_from_v = 0;        // the voltage the ramp started from
};

// What the lateral loop sees of the car on the road, and its own speed-
// scheduled numbers, worked out once per controller tick (MakeLaneView).
struct LaneView {
  LateralModel model;
  double preview_time_s = 0;        // PreviewTime at this speed
  double loop_lag_s = 0;            // LateralLoopLag at this speed
  double speed_mps = 0;
  double lateral_offset_m = 0;      // CG from the lane centre, left +
  double lateral_speed_mps = 0;     // across the lane, left +
  double road_curvature_1pm = 0;
  double lateral_accel_mps2 = 0;    // the accelerometer's (body y, left +)
  double left_margin_m = 0;         // the left wheels' outer edges inside the left boundary (< 0: past it)
  double right_margin_m = 0;
  double tlc_s = 0;
};

// The view's model and schedule for `speed_mps` (the rest is the caller's).
LaneView MakeLaneView(const LksParams& p, const VehicleParams& v, const EpsParams& e, double speed_mps);

// The fastest the car comes back toward the centre, m/s: the speed from
// which half the lateral-acceleration limit stops it within the lane's room
// beside the car, sqrt(a_max * room).
double ReturnSpeedCap(const LksParams& p, const VehicleParams& v, const Road& road, double station_m);

// The departure "kill": entered while the car moves out across a boundary,
// or so fast toward one that stopping short of it needs more than half the
// lateral-acceleration limit; held until its motion toward that side has
// stopped (no chatter at the entry condition's edge).
void UpdateDepartureKill(const LksParams& p, const LaneView& view, double dt_s, LaneKeepingState& lk);

// Items 1 and 3: the column angle lane keeping asks for now, rad. In the kill
// the correction is the whole max_lateral_accel_mps2 back toward the lane;
// otherwise the preview's PD plus the integral action, its return speed capped.
double LaneKeepingCommand(const LksParams& p, const VehicleParams& v, const Road& road, const VehicleState& s,
                          double station_m, const LaneView& view, const LaneKeepingState& lk);

// Advances the lateral integral action by one tick (in lane_keep only).
void IntegrateLateralError(const LksParams& p, const LaneView& view, double dt_s, LaneKeepingState& lk);

// Starts lane keeping from the present column angle and rate, continuing the
// present voltage (bumpless).
void BeginLaneKeeping(const LksParams& p, const EpsParams& e, LaneKeepingState& s, double column_angle_rad,
                      double column_rate_radps, double voltage_v);

// One controller tick: shapes the target toward `command_rad` and returns the
// motor voltage, |U| <= min(max_voltage_v, supply).
double LaneKeepingVoltage(const LksParams& p, const EpsParams& e, LaneKeepingState& s, double command_rad,
                          double column_angle_rad, double dt_s);

}  // namespace lksim
