// The EPS and lane keeping models against closed-form results (docs/model.md):
// EPS statics, the motor current step, TLC on a straight road and
// on an arc, the preview driver on a circle, the detector, road geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eps/eps_model.h"
#include "io/eps_loader.h"
#include "lks/detector.h"
#include "lks/preview.h"
#include "lks/tlc.h"
#include "road/road.h"

namespace lksim {
namespace {

EpsParams ShippedEps() { return LoadEps(LKSIM_SOURCE_DIR "/assets/eps/column_eps.json"); }

// Integrates the column alone (no vehicle) with a road torque Tr = kr * theta_d
// and the motor shorted (U = 0), by small RK4 steps.
EpsState SettleColumn(const EpsParams& p, double th, double kr, double seconds) {
  EpsState s;
  const double h = 1e-4;
  auto deriv = [&](const EpsState& x) { return EpsDerivative(p, x, th, kr * x.lower_column_angle_rad, 1e9); };
  for (int k = 0; k < static_cast<int>(seconds / h); ++k) {
    auto add = [&](const EpsState& x, const EpsMechDerivative& d, double f) {
      EpsState y = x;
      y.steering_wheel_angle_rad += f * d.d_theta_s;
      y.steering_wheel_rate_radps += f * d.d_omega_s;
      y.lower_column_angle_rad += f * d.d_theta_d;
      y.lower_column_rate_radps += f * d.d_omega_d;
      return y;
    };
    const auto k1 = deriv(s), k2 = deriv(add(s, k1, h / 2)), k3 = deriv(add(s, k2, h / 2)), k4 = deriv(add(s, k3, h));
    s.steering_wheel_angle_rad += h / 6 * (k1.d_theta_s + 2 * k2.d_theta_s + 2 * k3.d_theta_s + k4.d_theta_s);
    s.steering_wheel_rate_radps += h / 6 * (k1.d_omega_s + 2 * k2.d_omega_s + 2 * k3.d_omega_s + k4.d_omega_s);
    s.lower_column_angle_rad += h / 6 * (k1.d_theta_d + 2 * k2.d_theta_d + 2 * k3.d_theta_d + k4.d_theta_d);
    s.lower_column_rate_radps += h / 6 * (k1.d_omega_d + 2 * k2.d_omega_d + 2 * k3.d_omega_d + k4.d_omega_d);
    s.motor_current_a = StepCurrent(p, s.motor_current_a, 0.0, s.lower_column_rate_radps, h);
  }
  return s;
}

// At rest the torsion bar carries the driver's whole torque, K (ts - td) = Th,
// and the column settles where the road and centring springs balance it.
TEST(EpsModel, StaticsTorsionBarCarriesDriverTorque) {
  const EpsParams p = ShippedEps();
  for (double th : {-3.0, 0.5, 2.0}) {
    const EpsState s = SettleColumn(p, th, 10.0, 20.0);
    EXPECT_NEAR(TorsionBarTorque(p, s), th, 1e-6 * std::fabs(th));
    EXPECT_NEAR(s.lower_column_angle_rad, th / (10.0 + p.centering_stiffness_nmprad), 1e-6);
    EXPECT_NEAR(s.steering_wheel_angle_rad - s.lower_column_angle_rad, th / p.torsion_bar_stiffness_nmprad, 1e-8);
    EXPECT_NEAR(s.motor_current_a, 0, 1e-6);  // shaft at rest: no back EMF current
  }
}

// A voltage step with the shaft held: I(t) = U/R (1 - exp(-t R / L)).
TEST(EpsModel, CurrentStepHasTimeConstantLOverR) {
  const EpsParams p = ShippedEps();
  const double tau = p.motor_inductance_h / p.motor_resistance_ohm;
  const double u = 2.0, i_final = u / p.motor_resistance_ohm;
  ASSERT_LT(i_final, p.current_limit_a);
  double i = 0, t = 0;
  const double h = tau / 50;
  for (int k = 0; k < 250; ++k) {
    i = StepCurrent(p, i, u, 0.0, h);
    t += h;
    EXPECT_NEAR(i, i_final * (1 - std::exp(-t / tau)), 1e-9 * i_final);
  }
  // One time constant: 63.2 %.
  EXPECT_NEAR(StepCurrent(p, 0, u, 0, tau) / i_final, 1 - std::exp(-1.0), 1e-12);
  // Back EMF lowers the steady current: (U - KE Gm w) / R.
  const double w = 2.0;
  EXPECT_NEAR(StepCurrent(p, 0, u, w, 100 * tau),
              (u - p.motor_back_emf_vspradps * p.worm_gear_ratio * w) / p.motor_resistance_ohm, 1e-9);
  // Stall current U/R at full supply is far above the limit: clipped.
  EXPECT_EQ(StepCurrent(p, 0, p.supply_voltage_v, 0, 100 * tau), p.current_limit_a);
  EXPECT_EQ(StepCurrent(p, 0, -1000, 0, 100 * tau), -p.current_limit_a);  // voltage clamps to the supply too
}

TlcInput StraightRoadInput(double heading, double speed) {
  TlcInput in;
  in.left_edge_offset_m = 0.8;
  in.right_edge_offset_m = -0.8;
  in.heading_error_rad = heading;
  in.speed_mps = speed;
  in.edge_ahead_m = 0.9;
  in.edge_half_width_m = 0.8;
  in.left_bound_m = 1.75;
  in.right_bound_m = -1.75;
  in.horizon_s = 10;
  return in;
}

// Straight road, straight path at a heading error: the edge moves at v sin(psi).
TEST(Tlc, StraightRoadStraightPathIsDistanceOverLateralSpeed) {
  for (double psi : {0.02, 0.05, -0.03}) {
    const TlcInput in = StraightRoadInput(psi, 10);
    const double gap = 1.75 - 0.8;
    EXPECT_NEAR(TimeToLaneCrossing(in), gap / (10 * std::fabs(std::sin(psi))), 1e-9) << psi;
  }
  EXPECT_EQ(TimeToLaneCrossing(StraightRoadInput(0, 10)), 10.0);      // parallel: capped
  EXPECT_EQ(TimeToLaneCrossing(StraightRoadInput(0.001, 10)), 10.0);  // beyond the horizon
  TlcInput out = StraightRoadInput(0.02, 10);
  out.left_edge_offset_m = 1.8;  // already over the line
  EXPECT_EQ(TimeToLaneCrossing(out), 0.0);
}

// On an arc of radius R, a car on the centreline driving straight (no yaw
// rate): exact geometry puts the right front edge at the outer lane edge when
// (a + v t)^2 + (R + c)^2 = (R + W/2)^2. The predicted path treats the road in
// its own frame (small offsets), so agreement within 2 %.
TEST(Tlc, ArcWithStraightPathMatchesGeometry) {
  for (double radius : {50.0, 100.0, 300.0}) {
    TlcInput in = StraightRoadInput(0, 10);
    in.road_curvature_1pm = 1 / radius;
    const double exact = (std::sqrt(std::pow(radius + 1.75, 2) - std::pow(radius + 0.8, 2)) - 0.9) / 10;
    EXPECT_NEAR(TimeToLaneCrossing(in), exact, 0.02 * exact) << radius;
  }
}

// A car following a concentric circle exactly (its curvature equals the
// road's) never crosses; one turning tighter crosses to the inside.
TEST(Tlc, CurvedPathsOnArcs) {
  TlcInput in = StraightRoadInput(0, 10);
  in.road_curvature_1pm = in.vehicle_curvature_1pm = 0.01;
  EXPECT_EQ(TimeToLaneCrossing(in), 10.0);
  in.vehicle_curvature_1pm = 0.02;  // relative curvature 0.01 to the left
  // Relative motion is a circle of radius 100 m: e(t) ~ v^2 k t^2 / 2 for the
  // left edge, plus its lever a sin(psi): solve numerically from the formula.
  const double t = TimeToLaneCrossing(in);
  EXPECT_GT(t, 0.5);
  EXPECT_LT(t, 10.0);
  const double psi = 10 * 0.01 * t;
  const double e = 0.8 + (1 - std::cos(psi)) / 0.01 + 0.9 * std::sin(psi) + 0.8 * (std::cos(psi) - 1);
  EXPECT_NEAR(e, 1.75, 1e-9);
}

TEST(Tlc, AlwaysFiniteAndCapped) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 20000; ++k) {
    TlcInput in = StraightRoadInput(u(rng) * 3.2, std::fabs(u(rng)) * 40);
    in.left_edge_offset_m = u(rng) * 2;
    in.right_edge_offset_m = in.left_edge_offset_m - 1.6;
    in.vehicle_curvature_1pm = u(rng) * 0.05 * (k % 3 == 0 ? 1e-8 : 1);
    in.road_curvature_1pm = u(rng) * 0.03 * (k % 5 == 0 ? 0 : 1);
    const double t = TimeToLaneCrossing(in);
    ASSERT_TRUE(std::isfinite(t));
    ASSERT_GE(t, 0);
    ASSERT_LE(t, in.horizon_s);
  }
}

