#pragma once
// The "shaped" lateral controller (lks.controller, the default): lane keeping
// as a production system intervenes — smooth, short, and only as hard as the
// drift needs. docs/model.md, "Smooth intervention", derives every number.
//
// 1. Reference: the lateral speed the car should have across the lane. 0
//    (stop the drift: parallel to the lane) while the wheels are inside it;
//    back in at no more than return_heading_rad to the lane, slowing as Guo's
//    preview would, (r - margin) / T, after they went out (r as far inside
//    as they went out, up to return_margin_m); toward the
//    centre, -e / T within centring_speed_mps, where lane keeping must hold anyway (a curve the car
//    would leave with the wheel straight), or everywhere with
//    lks.shaped.centring (the paper's lane centring).
// 2. Urgency: the least jerk that stops the drift within room_share of the
//    room left to the boundary (a triangular acceleration profile stops v in
//    v sqrt(v / J)), between min_jerk_mps3 and max_jerk_mps3.
// 3. Shaping: the correction's lateral acceleration (relative to the road)
//    approaches the time-optimal stop a = -sgn(x) sqrt(2 J |x|) of the speed
//    error x, at that jerk, within max_lateral_accel_mps2; its jerk is then
//    smoothed by two first-order stages (jerk_filter_s in all, longer at low
//    speed: max_wheel_accel_radps2), so the steering wheel's acceleration
//    is continuous and bounded.
//    x is the speed the car will have once what is asked has arrived: the
//    lateral speed plus the loop's lag times what is still to come (a Smith
//    predictor on a first-order model of the lateral loop).
// 4. Steering: the steady-state single-track model with understeer for the
//    road's curvature where the command arrives (smoothed by the same two
//    stages), plus the correction, plus a trim that integrates what the
//    accelerometer shows the model missing.
// 5. Column: a PI on the lower column angle with rate feed-forward (the
//    preview_pid's derived gains), plus active damping of the steering
//    wheel's torsion mode: the motor adds torsion_damping_s times the
//    torsion bar's rate of twist, K (w_s - w_d), from the EPS's angle sensors.
// 6. Recovery (lks.shaped.recovery, on by default): a wheel 0.3 m past the
//    line or the road edge, or a departure the comfort limits cannot stop
//    within 0.3 m of it, hands the column to the preview law's departure
//    kill (preview_pid_controller.h) against that boundary, on an S-curve
//    within recovery_wheel_accel_radps2 and the motor's current limit,
//    until the car is back inside and the target at rest; then the shaped
//    law starts again from the column.
// It lets go once the car is parallel inside the lane (and, centring, near
// its centre) where the lane does not curve away (MayRelease).
#include <array>

#include "lks/lane_keeping.h"
#include "lks/preview_pid_controller.h"

namespace lksim {

struct ShapedState {
  static constexpr int kAccelHistory = 64;
  double side = 0;                   // +1 / -1: the boundary the car moves toward (left / right)
  bool returning = false;            // the wheels went out: coming back...
  double return_to_m = 0;            // ...to this far inside (as far as they went out, to return_margin_m)
  double shaped_accel_mps2 = 0;      // the correction before its jerk is smoothed, left +
  double smoothed_accel_mps2 = 0;    // after the jerk filter's first stage
  double accel_mps2 = 0;             // the correction asked of the car, relative to the road (second stage)
  double arriving_accel_mps2 = 0;    // what of it the car shows, on the loop's first-order model
  double arriving_total_mps2 = 0;    // the lateral acceleration the steering should show now (road's and correction's)
  double trim_mps2 = 0;              // the model's shortfall, from the accelerometer
  double road_stage_1pm = 0;         // the road's curvature ahead, after the first stage...
  double road_curvature_1pm = 0;     // ...and the second: what the steering holds
  double jerk_mps3 = 0;              // the jerk the correction was shaped with at the last tick
  double jerk_filter_s = 0.1;        // the jerk filter's time constant at the last tick
  std::array<double, kAccelHistory> history{};  // shaped_accel_mps2 over the last 0.5 s (a ring)
  int history_next = 0;              // the ring's oldest sample, overwritten next
  double history_clock_s = 0;        // time since the last sample
  double target_angle_rad = 0;       // the column's target (theta_d)...
  double target_rate_radps = 0;      // ...its rate...
  double target_accel_radps2 = 0;    // ...and, in a recovery, its angular acceleration
  double angle_integral_rad_s = 0;   // the angle PI's integral
  double departure_speed_mps = 0;    // how fast the car crossed the lane when the intervention began
  double collision_share = 0;        // how far the jerk filter has moved to the collision's (0-1)
  double hardness = 0;               // a hard emergency: 1 toward an occupied lane, toward a road edge 1 at 50 km/h to 0 at 70
  bool collision = false;            // an emergency toward an occupied lane: until the outward motion stops
  bool recovering = false;           // a recovery under way: the preview law drives (shaped_controller.cpp)
  PreviewPidState recovery;          // its state
  double recovery_side = 0;          // the boundary it brings the car back from (+1 left)
  double recovery_share = 0;
  double kill_blend = 0, kill_blend_side = 0;  // DEBUG blend         // its authority, 0 (the comfort wheel acceleration) to 1 (the recovery's)
};

// The gain of the active damping (motor torque per torsion-bar torque rate,
// s) that gives the steering wheel's torsion mode a damping ratio of
// `zeta` under the angle loop `g` at the controller period (the discrete
// closed loop's eigenvalues; hands off, tyres and end stop left out).
double DeriveTorsionDamping(const EpsParams& e, const PidGains& g, double period_s, double zeta = 0.4);

// The torsion mode's damping ratio for gain `damping_s` (the same model).
double TorsionModeDampingRatio(const EpsParams& e, const PidGains& g, double period_s, double damping_s);

// After Begin, for a car known to be in steady cornering on the road's
// curvature (a steady start): the correction Begin found is the steady-state
// model's error, so it moves into the trim and the correction starts at 0.
void TrimToSteadyState(ShapedState& s);

// The seam (lateral_controller.h).
void Begin(const LateralPlant& plant, ShapedState& s, const LateralInputs& in);
double Command(const LateralPlant& plant, const ShapedState& s, const LateralInputs& in);
double Voltage(const LateralPlant& plant, ShapedState& s, const LateralInputs& in);
double Target(const ShapedState& s);
bool MayRelease(const LateralPlant& plant, const ShapedState& s, const LateralInputs& in);
PreviewPoint Preview(const LateralPlant& plant, const ShapedState& s, const LateralInputs& in);

}  // namespace lksim
