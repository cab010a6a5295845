#pragma once
// Constant parameters of the column-type EPS (paper eqs. 4-6) and of its
// conventional power assist. Angles are at the steering column: the
// steering-wheel angle theta_s and the lower column angle theta_d = i * delta.
// Positive angles and torques steer left.

#include <string>

namespace lksim {

struct AssistParams {
  double deadband_nm = 0;          // |torsion-bar torque| below this: no assist
  double gain_standstill = 0;      // assist N m per N m of torsion-bar torque beyond the dead band, at 0 km/h
  double gain_halving_speed_kmh = 0;  // the gain halves at this speed: g(v) = g0 / (1 + v / v_half)
  double max_assist_nm = 0;        // saturation of the assist torque at the column
};

struct EpsParams {
  std::string name, source;
  double steering_wheel_inertia_kgm2 = 0;    // Js: steering wheel + upper column
  double steering_wheel_damping_nms = 0;     // Bs
  double torsion_bar_stiffness_nmprad = 0;   // K
  double lower_column_inertia_kgm2 = 0;      // Jd: lower column, rack and wheels, at the column
  double lower_column_damping_nms = 0;       // Bd
  double worm_gear_ratio = 0;                // Gm = theta_m / theta_d
  double motor_inertia_kgm2 = 0;             // Jm
  double motor_damping_nms = 0;              // Bm
  double motor_inductance_h = 0;             // L
  double motor_resistance_ohm = 0;           // R
  double motor_torque_constant_nmpa = 0;     // Ka: Tm = Ka I
  double motor_back_emf_vspradps = 0;        // KE: back EMF = KE * d(theta_m)/dt
  double supply_voltage_v = 0;               // |U| <= supply
  double current_limit_a = 0;                // |I| <= limit
  double mechanical_trail_m = 0;             // caster trail: Fy's lever about the kingpin
  double centering_stiffness_nmprad = 0;     // kingpin-geometry self-centring at the column, Tc = -k theta_d
  double current_loop_ki_vpas = 0;           // integral gain of the current controller
  AssistParams assist;

  // Inertia and damping of the lower column with the motor reflected through Gm.
  double lower_inertia_total() const {
    return lower_column_inertia_kgm2 + worm_gear_ratio * worm_gear_ratio * motor_inertia_kgm2;
  }
  double lower_damping_total() const {
    return lower_column_damping_nms + worm_gear_ratio * worm_gear_ratio * motor_damping_nms;
  }
};

}  // namespace lksim