// On a circle the bracket is about rho d^2 / 2, so the preview asks for
// i L rho (the Ackermann steering-wheel angle). Exactly, the previewed point
// on the tangent is sqrt(R^2 + d^2) - R outside the circle (0.3 % less at
// R = 50 m): the implementation must give that to rounding.
TEST(Preview, CircleGivesAckermannAngle) {
  for (double radius : {50.0, 100.0, -200.0}) {
    const Road road({{RoadSegment::Kind::kArc, 500, 1 / radius, 1 / radius}}, 3.5);
    const RoadPose at = road.PoseAt(100);
    VehicleState v;
    v.x_m = at.x_m;
    v.y_m = at.y_m;
    v.yaw_rad = at.heading_rad;
    v.vx_mps = 5.56;
    const PreviewParams pp{16.5, 2.393, 1.0, 2.0};
    const double d = 5.56, r = std::fabs(radius);
    const double exact = 2 * 16.5 * 2.393 / (d * d) * (std::sqrt(r * r + d * d) - r) * (radius > 0 ? 1 : -1);
    const double ackermann = 16.5 * 2.393 / radius;
    const double got = PreviewSteeringWheelAngle(pp, road, v, 100);
    EXPECT_NEAR(got, exact, 1e-9) << radius;
    EXPECT_NEAR(got, ackermann, 0.004 * std::fabs(ackermann)) << radius;
  }
}

