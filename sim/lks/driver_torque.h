#pragma once
// The driver's torque on the steering wheel, estimated from the EPS's own
// sensors so that the column's motion is not read as a driver. The steering
// wheel obeys Js theta_s'' = Th - T_tb - Bs theta_s' (eps_model.h); averaged
// over the last controller period T this is exactly
//   mean(Th) = Js (w_k - w_k-1) / T + Bs (theta_k - theta_k-1) / T + mean(T_tb),
// and only mean(T_tb) needs an approximation: the trapezoid (T_tb,k +
// T_tb,k-1) / 2. For the hands-off wheel ringing on the torsion bar (57
// rad/s) at 100 Hz its error is (w T)^2 / 12 = 2.7 % of the ringing, where the
// torsion-bar torque alone would be 100 % of it.
#include "eps/eps_params.h"

namespace lksim {

struct DriverTorqueEstimate {
  bool primed = false;
  double last_angle_rad = 0, last_rate_radps = 0, last_torsion_bar_nm = 0;
  double torque_nm = 0;  // the last estimate, N m, positive steers left
};

// Updates the estimate from the steering-wheel angle and rate and the
// torsion-bar torque sampled now, dt_s after the previous call.
inline double UpdateDriverTorqueEstimate(const EpsParams& p, DriverTorqueEstimate& e, double angle_rad,
                                         double rate_radps, double torsion_bar_nm, double dt_s) {
  if (!e.primed) {
    e.torque_nm = torsion_bar_nm;  // at rest, the bar carries the driver's torque
    e.primed = true;
  } else {
    e.torque_nm = p.steering_wheel_inertia_kgm2 * (rate_radps - e.last_rate_radps) / dt_s +
                  p.steering_wheel_damping_nms * (angle_rad - e.last_angle_rad) / dt_s +
                  0.5 * (torsion_bar_nm + e.last_torsion_bar_nm);
  }
  e.last_angle_rad = angle_rad;
  e.last_rate_radps = rate_radps;
  e.last_torsion_bar_nm = torsion_bar_nm;
  return e.torque_nm;
}

}  // namespace lksim
