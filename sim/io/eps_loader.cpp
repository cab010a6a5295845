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
  // Every range is what a column EPS can physically have (model-notes
  // section 4 spans far less): inside them the plant stays finite.
  e.steering_wheel_inertia_kgm2 = r.Number("steering_wheel_inertia_kgm2", Range::Closed(1e-4, 10));
  e.steering_wheel_damping_nms = r.Number("steering_wheel_damping_nms", Range::Closed(0, 100));
  e.torsion_bar_stiffness_nmprad = r.Number("torsion_bar_stiffness_nmprad", Range::Closed(10, 1e4));
  e.lower_column_inertia_kgm2 = r.Number("lower_column_inertia_kgm2", Range::Closed(1e-3, 10));
  e.lower_column_damping_nms = r.Number("lower_column_damping_nms", Range::Closed(0, 100));
  e.worm_gear_ratio = r.Number("worm_gear_ratio", Range::Closed(1, 100));
  e.motor_inertia_kgm2 = r.Number("motor_inertia_kgm2", Range::Closed(0, 1e-2));
  e.motor_damping_nms = r.Number("motor_damping_nms", Range::Closed(0, 1));
  e.motor_inductance_h = r.Number("motor_inductance_h", Range::Closed(1e-6, 1e-2));
  e.motor_resistance_ohm = r.Number("motor_resistance_ohm", Range::Closed(1e-3, 10));
  e.motor_torque_constant_nmpa = r.Number("motor_torque_constant_nmpa", Range::Closed(1e-3, 1));
  e.motor_back_emf_vspradps = r.Number("motor_back_emf_vspradps", Range::Closed(0, 1));
  e.supply_voltage_v = r.Number("supply_voltage_v", Range{0, 100, true, false});
  e.current_limit_a = r.Number("current_limit_a", Range{0, 500, true, false});
  e.mechanical_trail_m = r.Number("mechanical_trail_m", Range::Closed(-0.2, 0.2));
  e.centering_stiffness_nmprad = r.Number("centering_stiffness_nmprad", Range::Closed(0, 1000));
  e.current_loop_ki_vpas = r.Number("current_loop_ki_vpas", Range::Closed(0, 1e4));
  const JsonReader a = r.Object("assist");
  e.assist.deadband_nm = a.Number("deadband_nm", Range::Closed(0, 10));
  e.assist.gain_standstill = a.Number("gain_standstill", Range::Closed(0, 100));
  e.assist.gain_halving_speed_kmh = a.Number("gain_halving_speed_kmh", Range{0, 500, true, false});
  e.assist.max_assist_nm = a.Number("max_assist_nm", Range::Closed(0, 200));
  a.Finish();
  r.Finish();
  return e;
}

}  // namespace lksim
