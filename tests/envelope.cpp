#include "envelope.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "io/scenario_loader.h"
#include "lks/lane_keeping.h"
#include "run/runner.h"
#include "sensing.h"
#include "steering_authority.h"

namespace lksim::test {
namespace {

constexpr double kPushStartAfterArcS = 4.0;  // the push starts once lane keeping holds the arc
constexpr double kSettleS = 40.0;            // time after the push for recovery and settling
constexpr double kTightestRadiusM = 30.0;
// The criterion's numbers (docs/model.md, "Lane keeping across the envelope").
constexpr double kKillAccelMps2 = 3.0;       // lane keeping's lateral-acceleration limit (UN R79)
constexpr double kIsoJerkMps3 = 5.0;         // and its jerk (ISO 11270)
constexpr double kNcapMarginM = 0.3;         // Euro NCAP's LKA pass line, DTLE >= -0.3 m
// The ideal system's reaction after the driver's hold: a camera frame, the
// controller and the EPS's torque rise, fixed (not the controller's own
// filters); then it acts at once.
constexpr double kIdealLatencyS = 0.3;
// The share of the tyres' friction an emergency may use (docs/model.md,
// "Authority that grows with the danger").
constexpr double kFrictionShare = 0.8;
// The share of the motor's torque at its current limit it may hold the
// wheels with (the controller's SteeringReach keeps the same margin).
constexpr double kAuthorityShare = 0.85;
// The emergency bounds of the smoothness tests (test_smoothness.cpp) bind
// the ideal too: the torsion bar's deviation is the wheel's inertia times
// the ideal's steering-wheel acceleration, and the lateral jerk.
constexpr double kEmergencyBarNm = 1.0;
constexpr double kEmergencyJerkMps3 = 10.0;
constexpr double kGravityMps2 = 9.80665;
// Settled: over the last kSettledWindowS of the run every wheel is inside
// the lane and the car moves across it at most this fast (the top of Euro
// NCAP's LKA grid: anything faster is a departure under way), and after the
// release lane keeping starts at most kMaxActivations times (no ping-pong).
// Not "centred": a lane keeping assistant acts on TLC, and a car drifting
// slowly in its lane may need an intervention only later.
constexpr double kSettledWindowS = 5.0;
constexpr double kSettledLateralSpeedMps = 0.5;
constexpr int kMaxActivations = 3;

struct Geometry {
  double straight_m, clothoid_m, arc_m, push_start_s, duration_s;
};

Geometry GeometryOf(const EnvelopeCase& c) {
  const double v = c.speed_kmh / 3.6;
  Geometry g;
  g.straight_m = std::max(20.0, 2 * v);
  // A transition curve whose lateral jerk is 1 m/s^3, as road design uses.
  g.clothoid_m = c.curve_accel_mps2 == 0 ? 0 : std::max(10.0, v * std::fabs(c.curve_accel_mps2));
  const double to_push = (g.straight_m + g.clothoid_m) / v + kPushStartAfterArcS;
  g.push_start_s = to_push;
  g.duration_s = to_push + c.push_s + 0.2 + kSettleS;
  g.arc_m = v * g.duration_s + 100;
  return g;
}

}  // namespace

double IdealStopDistance(double v_mps, double a_mps2, double jerk_mps3, double max_accel_mps2) {
  // Time-optimal with the jerk bounded: the acceleration heads for
  // -min(A, sqrt(2 J v)), from which ramping to 0 at J ends exactly at v = 0.
  constexpr double kDtS = 1e-4;
  double v = v_mps, a = a_mps2, d = 0;
  for (int k = 0; k < 10000000 && v > 0; ++k) {
    const double want = -std::min(max_accel_mps2, std::sqrt(2 * jerk_mps3 * v));
    a += std::clamp(want - a, -jerk_mps3 * kDtS, jerk_mps3 * kDtS);
    d += v * kDtS + 0.5 * a * kDtS * kDtS;
    v += a * kDtS;
  }
  return d;
}

std::string EnvelopeCase::Describe() const {
  std::ostringstream ss;
  ss.precision(9);  // enough to run the case again (LKSIM_ENVELOPE_CASE)
  ss << speed_kmh << " km/h, curve " << curve_accel_mps2 << " m/s^2, mu " << friction << ", push " << push_nm
     << " N m for " << push_s << " s";
  return ss.str();
}

std::vector<std::string> EnvelopeCase::Sets() const {
  const Geometry g = GeometryOf(*this);
  const double v = speed_kmh / 3.6;
  std::ostringstream road;
  road << "road.segments=[{\"type\":\"straight\",\"length_m\":" << g.straight_m << "}";
  if (curve_accel_mps2 != 0) {
    // Roads turn no tighter than 30 m (a town street's minimum radius): at
    // low speed that caps the curve's lateral acceleration (0.26 m/s^2 at
    // 10 km/h, 3 m/s^2 from 34 km/h up).
    const double radius = std::copysign(std::max(kTightestRadiusM, v * v / std::fabs(curve_accel_mps2)), curve_accel_mps2);
    road << ",{\"type\":\"clothoid\",\"length_m\":" << g.clothoid_m
         << ",\"start_radius_m\":\"inf\",\"end_radius_m\":" << radius << "}"
         << ",{\"type\":\"arc\",\"length_m\":" << g.arc_m << ",\"radius_m\":" << radius << "}";
  } else {
    road << ",{\"type\":\"straight\",\"length_m\":" << g.arc_m << "}";
  }
  road << "]";
  const double t0 = g.push_start_s;
  std::ostringstream torque;
  torque << "driver.torque_nm=[[0,0],[" << t0 << ",0],[" << t0 + 0.1 << "," << push_nm << "],[" << t0 + 0.1 + push_s
         << "," << push_nm << "],[" << t0 + 0.2 + push_s << ",0]]";
  std::vector<std::string> all = {"duration_s=" + std::to_string(g.duration_s),
                                  "vehicle.speed_kmh=" + std::to_string(speed_kmh),
                                  "road.friction=" + std::to_string(friction), road.str(), torque.str()};
  all.insert(all.end(), sets.begin(), sets.end());
  // LKSIM_ENVELOPE_SETS="path=value;path=value" adds to every case (for
  // trying a parameter across the envelope without a rebuild).
  if (const char* extra = std::getenv("LKSIM_ENVELOPE_SETS")) {
    std::istringstream list(extra);
    for (std::string item; std::getline(list, item, ';');)
      if (!item.empty()) all.push_back(item);
  }
  return all;
}

double FairAllowance(const Scenario& sc, double release_s, double side) {
  // The run itself up to the release (lane keeping holds the arc, the
  // driver pushes), then the free car (lane keeping off) until the moment
  // the ideal system acts.
  Runner runner(sc);
  runner.StepUntil(release_s);
  Params free = runner.params();
  free.lks.enabled = false;
  runner.RestoreParams(free);
  const Params& p = runner.params();
  const double act_s = release_s + p.lks.hands_off_hold_s + kIdealLatencyS;
  auto past_line = [&](const RoadView& v) {
    return side > 0 ? std::max(v.edge_offset_m[kFL], v.edge_offset_m[kRL]) - v.bounds.left_m
                    : v.bounds.right_m - std::min(v.edge_offset_m[kFR], v.edge_offset_m[kRR]);
  };
  RoadView view = SenseRoad(p.road, p.vehicle, runner.state().vehicle, runner.state().station_m);
  double worst_past_m = past_line(view);
  while (runner.state().time_s < act_s - 1e-9) {
    runner.Step();
    view = SenseRoad(p.road, p.vehicle, runner.state().vehicle, runner.state().station_m);
    worst_past_m = std::max(worst_past_m, past_line(view));
  }
  // Then an ideal system holds the road's curvature and adds the most it
  // may against the outward speed: R79's 3 m/s^2, within the friction the
  // curve leaves (the car's lateral acceleration at most kFrictionShare of
  // mu g in all) and within what the EPS's motor can hold
  // (HoldableLateralAccel: steady cornering whose column torque, the tyres'
  // moment and the centring spring, is within kAuthorityShare of the
  // motor's torque at its current limit). It turns the steering wheel there
  // as fast as the wheel's inertia on its torsion bar allows without
  // ringing it (kEmergencyBarNm over the wheel's inertia) and the lateral
  // jerk within kEmergencyJerkMps3 (the smoothness tests' emergency bounds,
  // which the real system is held to), on a time-optimal move from where
  // the free wheel is; the car's lateral acceleration follows the wheel at
  // once through the steady-state gain (no yaw lag: the ideal's).
  const VehicleState& car = runner.state().vehicle;
  const double speed = std::hypot(car.vx_mps, car.vy_mps);
  const double curve_mps2 = speed * speed * view.cg.curvature_1pm;  // left +
  const double inward_curve = -side * curve_mps2;                    // the curve's own part on the stopping side
  const double reach_mps2 = HoldableLateralAccel(p.vehicle, p.eps, speed, p.friction, kAuthorityShare);
  const double stop_mps2 = std::min({kKillAccelMps2, kFrictionShare * p.friction * kGravityMps2 - inward_curve,
                                     reach_mps2 - inward_curve});
  const double vv = std::max(speed, 1.0);
  const double per_accel = SteeringForCurvature(p.vehicle, LateralModelOf(p.vehicle), speed, 1.0) / (vv * vv);
  const double wheel_accel = kEmergencyBarNm / p.eps.steering_wheel_inertia_kgm2;
  // Outward +: the car's lateral acceleration relative to the road now, and
  // the steering the ideal winds toward (stop_mps2 inward of the road's).
  double out_mps = side * view.lateral_speed_mps;
  double out_accel = side * (car.ay_lt_mps2 - curve_mps2);
  const double goal_accel = -std::max(stop_mps2, 0.1);
  double angle = 0, rate = side * runner.state().eps.lower_column_rate_radps;  // the move, from where the wheel is
  const double gap0 = (goal_accel - out_accel) * per_accel;
  double stop_m = 0;
  constexpr double kStepS = 1e-3;
  for (int k = 0; k < 100000 && out_mps > 0; ++k) {
    const double gap = gap0 - angle;
    const double want = std::copysign(std::sqrt(2 * wheel_accel * std::fabs(gap)), gap);
    rate += std::clamp(want - rate, -wheel_accel * kStepS, wheel_accel * kStepS);
    rate = std::clamp(rate, -kEmergencyJerkMps3 * per_accel, kEmergencyJerkMps3 * per_accel);
    angle += rate * kStepS;
    const double a = out_accel + angle / per_accel;
    stop_m += out_mps * kStepS + 0.5 * a * kStepS * kStepS;
    out_mps += a * kStepS;
  }
  return std::max({0.0, worst_past_m, past_line(view) + stop_m}) + kNcapMarginM;
}

EnvelopeResult RunEnvelopeCase(const EnvelopeCase& c) {
  EnvelopeResult r;
  const Scenario sc = LoadScenario("paper_case1_straight", c.Sets());
  const Params& p = sc.params;
  std::vector<Telemetry> rows;
  try {
    RunScenario(sc, [&](const Telemetry& t) { rows.push_back(t); });
  } catch (const NumericalError& e) {
    r.finite = false;
    r.why = e.what();
    return r;
  }
  // LKSIM_ENVELOPE_TRACE=FILE writes the run's main signals there (for a
  // look at one case: LKSIM_ENVELOPE_CASES=1 or LKSIM_ENVELOPE_CASE).
  if (const char* trace = std::getenv("LKSIM_ENVELOPE_TRACE")) {
    if (FILE* f = std::fopen(trace, "w")) {
      std::fprintf(f, "time_s,mode,steering_wheel_angle_rad,target_angle_rad,min_edge_margin_m,lateral_offset_m,"
                      "lateral_accel_mps2,torsion_bar_torque_nm,motor_current_a\n");
      for (const Telemetry& t : rows)
        std::fprintf(f, "%.3f,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", t.time_s, static_cast<int>(t.mode),
                     t.eps.steering_wheel_angle_rad, t.target_steering_wheel_angle_rad, t.min_edge_margin_m,
                     t.lateral_offset_m, t.forces.ay_mps2, t.torsion_bar_torque_nm, t.eps.motor_current_a);
      std::fclose(f);
    }
  }
  // The release: the last sample with the driver's torque on.
  size_t release = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].driver_torque_nm != 0) release = i;
  const Telemetry& at = rows[release];
  // From 0.2 s after the driver let go: the torsion bar's 0.2 s mean no
  // longer holds the driver's torque, nor the wheel its spring-back.
  r.smoothness = SmoothnessOf(p, rows, at.time_s + 0.2);
  double last_torque_s = -1e9;
  for (const Telemetry& t : rows) {
    if (t.driver_torque_nm != 0) last_torque_s = t.time_s;
    // Two controller periods of slack: the detector ticks at 100 Hz.
    if (t.driver_operating && t.time_s > last_torque_s + p.lks.hands_off_hold_s + 0.025) r.false_hands_on = true;
  }

  // The side the car went out on after the release, and how far.
  size_t peak = release;
  double worst = 1e300;
  for (size_t i = release; i < rows.size(); ++i)
    if (rows[i].min_edge_margin_m < worst) worst = rows[i].min_edge_margin_m, peak = i;
  r.excursion_m = -worst;
  const double side = rows[peak].lateral_offset_m > 0 ? 1.0 : -1.0;  // +1: out on the left

  // What physics allows: at the release the car is at margin m_r from that
  // side's boundary, moving towards it at v_r. It keeps going for the hold
  // time plus the lane keeping loop's latency (the angle loop's 1 / w_c, the
  // vehicle's lateral lag and the correction's jerk filter), accelerating out
  // at a_out: the larger of what it did at the release (the free wheel is
  // still on its way back from where the driver left it) and, on a curve
  // whose outside is that side, v^2 / R (a car going straight). Then an
  // ideal system within the limits a lane keeping system must keep (ISO
  // 11270's 5 m/s^3 of jerk, R79's 3 m/s^2) stops it; plus NCAP's 0.3 m. At
  // walking pace the jerk is less: the steering wheel's angular acceleration
  // kept within 12 rad/s^2 (0.53 N m on its inertia: no ringing) through a
  // jerk filter of at most 0.5 s allows a step of the jerk of e A tau / (2 G),
  // G the column angle per lateral acceleration, shared between a rise at 15
  // and a fall at 5 m/s^3 (docs/model.md, "Smooth intervention").
  const RoadView view = SenseRoad(p.road, p.vehicle, at.vehicle, at.station_m);
  const double margin = side > 0 ? view.bounds.left_m - std::max(view.edge_offset_m[kFL], view.edge_offset_m[kRL])
                                 : std::min(view.edge_offset_m[kFR], view.edge_offset_m[kRR]) - view.bounds.right_m;
  const double v_r = std::max(0.0, side * view.lateral_speed_mps);
  const double speed = std::hypot(at.vehicle.vx_mps, at.vehicle.vy_mps);
  const double curve_out = side * view.cg.curvature_1pm < 0 ? speed * speed * std::fabs(view.cg.curvature_1pm) : 0.0;
  const LateralModel model = LateralModelOf(p.vehicle);
  const double vv = std::max(speed, 1.0);
  const double per_accel = SteeringForCurvature(p.vehicle, model, speed, 1.0) / (vv * vv);
  constexpr double kWheelAccel = 12.0, kJerkStep = 15.0 + kIsoJerkMps3;
  const double jerk_filter = std::clamp(2 * per_accel * kJerkStep / (std::exp(1.0) * kWheelAccel), 0.1, 0.5);
  const double step = std::exp(1.0) * kWheelAccel * jerk_filter / (2 * per_accel);
  const double jerk = kIsoJerkMps3 * std::min(1.0, step / kJerkStep);
  const double latency = 1.0 / 15.0 + std::max(0.0, VehicleLateralLag(p.vehicle, model, speed)) + jerk_filter;
  const double tau = p.lks.hands_off_hold_s + latency;
  // The free car's outward acceleration until lane keeping can have acted:
  // the most it reached within the latency after the release.
  double release_out = -1e300;
  for (size_t i = release; i < rows.size() && rows[i].time_s <= at.time_s + tau; ++i) {
    const RoadView vi = SenseRoad(p.road, p.vehicle, rows[i].vehicle, rows[i].station_m);
    const double si = std::hypot(rows[i].vehicle.vx_mps, rows[i].vehicle.vy_mps);
    release_out = std::max(release_out, side * (rows[i].forces.ay_mps2 - si * si * vi.cg.curvature_1pm));
  }
  const double a_out = std::max(curve_out, release_out);
  const double v_kill = v_r + a_out * tau;
  r.allowed_m = std::max(0.0, -margin + v_r * tau + 0.5 * a_out * tau * tau) +
                IdealStopDistance(v_kill, a_out, jerk, kKillAccelMps2) + kNcapMarginM;

  // The fair bound (FairAllowance): what an ideal system achieves, whatever
  // the controller's own latency.
  r.fair_allowed_m = FairAllowance(sc, at.time_s, side);

  // Back in the lane after the peak, and in it to the end.
  size_t back = rows.size();
  for (size_t i = peak; i < rows.size(); ++i)
    if (rows[i].min_edge_margin_m >= 0) {
      back = i;
      break;
    }
  r.back_in_lane = back < rows.size();
  for (size_t i = back; i < rows.size(); ++i)
    if (rows[i].min_edge_margin_m < 0) r.back_in_lane = false;
  bool settled = true;
  int activations = 0;
  for (size_t i = release + 1; i < rows.size(); ++i)
    if (rows[i].mode == Mode::kLaneKeep && rows[i - 1].mode != Mode::kLaneKeep) ++activations;
  if (activations > kMaxActivations) settled = false;
  for (const Telemetry& t : rows) {
    if (t.time_s < rows.back().time_s - kSettledWindowS) continue;
    const RoadView v = SenseRoad(p.road, p.vehicle, t.vehicle, t.station_m);
    if (t.min_edge_margin_m < 0 || std::fabs(v.lateral_speed_mps) > kSettledLateralSpeedMps) settled = false;
    r.final_offset_m = t.lateral_offset_m;
    r.final_lateral_speed_mps = v.lateral_speed_mps;
  }

  std::ostringstream why;
  if (r.false_hands_on) why << "false hands-on detection; ";
  if (r.excursion_m > r.allowed_m)
    why << "excursion " << r.excursion_m << " m past the line, physics allows " << r.allowed_m << " m; ";
  if (!r.back_in_lane) why << "not back in the lane to stay; ";
  if (!settled)
    why << "not settled: " << activations << " activations; in the last " << kSettledWindowS << " s ends at offset "
        << r.final_offset_m << " m, lateral speed " << r.final_lateral_speed_mps << " m/s; ";
  r.why = why.str();
  r.pass = r.why.empty();
  std::ostringstream fair;
  if (r.false_hands_on) fair << "false hands-on detection; ";
  if (r.excursion_m > r.fair_allowed_m)
    fair << "excursion " << r.excursion_m << " m past the line, an ideal system " << r.fair_allowed_m << " m; ";
  if (!r.back_in_lane) fair << "not back in the lane to stay; ";
  if (!settled) fair << "not settled; ";
  r.fair_why = fair.str();
  r.fair_pass = r.fair_why.empty();
  return r;
}

}  // namespace lksim::test
