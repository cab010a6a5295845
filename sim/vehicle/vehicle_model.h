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
  // Set false before the call to skip the rear tyres' Mz (reported 0): only
  // the front ones act, on the steering, so the plant's stages need no more.
  bool rear_aligning_moments = true;
  std::array<WheelOutputs, 4> wheel;
  double ax_mps2 = 0;  // body-frame acceleration of the CG: sum Fx / m
  double ay_mps2 = 0;  // sum Fy / m (lateral acceleration, left positive)
};

// The stiff part of the Jacobian d(dy/dt)/dy: each wheel's transient slips
// and spin among themselves, and the load-transfer lag. These are the states
// whose rates |vx|/sigma, Re/sigma and R dFx/dkappa / J reach hundreds to
// thousands of 1/s (high speed, a lifted wheel, a short relaxation length);
// the body's own couplings are slow and are left out (docs/model.md,
// "Integration"). Units: 1/s for slip and spin rows by their own states.
struct WheelSlipJacobian {
  double dkappa_dkappa = 0;   // d(dkappa'/dt)/dkappa' = -|Vcx| / sigma_kappa
  double dkappa_domega = 0;   // d(dkappa'/dt)/domega = Re / sigma_kappa
  double domega_dkappa = 0;   // d(domega/dt)/dkappa' = -R_loaded max(dFx/dkappa, 0) / J
  double domega_domega = 0;   // d(domega/dt)/domega: low-speed slip damping and the brake's tanh
  double dalpha_dalpha = 0;   // d(dtan(alpha')/dt)/dtan(alpha') = -|Vcx| / sigma_alpha
};
struct VehicleStiffJacobian {
  std::array<WheelSlipJacobian, 4> wheel;
};

// Time derivative of the integrated states. `out` (optional) receives forces,
// `jac` (optional) the stiff part of the Jacobian at this state.
VehicleState::Vec VehicleDerivative(const VehicleParams& p, const VehicleState& s,
                                    const VehicleInputs& u, VehicleOutputs* out = nullptr,
                                    VehicleStiffJacobian* jac = nullptr);

// Solves (I - gh J) x = v in place for the vehicle's states, J the stiff
// Jacobian above (identity rows for the states it leaves out); gh = gamma * h.
void SolveVehicleStiff(const VehicleStiffJacobian& j, double gh, VehicleState::Vec& v);

// True when one RK4 step of h is stable for every mode of the stiff blocks
// (each wheel's (kappa', omega) pair, its tan(alpha'), the load lag).
bool Rk4StableFor(const VehicleStiffJacobian& j, double h);

// A state rolling straight ahead at `speed_mps` with free-rolling wheels.
VehicleState VehicleAtSpeed(const VehicleParams& p, double speed_mps);

// One step of dt_s with inputs held: RK4 where it is stable, else the
// linearly implicit ROS34PW2 (integrator.h).
void StepVehicle(const VehicleParams& p, VehicleState& s, const VehicleInputs& u, double dt_s);

// Velocity of a wheel's centre in its own frame (x along the wheel heading,
// y to its left), m/s, the front wheels steered by delta.
void WheelCentreVelocity(const VehicleParams& p, const VehicleState& s, double road_wheel_angle_rad, int wheel,
                         double* vx_wheel_mps, double* vy_wheel_mps);

// Static vertical load of each wheel, N.
std::array<double, 4> StaticWheelLoads(const VehicleParams& p);

}  // namespace lksim
