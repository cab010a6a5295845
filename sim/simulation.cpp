#include "simulation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "integrator.h"
#include "lks/assist.h"
#include "lks/preview.h"
#include "lks/tlc.h"

namespace lksim {
namespace {

constexpr int kVehicleSize = VehicleState::kSize;
constexpr int kPlantSize = kVehicleSize + 4;  // + theta_s, omega_s, theta_d, omega_d
using PlantVec = Eigen::Matrix<double, kPlantSize, 1>;

double TargetSpeed(const Params& p, double t) {
  return p.speed.target_speed_mps + p.speed.target_ramp_mps2 * t;
}

double DriverTorque(const Params& p, const Inputs& in, double t) {
  if (p.steering != SteeringInput::kDriverTorque) return 0;
  return in.override_driver_torque ? in.driver_torque_nm : p.driver_torque_nm.At(t);
}

double OpenLoopAngle(const Params& p, const Inputs& in, double t) {
  return in.override_road_wheel_angle ? in.road_wheel_angle_rad : p.road_wheel_angle_rad.At(t);
}

double RoadWheelAngle(const Params& p, const State& s, const Inputs& in, double t) {
  return p.steering == SteeringInput::kDriverTorque
             ? s.eps.lower_column_angle_rad / p.vehicle.steering_ratio
             : OpenLoopAngle(p, in, t);
}

// A point fixed to the body, in the ground frame.
void BodyToGround(const VehicleState& v, double bx, double by, double* x, double* y) {
  const double c = std::cos(v.yaw_rad), s = std::sin(v.yaw_rad);
  *x = v.x_m + c * bx - s * by;
  *y = v.y_m + s * bx + c * by;
}

// The car in road coordinates: the CG, and the outer edges of the wheels.
struct RoadView {
  RoadPoint cg;
  double heading_error_rad = 0;     // body heading minus road heading
  double path_heading_error_rad = 0;  // velocity direction minus road heading
  double edge_offset_m[4] = {0, 0, 0, 0};  // FL, FR, RL, RR outer edges
};

double EdgeHalfWidth(const VehicleParams& v, bool front) {
  const MfParams& t = front ? v.tyre_front : v.tyre_rear;
  return (front ? v.track_front_m : v.track_rear_m) / 2 + t.WIDTH / 2;
}

RoadView SenseRoad(const Params& p, const VehicleState& v, double station_hint) {
  RoadView r;
  r.cg = p.road.Project(v.x_m, v.y_m, station_hint);
  r.heading_error_rad = WrapAngle(v.yaw_rad - r.cg.heading_rad);
  r.path_heading_error_rad = WrapAngle(r.heading_error_rad + std::atan2(v.vy_mps, std::max(v.vx_mps, 0.1)));
  const VehicleParams& vp = p.vehicle;
  const double bx[4] = {vp.cg_to_front_axle_m, vp.cg_to_front_axle_m, -vp.cg_to_rear_axle_m, -vp.cg_to_rear_axle_m};
  const double wf = EdgeHalfWidth(vp, true), wr = EdgeHalfWidth(vp, false);
  const double by[4] = {wf, -wf, wr, -wr};
  for (int i = 0; i < 4; ++i) {
    double x, y;
    BodyToGround(v, bx[i], by[i], &x, &y);
    r.edge_offset_m[i] = p.road.Project(x, y, std::max(0.0, r.cg.station_m + bx[i])).lateral_offset_m;
  }
  return r;
}

// Margin of the outermost wheel edge inside its lane edge (negative: departed).
double EdgeMargin(const Params& p, const RoadView& r) {
  const double half = p.road.lane_width_m() / 2;
  double m = 1e300;
  for (int i = 0; i < 4; ++i) m = std::min({m, half - r.edge_offset_m[i], half + r.edge_offset_m[i]});
  return m;
}

double Tlc(const Params& p, const VehicleState& v, const RoadView& r) {
  TlcInput in;
  in.left_edge_offset_m = r.edge_offset_m[kFL];
  in.right_edge_offset_m = r.edge_offset_m[kFR];
  in.heading_error_rad = r.path_heading_error_rad;
  in.speed_mps = std::hypot(v.vx_mps, v.vy_mps);
  in.vehicle_curvature_1pm = in.speed_mps > 0.1 ? v.yaw_rate_radps / in.speed_mps : 0;
  in.road_curvature_1pm = r.cg.curvature_1pm;
  in.edge_ahead_m = p.vehicle.cg_to_front_axle_m;
  in.edge_half_width_m = EdgeHalfWidth(p.vehicle, true);
  in.lane_half_width_m = p.road.lane_width_m() / 2;
  in.horizon_s = p.lks.tlc_horizon_s;
  return TimeToLaneCrossing(in);
}

double Preview(const Params& p, const State& s) {
  const PreviewParams pp{p.vehicle.steering_ratio, p.vehicle.wheelbase_m(), p.lks.preview_time_s,
                         p.lks.min_preview_distance_m};
  return PreviewSteeringWheelAngle(pp, p.road, s.vehicle, s.station_m);
}

void ControllerTick(const Params& p, State& s) {
  const double dt = p.control_period_s();
  // Open loop, nothing here reads the road: TLC and LDW are then evaluated
  // for the output samples only (Observe), which keeps the plant cheap; the
  // station (the projection hint) still follows the car.
  if (p.steering == SteeringInput::kRoadWheelAngle)
    s.station_m = std::max(0.0, p.road.Project(s.vehicle.x_m, s.vehicle.y_m, s.station_m).station_m);
  if (p.steering == SteeringInput::kDriverTorque) {
    const RoadView road = SenseRoad(p, s.vehicle, s.station_m);
    s.station_m = std::max(0.0, road.cg.station_m);
    s.tlc_s = Tlc(p, s.vehicle, road);
    s.ldw_warning = s.tlc_s < p.lks.tlc_threshold_s;
    const EpsParams& e = p.eps;
    UpdateDetector(s.detector, TorsionBarTorque(e, s.eps), p.lks.torque_threshold_nm,
                   p.lks.hands_off_hold_s, dt);
    const double preview = Preview(p, s);
    const Mode mode = DecideMode(p.lks, s.mode, s.detector.operating, s.tlc_s, road.cg.lateral_offset_m,
                                 road.heading_error_rad, preview);
    if (mode != s.mode) {
      s.pid = PidState{};
      // Bumpless transfer: the PID's integrator starts the voltage where the
      // previous mode left it, so the current (and the free steering wheel on
      // its lightly damped torsion bar) gets no step.
      if (mode == Mode::kLaneKeep && p.lks.pid.ki > 0) s.pid.integral = s.motor_voltage_v / p.lks.pid.ki;
      s.current_error_integral_as = 0;
      // Bumpless entry: the target starts at the present angle.
      s.target_steering_wheel_angle_rad = s.eps.steering_wheel_angle_rad;
      s.target_rate_radps = s.eps.steering_wheel_rate_radps;
    }
    s.mode = mode;
    const double motor_speed = e.worm_gear_ratio * s.eps.lower_column_rate_radps;
    double u = 0;
    // The PID follows the preview target through rate and acceleration
    // limits, so that lane keeping never jerks the free steering wheel: its
    // inertia torque Js * accel would reach the torsion bar, and the hands-on
    // detector would read it as a driver.
    if (mode == Mode::kLaneKeep) {
      const double a = p.lks.max_target_accel_radps2, vmax = p.lks.max_target_rate_radps;
      const double gap = preview - s.target_steering_wheel_angle_rad;
      // The fastest rate from which the gap can still be closed at accel a.
      const double want = std::copysign(std::min(vmax, std::sqrt(2 * a * std::fabs(gap))), gap);
      s.target_rate_radps += std::clamp(want - s.target_rate_radps, -a * dt, a * dt);
      s.target_steering_wheel_angle_rad += s.target_rate_radps * dt;
    } else {
      s.target_steering_wheel_angle_rad = preview;
      s.target_rate_radps = 0;
    }
    if (mode == Mode::kAssist) {
      // Boost curve -> target current -> PWM voltage: feedforward R I* + KE w
      // plus an integral on the current error.
      const double assist = BoostCurve(e.assist, TorsionBarTorque(e, s.eps), s.vehicle.vx_mps);
      const double target_current = std::clamp(assist / (e.worm_gear_ratio * e.motor_torque_constant_nmpa),
                                               -e.current_limit_a, e.current_limit_a);
      const double err = target_current - s.eps.motor_current_a;
      const double unclamped = e.motor_resistance_ohm * target_current +
                               e.motor_back_emf_vspradps * motor_speed +
                               e.current_loop_ki_vpas * (s.current_error_integral_as + err * dt);
      u = std::clamp(unclamped, -e.supply_voltage_v, e.supply_voltage_v);
      if (u == unclamped) s.current_error_integral_as += err * dt;
    } else if (mode == Mode::kLaneKeep) {
      const double err = s.target_steering_wheel_angle_rad - s.eps.steering_wheel_angle_rad;
      u = UpdatePid(p.lks.pid, s.pid, err, dt, std::min(p.lks.max_voltage_v, e.supply_voltage_v));
    }
    s.motor_voltage_v = u;
  }

  // PI speed control on the front (driven) wheels, with anti-windup.
  if (p.speed.enabled) {
    const double err = TargetSpeed(p, s.time_s) - s.vehicle.vx_mps;
    const double limit = p.vehicle.max_drive_torque_nm;
    const double unclamped = p.speed.kp_nm_per_mps * err + p.speed.ki_nm_per_m * s.speed_error_integral_m;
    const double drive_total = std::clamp(unclamped, -limit, limit);
    if (drive_total == unclamped || (unclamped > limit) != (err > 0)) s.speed_error_integral_m += err * dt;
    s.drive_torque_front_nm = drive_total / 2;
  }
}

VehicleInputs VehicleInputsFor(const Params& p, const State& s, double delta) {
  VehicleInputs u;
  u.friction = p.friction;
  u.road_wheel_angle_rad = delta;
  u.drive_torque_nm[kFL] = u.drive_torque_nm[kFR] = s.drive_torque_front_nm;
  return u;
}

// Column torque from the road: the front tyres' moments about the kingpins,
// Mz - trail * Fy, through the steering ratio. Positive resists positive theta_d.
double RoadTorque(const Params& p, const VehicleOutputs& f) {
  double m = 0;
  for (int i : {kFL, kFR}) m += f.wheel[i].mz_nm - p.eps.mechanical_trail_m * f.wheel[i].fy_n;
  return -m / p.vehicle.steering_ratio;
}

PlantVec PackPlant(const State& s) {
  PlantVec y;
  y.head<kVehicleSize>() = s.vehicle.Pack();
  y.tail<4>() << s.eps.steering_wheel_angle_rad, s.eps.steering_wheel_rate_radps,
      s.eps.lower_column_angle_rad, s.eps.lower_column_rate_radps;
  return y;
}

void UnpackPlant(const PlantVec& y, State& s) {
  s.vehicle.Unpack(y.head<kVehicleSize>());
  s.eps.steering_wheel_angle_rad = y[kVehicleSize];
  s.eps.steering_wheel_rate_radps = y[kVehicleSize + 1];
  s.eps.lower_column_angle_rad = y[kVehicleSize + 2];
  s.eps.lower_column_rate_radps = y[kVehicleSize + 3];
}

PlantVec CoupledDerivative(const Params& p, const State& s, double driver_torque,
                           VehicleStiffJacobian* jac = nullptr) {
  VehicleOutputs f;
  const double delta = s.eps.lower_column_angle_rad / p.vehicle.steering_ratio;
  PlantVec d;
  d.head<kVehicleSize>() = VehicleDerivative(p.vehicle, s.vehicle, VehicleInputsFor(p, s, delta), &f, jac);
  const EpsMechDerivative e =
      EpsDerivative(p.eps, s.eps, driver_torque, RoadTorque(p, f), p.vehicle.steering_lock_rad);
  d.tail<4>() << e.d_theta_s, e.d_omega_s, e.d_theta_d, e.d_omega_d;
  return d;
}

void IntegrateCoupled(const Params& p, State& s, double driver_torque) {
  const double h = p.dt_s;
  s.eps.motor_current_a = StepCurrent(p.eps, s.eps.motor_current_a, s.motor_voltage_v,
                                      s.eps.lower_column_rate_radps, h / 2);
  State tmp = s;
  VehicleStiffJacobian jac;
  const PlantVec f0 = CoupledDerivative(p, s, driver_torque, &jac);
  auto f = [&](const PlantVec& y) {
    UnpackPlant(y, tmp);
    return CoupledDerivative(p, tmp, driver_torque);
  };
  const double lock = p.vehicle.steering_lock_rad;
  if (Rk4StableFor(jac, h) && ColumnRk4StableFor(p.eps, s.eps, lock, h)) {
    UnpackPlant(Rk4Step(PackPlant(s), f0, h, f), s);
  } else {
    // The column's block of I - g h J, inverted once per step (4x4, closed form).
    const double gh = kRos34Pw2.gamma * h;
    const Eigen::Matrix4d column_w_inverse =
        (Eigen::Matrix4d::Identity() - gh * EpsJacobian(p.eps, s.eps, lock)).inverse();
    UnpackPlant(RosenbrockWStep(kRos34Pw2, PackPlant(s), f0, h, f,
                                [&](PlantVec v) {
                                  VehicleState::Vec head = v.head<kVehicleSize>();
                                  SolveVehicleStiff(jac, gh, head);
                                  v.head<kVehicleSize>() = head;
                                  v.tail<4>() = column_w_inverse * v.tail<4>();
                                  return v;
                                }),
                s);
  }
  s.eps.motor_current_a = StepCurrent(p.eps, s.eps.motor_current_a, s.motor_voltage_v,
                                      s.eps.lower_column_rate_radps, h / 2);
}

}  // namespace

SpeedControlParams DefaultSpeedControl(const VehicleParams& v, double target_speed_mps) {
  SpeedControlParams c;
  c.target_speed_mps = target_speed_mps;
  // Torque for 1 m/s^2 per m/s of error, at the wheel radius: tau ~ 1 s.
  const double radius = v.tyre_front.UNLOADED_RADIUS;
  c.kp_nm_per_mps = v.mass_kg * radius * 1.0;
  c.ki_nm_per_m = v.mass_kg * radius * 0.25;
  return c;
}

State InitialState(const Params& p, double initial_speed_mps) {
  State s;
  const double v0 = initial_speed_mps >= 0 ? initial_speed_mps : p.speed.target_speed_mps;
  s.vehicle = VehicleAtSpeed(p.vehicle, v0);
  const RoadPose start = p.road.PoseAt(0);
  s.vehicle.x_m = start.x_m;
  s.vehicle.y_m = start.y_m;
  s.vehicle.yaw_rad = start.heading_rad;
  s.tlc_s = p.lks.tlc_horizon_s;
  return s;
}

void Step(const Params& p, State& s, const Inputs& in) {
  const double t = static_cast<double>(s.step_index) * p.dt_s;
  s.time_s = t;
  if (s.step_index % p.control_every_steps == 0) ControllerTick(p, s);
  const double t_mid = t + 0.5 * p.dt_s;
  if (p.steering == SteeringInput::kDriverTorque) {
    IntegrateCoupled(p, s, DriverTorque(p, in, t_mid));
  } else {
    StepVehicle(p.vehicle, s.vehicle, VehicleInputsFor(p, s, OpenLoopAngle(p, in, t_mid)), p.dt_s);
    // The column follows the prescribed angle rigidly (no EPS dynamics).
    s.eps.lower_column_angle_rad = OpenLoopAngle(p, in, t + p.dt_s) * p.vehicle.steering_ratio;
    s.eps.steering_wheel_angle_rad = s.eps.lower_column_angle_rad;
  }
  s.step_index += 1;
  s.time_s = static_cast<double>(s.step_index) * p.dt_s;
}

Telemetry Observe(const Params& p, const State& s, const Inputs& in) {
  Telemetry tel;
  tel.time_s = s.time_s;
  tel.vehicle = s.vehicle;
  tel.eps = s.eps;
  tel.road_wheel_angle_rad = RoadWheelAngle(p, s, in, s.time_s);
  VehicleDerivative(p.vehicle, s.vehicle, VehicleInputsFor(p, s, tel.road_wheel_angle_rad), &tel.forces);
  tel.drive_torque_front_nm = s.drive_torque_front_nm;
  tel.target_speed_mps = TargetSpeed(p, s.time_s);
  tel.driver_torque_nm = DriverTorque(p, in, s.time_s);
  tel.torsion_bar_torque_nm = p.steering == SteeringInput::kDriverTorque ? TorsionBarTorque(p.eps, s.eps) : 0;
  tel.assist_torque_nm = AssistTorque(p.eps, s.eps.motor_current_a);
  tel.motor_voltage_v = s.motor_voltage_v;
  tel.target_steering_wheel_angle_rad = s.target_steering_wheel_angle_rad;
  tel.tlc_s = s.tlc_s;
  tel.mode = s.mode;
  tel.driver_operating = s.detector.operating;
  tel.ldw_warning = s.ldw_warning;
  const RoadView road = SenseRoad(p, s.vehicle, s.station_m);
  if (p.steering == SteeringInput::kRoadWheelAngle) {
    tel.tlc_s = Tlc(p, s.vehicle, road);
    tel.ldw_warning = tel.tlc_s < p.lks.tlc_threshold_s;
  }
  tel.station_m = road.cg.station_m;
  tel.lateral_offset_m = road.cg.lateral_offset_m;
  tel.heading_error_rad = road.heading_error_rad;
  tel.min_edge_margin_m = EdgeMargin(p, road);
  tel.lane_departure = tel.min_edge_margin_m < 0;
  return tel;
}

std::string FirstNonFinite(const State& s) {
  static const char* const kNames[VehicleState::kSize] = {
      "vx_mps", "vy_mps", "yaw_rate_radps", "wheel_speed_fl_radps", "wheel_speed_fr_radps",
      "wheel_speed_rl_radps", "wheel_speed_rr_radps", "x_m", "y_m", "yaw_rad",
      "kappa_fl", "kappa_fr", "kappa_rl", "kappa_rr",
      "tan_alpha_fl", "tan_alpha_fr", "tan_alpha_rl", "tan_alpha_rr",
      "load_transfer_ax_mps2", "load_transfer_ay_mps2"};
  const VehicleState::Vec v = s.vehicle.Pack();
  for (int i = 0; i < VehicleState::kSize; ++i)
    if (!std::isfinite(v[i])) return kNames[i];
  const std::pair<const char*, double> others[] = {
      {"steering_wheel_angle_rad", s.eps.steering_wheel_angle_rad},
      {"steering_wheel_rate_radps", s.eps.steering_wheel_rate_radps},
      {"lower_column_angle_rad", s.eps.lower_column_angle_rad},
      {"lower_column_rate_radps", s.eps.lower_column_rate_radps},
      {"motor_current_a", s.eps.motor_current_a},
      {"motor_voltage_v", s.motor_voltage_v},
      {"speed_error_integral_m", s.speed_error_integral_m}};
  for (const auto& [name, value] : others)
    if (!std::isfinite(value)) return name;
  return "";
}

}  // namespace lksim
