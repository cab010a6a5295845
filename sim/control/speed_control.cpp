#include "control/speed_control.h"

#include <cmath>

#include "tyre/magic_formula.h"
#include "vehicle/vehicle_model.h"

namespace lksim {

SpeedControlParams DefaultSpeedControl(const VehicleParams& v, double target_speed_mps) {
  SpeedControlParams c;
  c.target_speed_mps = target_speed_mps;
  // Torque for 1 m/s^2 per m/s of error, at the wheel radius: tau ~ 1 s.
  const double radius = v.tyre_front.UNLOADED_RADIUS;
  c.kp_nm_per_mps = v.mass_kg * radius * 1.0;
  c.ki_nm_per_m = v.mass_kg * radius * 0.25;
  return c;
}

double MeasuredWheelSlip(const VehicleParams& v, const TractionControlParams& tc, const VehicleState& s,
                         double delta, int wheel) {
  const MfParams& tyre = wheel < 2 ? v.tyre_front : v.tyre_rear;
  const double re = MfEffectiveRollingRadius(tyre, StaticWheelLoads(v)[wheel]);
  double vx = 0, vy = 0;
  WheelCentreVelocity(v, s, delta, wheel, &vx, &vy);
  return (re * s.wheel_speed_radps[wheel] - vx) / std::max(std::fabs(vx), tc.reference_speed_floor_mps);
}

void UpdateSpeedControl(const SpeedControlParams& c, const VehicleParams& v, const VehicleState& s, double delta,
                        double t_s, double dt_s, SpeedControlState& st) {
  const double err = c.TargetSpeed(t_s) - s.vx_mps;
  const double limit = v.max_drive_torque_nm;
  const double axle = UpdateClampedPi({c.kp_nm_per_mps, c.ki_nm_per_m}, err, dt_s, -limit, limit,
                                      st.speed_error_integral_m);
  for (int i : {kFL, kFR}) {
    const double command = axle / 2;
    st.wheel_slip[i] = MeasuredWheelSlip(v, c.traction, s, delta, i);
    if (!c.traction.enabled) {
      st.drive_torque_nm[i] = command;
      continue;
    }
    // Near the force peak the tyre's force stops growing, and the slip is an
    // integrator of the torque: d(slip)/dt = Re / (J v) * dT. A PI on the
    // slip excess with crossover w_c has kp = w_c J v / Re (and its zero at
    // w_c / 4) whatever the speed. The PI's output is the torque taken off,
    // between 0 and the whole command.
    const TractionControlParams& tc = c.traction;
    const double vref = std::max(std::fabs(s.vx_mps), tc.reference_speed_floor_mps);
    const double re = MfEffectiveRollingRadius(v.tyre_front, StaticWheelLoads(v)[i]);
    const double kp = tc.bandwidth_radps * v.wheel_inertia_front_kgm2 * vref / re;
    const PiGains gains{kp, kp * tc.bandwidth_radps / 4};
    const double excess = (command < 0 ? -st.wheel_slip[i] : st.wheel_slip[i]) - tc.target_slip;
    const double cut = UpdateClampedPi(gains, excess, dt_s, 0.0, std::fabs(command), st.slip_integral_s[i]);
    st.drive_torque_nm[i] = command - std::copysign(cut, command);
  }
}

}  // namespace lksim
