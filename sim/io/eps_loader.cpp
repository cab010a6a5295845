#include "io/eps_loader.h"

#include "io/input_error.h"
#include "io/text_source.h"

namespace lksim {

EpsParams LoadEps(const std::string& path, const Json& patch) {
  const ParameterFile f = ReadParameterFile(path, patch, "lksim_eps");
  const JsonReader r(f.doc, f.src.name, "");
  r.String("type");
  EpsParams e;
  e.name = r.String("name");
  e.source = r.String("source");
  const Range pos = Range::Positive(), nonneg = Range::NonNegative();
  e.steering_wheel_inertia_kgm2 = r.Number("steering_wheel_inertia_kgm2", pos);
  e.steering_wheel_damping_nms = r.Number("steering_wheel_damping_nms", nonneg);
  e.torsion_bar_stiffness_nmprad = r.Number("torsion_bar_stiffness_nmprad", pos);
  e.lower_column_inertia_kgm2 = r.Number("lower_column_inertia_kgm2", pos);
  e.lower_column_damping_nms = r.Number("lower_column_damping_nms", nonneg);
  e.worm_gear_ratio = r.Number("worm_gear_ratio", pos);
  e.motor_inertia_kgm2 = r.Number("motor_inertia_kgm2", nonneg);
  e.motor_damping_nms = r.Number("motor_damping_nms", nonneg);
  e.motor_inductance_h = r.Number("motor_inductance_h", pos);
  e.motor_resistance_ohm = r.Number("motor_resistance_ohm", pos);
  e.motor_torque_constant_nmpa = r.Number("motor_torque_constant_nmpa", pos);
  e.motor_back_emf_vspradps = r.Number("motor_back_emf_vspradps", nonneg);
  e.supply_voltage_v = r.Number("supply_voltage_v", pos);
  e.current_limit_a = r.Number("current_limit_a", pos);
  e.mechanical_trail_m = r.Number("mechanical_trail_m", Range::Closed(-0.2, 0.2));
  e.centering_stiffness_nmprad = r.Number("centering_stiffness_nmprad", nonneg);
  e.current_loop_ki_vpas = r.Number("current_loop_ki_vpas", nonneg);
  const JsonReader a = r.Object("assist");
  e.assist.deadband_nm = a.Number("deadband_nm", nonneg);
  e.assist.gain_standstill = a.Number("gain_standstill", nonneg);
  e.assist.gain_halving_speed_kmh = a.Number("gain_halving_speed_kmh", pos);
  e.assist.max_assist_nm = a.Number("max_assist_nm", nonneg);
  a.Finish();
  r.Finish();
  return e;
}

}  // namespace lksim
