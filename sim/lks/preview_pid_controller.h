#pragma once
// The "preview_pid" lateral controller (lks.controller): the paper's section 3
// (preview driver + PID to PWM voltage) designed for the whole speed range,
// lane centring. docs/model.md, "Lane keeping across the envelope", derives
// every number; in short:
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
//    and acceleration caps set by what the motor can do
//    (lks.max_target_rate_radps, lks.max_target_accel_radps2).
// 5. Angle loop: PI on the lower column angle (the motor's position sensor,
//    collocated with the motor) to PWM voltage, with a rate feed-forward;
//    gains from the column's own model (DeriveAngleLoopGains).
// It lets go by the "settled" rule (coordinator.h).
#include "lks/lane_keeping.h"

namespace lksim {

struct PreviewPidState {
  double kill_side = 0;              // +1 / -1: in the departure kill on the left / right
  double kill_trim_mps2 = 0;         // the kill's correction for what the steady-state model misses
  double lateral_error_integral_mps = 0;  // the lateral loop's integral of -(2/T^2) e, m/s
  double target_angle_rad = 0;      // the shaped target of theta_d
  double target_rate_radps = 0;
  double angle_integral_rad_s = 0;  // the angle PI's integral
  double last_error_rad = 0;
  double derivative_radps = 0;      // filtered d(error)/dt, for kd
};

// The fastest the car comes back toward the centre, m/s: the speed from
// which half the lateral-acceleration limit stops it within the lane's room
// beside the car, sqrt(a_max * room).
double ReturnSpeedCap(const LksParams& p, const VehicleParams& v, const Road& road, double station_m);

// The departure "kill": entered while the car moves out across a boundary,
// or so fast toward one that stopping short of it needs more than half the
// lateral-acceleration limit; held until its motion toward that side has
// stopped (no chatter at the entry condition's edge).
void UpdateDepartureKill(const LksParams& p, const LaneView& view, double dt_s, PreviewPidState& lk);

// Items 1 and 3: the column angle lane keeping asks for now, rad. In the kill
// the correction is the whole max_lateral_accel_mps2 back toward the lane;
// otherwise the preview's PD plus the integral action, its return speed capped.
// outside_m: how far the car still is outside the lane (a recovery): the
// return may be faster by what that distance gives to slow down in.
double LaneKeepingCommand(const LksParams& p, const VehicleParams& v, const Road& road, const VehicleState& s,
                          double station_m, const LaneView& view, const PreviewPidState& lk, double outside_m = 0);

// Advances the lateral integral action by one tick (in lane_keep only).
void IntegrateLateralError(const LksParams& p, const LaneView& view, double dt_s, PreviewPidState& lk);

// Starts lane keeping from the present column angle and rate, continuing the
// present voltage (bumpless).
void BeginLaneKeeping(const LksParams& p, const EpsParams& e, PreviewPidState& s, double column_angle_rad,
                      double column_rate_radps, double voltage_v);

// One controller tick: shapes the target toward `command_rad` and returns the
// motor voltage, |U| <= min(max_voltage_v, supply).
double LaneKeepingVoltage(const LksParams& p, const EpsParams& e, PreviewPidState& s, double command_rad,
                          double column_angle_rad, double dt_s);

// The seam (lateral_controller.h).
void Begin(const LateralPlant& plant, PreviewPidState& s, const LateralInputs& in);
double Command(const LateralPlant& plant, const PreviewPidState& s, const LateralInputs& in);
double Voltage(const LateralPlant& plant, PreviewPidState& s, const LateralInputs& in);
double Target(const PreviewPidState& s);
bool MayRelease(const LateralPlant& plant, const PreviewPidState& s, const LateralInputs& in);
PreviewPoint Preview(const LateralPlant& plant, const PreviewPidState& s, const LateralInputs& in);

}  // namespace lksim
