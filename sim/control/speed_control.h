#pragma once
// The longitudinal driver: a PI on the forward speed that sets the front
// (driven) axle's torque, split equally between the wheels as an open
// differential does, and a slip-limiting traction control that takes torque
// off a wheel that spins (or locks) beyond a target slip. Runs at the
// controller rate; the torques are held in between.

#include <array>

#include "control/pi.h"
#include "vehicle/vehicle_params.h"
#include "vehicle/vehicle_state.h"

namespace lksim {

// Traction control (docs/model.md, "Speed controller and traction control").
struct TractionControlParams {
  bool enabled = true;
  double target_slip = 0.10;           // |wheel slip| the torque is held to (below this tyre's Fx peak at 0.15)
  double reference_speed_floor_mps = 2.0;  // slip = (Re w - v) / max(|v|, this): defined from standstill
  double slip_time_constant_s = 0.1;   // a slip above the target returns to it in about this time
};

struct SpeedControlParams {
  double target_speed_mps = 0;   // held from t = 0
  double target_ramp_mps2 = 0;   // target rises at this rate (ISO 4138 slow ramp)
  double kp_nm_per_mps = 0;      // total front drive torque per m/s of speed error
  double ki_nm_per_m = 0;        // integral gain
  bool enabled = true;
  TractionControlParams traction;

  double TargetSpeed(double t_s) const { return target_speed_mps + target_ramp_mps2 * t_s; }
};

struct SpeedControlState {
  double speed_error_integral_m = 0;          // of the speed PI
  bool primed = false;                        // traction control has a previous tick
  std::array<double, 2> last_wheel_speed_radps{};  // FL, FR at the previous tick
  std::array<double, 2> drive_torque_nm{};    // applied to FL and FR, held
  std::array<double, 2> wheel_slip{};         // the slip the traction control saw
};

// Speed-controller gains scaled to the vehicle (time constant ~1 s).
SpeedControlParams DefaultSpeedControl(const VehicleParams& v, double target_speed_mps);

// One controller tick of dt_s at time t_s: updates the drive torques.
void UpdateSpeedControl(const SpeedControlParams& c, const VehicleParams& v, const VehicleState& s,
                        double road_wheel_angle_rad, double t_s, double dt_s, SpeedControlState& st);

}  // namespace lksim
