#pragma once
// The simulation core: constant Params, a plain State, and Step().
//
// Order of one Step (dt_s, every integration step):
//   1. t = step_index * dt_s (no accumulated rounding).
//   2. Open-loop inputs: the road-wheel angle profile sampled at the step's
//      midpoint t + dt/2 (second-order accurate in dt), or Inputs.
//   3. Controllers, at controller_rate_hz (default 100 Hz; they run on the steps
//      where step_index is a multiple of dt-steps per period, and hold their
//      outputs in between): the PI speed controller's front drive torque.
//   4. Integrate the 7-DOF vehicle with transient-slip tyres over dt_s by
//      classical RK4, inputs held over the step.
//   5. Advance step_index.
// Observe() turns a state into Telemetry (forces at that instant); it is only
// called for output samples, so Step itself stays cheap.
// Step() never does I/O and never throws on numbers; callers check
// FirstNonFinite() after a step (the runner stops there with a diagnostic).

#include <cstdint>
#include <string>

#include "scenario/profile.h"
#include "vehicle/vehicle_model.h"

namespace lksim {

struct SpeedControlParams {
  double target_speed_mps = 0;   // held from t = 0
  double target_ramp_mps2 = 0;   // target rises at this rate (ISO 4138 slow ramp)
  double kp_nm_per_mps = 0;      // total front drive torque per m/s of speed error
  double ki_nm_per_m = 0;        // integral gain
  bool enabled = true;
};

struct Params {
  VehicleParams vehicle;
  double dt_s = 0.002;
  double friction = 1.0;            // road mu relative to the tyre test surface
  int control_every_steps = 5;      // integration steps per controller period
  SpeedControlParams speed;
  Profile road_wheel_angle_rad;     // open-loop steering input
};

struct State {
  std::int64_t step_index = 0;
  double time_s = 0;
  VehicleState vehicle;
  double speed_error_integral_m = 0;  // PI integrator of the speed controller
  double drive_torque_front_nm = 0;   // per front wheel, as applied in the last step
};

// Per-step external inputs (the interactive app); unset fields use Params.
struct Inputs {
  bool override_road_wheel_angle = false;
  double road_wheel_angle_rad = 0;
};

// What one step produced, for logs, plots and the renderer.
struct Telemetry {
  double time_s = 0;
  VehicleState vehicle;
  VehicleOutputs forces;
  double road_wheel_angle_rad = 0;
  double drive_torque_front_nm = 0;  // per front wheel
  double target_speed_mps = 0;
};

// A state at t = 0: straight ahead at the target speed unless initial_speed_mps >= 0.
State InitialState(const Params& p, double initial_speed_mps = -1);

void Step(const Params& p, State& s, const Inputs& in = {});

// The telemetry of a state: inputs and tyre forces evaluated at s.time_s.
Telemetry Observe(const Params& p, const State& s, const Inputs& in = {});

// Name of the first non-finite state variable, or "" when all are finite.
std::string FirstNonFinite(const State& s);

// Speed-controller gains scaled to the vehicle (time constant ~1 s).
SpeedControlParams DefaultSpeedControl(const VehicleParams& v, double target_speed_mps);

}  // namespace lksim
