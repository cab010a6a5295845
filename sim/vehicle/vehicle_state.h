#pragma once
// Mutable state of the 7-DOF vehicle with first-order transient tyre slip.
// Wheel order everywhere: 0 front-left, 1 front-right, 2 rear-left, 3 rear-right
// (the paper's 11, 12, 21, 22).

#include <array>

#include <Eigen/Core>

namespace lksim {

constexpr int kFL = 0, kFR = 1, kRL = 2, kRR = 3;
constexpr double kLoadTransferLagS = 0.02;  // s, time constant of ax_lt, ay_lt

struct VehicleState {
  // Integrated states.
  double vx_mps = 0;          // body-frame forward velocity of the CG
  double vy_mps = 0;          // body-frame lateral velocity, left positive
  double yaw_rate_radps = 0;  // omega_z, counter-clockwise (left turn) positive
  std::array<double, 4> wheel_speed_radps{};  // spin, forward rolling positive
  double x_m = 0, y_m = 0;    // CG position in the ground frame
  double yaw_rad = 0;         // heading psi from the ground x axis, CCW positive
  std::array<double, 4> kappa_t{};      // transient longitudinal slip kappa'
  std::array<double, 4> tan_alpha_t{};  // transient tan(slip angle), ISO-W sign
  // Body accelerations seen by the load transfer: sum F / m through a
  // first-order lag (kLoadTransferLagS), which stands for the roll and pitch
  // settling and removes the algebraic loop Fz -> F -> a -> Fz.
  double ax_lt_mps2 = 0;
  double ay_lt_mps2 = 0;

  // The integrated states as one vector, laid out once here: Pack, Unpack,
  // the derivative, the stiff solve and the non-finite report all index it
  // by these names. The four-wheel entries run kFL..kRR from their first.
  enum Index : int {
    kVx = 0, kVy, kYawRate,
    kWheelSpeed,                  // + wheel
    kX = kWheelSpeed + 4, kY, kYaw,
    kKappa,                       // + wheel
    kTanAlpha = kKappa + 4,       // + wheel
    kAxLt = kTanAlpha + 4, kAyLt,
    kSize
  };
  using Vec = Eigen::Matrix<double, kSize, 1>;
  Vec Pack() const;
  void Unpack(const Vec& v);
  // The entry's name with its unit, as the non-finite report gives it ("vx_mps", "kappa_fl", ...).
  static const char* Name(int index);
};

}  // namespace lksim
