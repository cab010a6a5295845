#include "eps/eps_model.h"

#include <algorithm>
#include <cmath>

namespace lksim {

EpsMechDerivative EpsDerivative(const EpsParams& p, const EpsState& s, double th, double tr) {
  const double tbar = TorsionBarTorque(p, s);
  EpsMechDerivative d;
  d.d_theta_s = s.steering_wheel_rate_radps;
  d.d_omega_s = (th - tbar - p.steering_wheel_damping_nms * s.steering_wheel_rate_radps) /
                p.steering_wheel_inertia_kgm2;
  d.d_theta_d = s.lower_column_rate_radps;
  d.d_omega_d = (tbar + AssistTorque(p, s.motor_current_a) -
                 p.lower_damping_total() * s.lower_column_rate_radps - tr -
                 p.centering_stiffness_nmprad * s.lower_column_angle_rad) /
                p.lower_inertia_total();
  return d;
}

double StepCurrent(const EpsParams& p, double current, double voltage, double lower_rate, double dt) {
  const double u = std::clamp(voltage, -p.supply_voltage_v, p.supply_voltage_v);
  const double back_emf = p.motor_back_emf_vspradps * p.worm_gear_ratio * lower_rate;
  const double steady = (u - back_emf) / p.motor_resistance_ohm;
  const double decay = std::exp(-p.motor_resistance_ohm * dt / p.motor_inductance_h);
  const double next = steady + (current - steady) * decay;
  return std::clamp(next, -p.current_limit_a, p.current_limit_a);
}

}  // namespace lksim
