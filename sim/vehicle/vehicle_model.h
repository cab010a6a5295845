#pragma once
// The 7-DOF vehicle: longitudinal, lateral and yaw motion of the body plus the
// four wheel spins (paper eq. 1, with the corrections in docs/model.md), driven
// by Magic Formula tyres with first-order transient slip.

#include <array>

#include "vehicle/vehicle_params.h"
#include "vehicle/vehicle_state.h"

namespace lksim {

// Inputs held constant over one integration step.
struct VehicleInputs {
  double road_wheel_angle_rad = 0;           // delta, both front wheels, left positive
  std::array<double, 4> drive_torque_nm{};   // about the spin axis, forward positive
  std::array<double, 4> brake_torque_nm{};   // magnitude, >= 0, opposes spin
  double friction = 1.0;                     // road mu relative to the tyre test surface
};

struct WheelOutputs {
  double fz_n = 0;       // vertical load
  double kappa = 0;      // longitudinal slip used by the tyre
  double alpha_rad = 0;  // slip angle used by the tyre (ISO-W)
  double fx_n = 0, fy_n = 0;  // tyre forces in the wheel frame
  double mz_nm = 0;           // self-aligning moment
  double radius_eff_m = 0;    // effective rolling radius
};

struct VehicleOutputs {
  std::array<WheelOutputs, 4> wheel;
  double ax_mps2 = 0;  // body-frame acceleration of the CG: sum Fx / m
  double ay_mps2 = 0;  // sum Fy / m (lateral acceleration, left positive)
};

// Time derivative of the integrated states. `out` (optional) receives forces.
VehicleState::Vec VehicleDerivative(const VehicleParams& p, const VehicleState& s,
                                    const VehicleInputs& u, VehicleOutputs* out = nullptr);

// A state rolling straight ahead at `speed_mps` with free-rolling wheels.
VehicleState VehicleAtSpeed(const VehicleParams& p, double speed_mps);

// One classical RK4 step of dt_s with inputs held.
void StepVehicleRk4(const VehicleParams& p, VehicleState& s, const VehicleInputs& u, double dt_s);

// Static vertical load of each wheel, N.
std::array<double, 4> StaticWheelLoads(const VehicleParams& p);

}  // namespace lksim