TEST(Detector, ThresholdAndHoldTime) {
  DetectorState d;
  const double dt = 0.01;
  UpdateDetector(d, 0.5, 1.0, 0.5, dt);
  EXPECT_FALSE(d.operating);
  UpdateDetector(d, 1.2, 1.0, 0.5, dt);
  EXPECT_TRUE(d.operating);
  int ticks = 0;
  while (d.operating && ticks < 1000) {
    UpdateDetector(d, 0.2, 1.0, 0.5, dt);
    ++ticks;
  }
  EXPECT_EQ(ticks, 51);  // below for more than 0.5 s: the 51st tick
  UpdateDetector(d, -1.5, 1.0, 0.5, dt);  // either sign
  EXPECT_TRUE(d.operating);
}

TEST(Road, ArcAndClothoidGeometry) {
  // Quarter circle of radius 50: ends at (50, 50) heading 90 deg.
  const double kPi = 3.14159265358979323846;
  const Road arc({{RoadSegment::Kind::kArc, 50 * kPi / 2, 0.02, 0.02}}, 3.5);
  const RoadPose end = arc.PoseAt(50 * kPi / 2);
  EXPECT_NEAR(end.x_m, 50, 1e-9);
  EXPECT_NEAR(end.y_m, 50, 1e-9);
  EXPECT_NEAR(end.heading_rad, kPi / 2, 1e-12);
  // A point 1 m inside the arc projects with offset +1 (left) at the right station.
  const RoadPoint q = arc.Project(49 * std::sin(0.5), 50 - 49 * std::cos(0.5), 30);
  EXPECT_NEAR(q.lateral_offset_m, 1.0, 1e-9);
  EXPECT_NEAR(q.station_m, 25.0, 1e-9);
  // Clothoid from straight to 1/100 over 40 m: heading = k_end L / 2.
  const Road clo({{RoadSegment::Kind::kClothoid, 40, 0, 0.01}}, 3.5);
  EXPECT_NEAR(clo.PoseAt(40).heading_rad, 0.2, 1e-12);
  EXPECT_NEAR(clo.PoseAt(40).curvature_1pm, 0.01, 1e-15);
  // Fresnel series: x = L - L^5 c^2 / (40 ...) to first order: compare with a
  // fine trapezoid integration of cos/sin of the heading.
  double x = 0, y = 0;
  const int n = 400000;
  for (int k = 0; k < n; ++k) {
    const double u = (k + 0.5) * 40.0 / n, h = 0.5 * 0.01 / 40 * u * u;
    x += std::cos(h) * 40.0 / n;
    y += std::sin(h) * 40.0 / n;
  }
  EXPECT_NEAR(clo.PoseAt(40).x_m, x, 1e-8);
  EXPECT_NEAR(clo.PoseAt(40).y_m, y, 1e-8);
  EXPECT_NEAR(clo.PoseAt(23.7).x_m, clo.Project(clo.PoseAt(23.7).x_m, clo.PoseAt(23.7).y_m, 20).station_m, 1.0);
}

}  // namespace
}  // namespace lksim
