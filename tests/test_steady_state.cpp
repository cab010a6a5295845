// The steady-cornering solver (vehicle/steady_state.h) against two oracles:
// the single-track model's steady state at low lateral acceleration, and the
// 7-DOF model itself integrated for a minute with the solved inputs held
// from a straight start, which must settle on the same state.
#include <gtest/gtest.h>

#include <cmath>

#include "control/speed_control.h"
#include "eps/eps_model.h"
#include "io/scenario_loader.h"
#include "steering_authority.h"
#include "test_helpers.h"
#include "vehicle/steady_state.h"

namespace lksim {
namespace {

const VehicleParams& Car() {
  static const Scenario sc = LoadScenario("paper_case1_straight");
  return sc.params.vehicle;
}

// On a straight the solution rolls free: no yaw, no side slip, the wheels
// at the forward speed over their rolling radius.
TEST(SteadyCornering, StraightRollsFree) {
  const SteadyCornering s = SolveSteadyCornering(Car(), 20, 0);
  ASSERT_TRUE(s.converged) << s.residual;
  EXPECT_EQ(s.vehicle.yaw_rate_radps, 0);
  EXPECT_LT(std::fabs(s.vehicle.vy_mps), 1e-3);
  EXPECT_LT(std::fabs(s.road_wheel_angle_rad), 1e-3);  // the tyres' own offsets only
  EXPECT_GT(s.drive_torque_nm, 0);                       // rolling resistance and drag
  const VehicleState free = VehicleAtSpeed(Car(), 20);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.vehicle.wheel_speed_radps[i], free.wheel_speed_radps[i], 0.01 * free.wheel_speed_radps[i]);
}

// At 1 m/s^2 the road-wheel angle is the single-track model's, (L + Kus v^2)
// kappa, Kus = (m / L)(b / Cf - a / Cr) with the axles' cornering stiffnesses
// at the static loads; the difference of left and right turns cancels the
// tyres' offsets. 3 %, as VehiclePhysics.SteadyStateYawGainMatchesSingleTrack
// (the 7-DOF model keeps the load transfer, the drive force steered with the
// wheels and the slip angle's atan).
TEST(SteadyCornering, MatchesTheSingleTrackModelAtLowLateralAcceleration) {
  const VehicleParams& v = Car();
  const double l = v.wheelbase_m();
  const double kus = test::HandUndersteerGradient(v);
  for (double speed : {10.0, 20.0, 30.0}) {
    const double kappa = 1.0 / (speed * speed);  // 1 m/s^2
    const SteadyCornering left = SolveSteadyCornering(v, speed, kappa), right = SolveSteadyCornering(v, speed, -kappa);
    ASSERT_TRUE(left.converged && right.converged) << speed;
    const double delta = 0.5 * (left.road_wheel_angle_rad - right.road_wheel_angle_rad);
    const double expect = (l + kus * speed * speed) * kappa;
    EXPECT_NEAR(delta, expect, 0.03 * expect) << speed << " m/s";
    EXPECT_NEAR(left.vehicle.yaw_rate_radps, kappa * std::hypot(speed, left.vehicle.vy_mps), 1e-12);
  }
}

// The solved angle held from a straight start, the speed by the speed
// controller: after a minute the
// car runs on the same circle, every state the solver's to 1e-3 of its size
// (1e-3 m/s or rad/s where the state is near 0): the solution is the
// plant's own equilibrium, and a stable one.
TEST(SteadyCornering, IsWhereALongRunSettles) {
  const VehicleParams& v = Car();
  for (const auto& [speed, accel] : {std::pair{15.0, 3.0}, std::pair{25.0, 5.0}, std::pair{30.0, -2.0}}) {
    const SteadyCornering s = SolveSteadyCornering(v, speed, accel / (speed * speed));
    ASSERT_TRUE(s.converged) << speed << " m/s, " << accel << " m/s^2: " << s.residual;
    VehicleState run = VehicleAtSpeed(v, speed);
    VehicleInputs u;
    u.road_wheel_angle_rad = s.road_wheel_angle_rad;
    // The speed held by lksim's speed controller (a held torque would leave
    // the speed's own slow mode, over a minute at drag, still settling).
    const SpeedControlParams control = DefaultSpeedControl(v, speed);
    SpeedControlState st;
    for (int k = 0; k < 60000; ++k) {
      if (k % 10 == 0) UpdateSpeedControl(control, v, run, u.road_wheel_angle_rad, k * 1e-3, 1e-2, st);
      u.drive_torque_nm[kFL] = st.drive_torque_nm[0];
      u.drive_torque_nm[kFR] = st.drive_torque_nm[1];
      StepVehicle(v, run, u, 1e-3);
    }
    EXPECT_NEAR(0.5 * (st.drive_torque_nm[0] + st.drive_torque_nm[1]), s.drive_torque_nm,
                1e-3 * std::max(std::fabs(s.drive_torque_nm), 1.0));
    auto near = [&](double got, double want, const char* what) {
      EXPECT_NEAR(got, want, 1e-3 * std::max(std::fabs(want), 1.0)) << what << " at " << speed << " m/s, " << accel;
    };
    near(run.vx_mps, s.vehicle.vx_mps, "vx");
    near(run.vy_mps, s.vehicle.vy_mps, "vy");
    near(run.yaw_rate_radps, s.vehicle.yaw_rate_radps, "yaw rate");
    near(run.ay_lt_mps2, s.vehicle.ay_lt_mps2, "ay");
    for (int i = 0; i < 4; ++i) near(run.wheel_speed_radps[i], s.vehicle.wheel_speed_radps[i], "wheel speed");
  }
}

// Past the tyres' limit there is no such circle.
TEST(SteadyCornering, NoCirclePastTheTyresLimit) {
  EXPECT_FALSE(SolveSteadyCornering(Car(), 20, 12.0 / 400).converged);
  EXPECT_FALSE(SolveSteadyCornering(Car(), 20, 4.0 / 400, 0.3).converged);
}

}  // namespace
}  // namespace lksim

namespace lksim {
namespace {

// The tightest curve a hands-off lane keeping can hold at each speed: the
// motor's torque at the current limit (85 % of it, SteeringReach's share)
// against what the column needs in steady cornering, the centring stiffness
// at theta_d = i delta plus the front tyres' moment about the kingpins,
// Tr = -sum(Mz - t_m Fy) / i; or, where they give out first, the tyres.
// Printed for docs/model.md ("The authority limit"); at walking pace the
// tyres' moment is small and the radius is the geometric one, L / (reach /
// i), within 5 %; the radius grows with speed.
TEST(SteadyCornering, HandsOffAuthorityRadius) {
  const Scenario sc = LoadScenario("paper_case1_straight");
  const VehicleParams& v = sc.params.vehicle;
  const EpsParams& e = sc.params.eps;
  const double available = 0.85 * AssistTorque(e, e.current_limit_a);
  auto needed = [&](double speed, double kappa, bool* ok) {
    const SteadyCornering s = SolveSteadyCornering(v, speed, kappa);
    *ok = s.converged;
    double tr = 0;
    for (int i : {kFL, kFR}) tr -= s.forces.wheel[i].mz_nm - e.mechanical_trail_m * s.forces.wheel[i].fy_n;
    tr /= v.steering_ratio;
    return e.centering_stiffness_nmprad * v.steering_ratio * s.road_wheel_angle_rad + tr;
  };
  double last_radius = 0;
  for (double kmh : {10.0, 20.0, 40.0, 60.0, 80.0, 100.0}) {
    const double speed = kmh / 3.6;
    // Bisection on the curvature between a straight and the tyres' limit.
    double lo = 0, hi = 0.9 * v.gravity_mps2 / (speed * speed);
    hi = std::min(hi, 0.2);
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      bool ok = false;
      const double torque = needed(speed, mid, &ok);
      (ok && torque <= available ? lo : hi) = mid;
    }
    const double radius = 1 / lo;
    // The library's own search (steering_authority.h), which the envelope's
    // fair bound uses, finds the same curve to its bisection's 1e-4.
    EXPECT_NEAR(HoldableLateralAccel(v, e, speed, 1.0, 0.85), speed * speed / radius, 2e-4 * speed * speed / radius)
        << kmh;
    bool ok = false;
    needed(speed, 1.01 * lo, &ok);  // just tighter: the tyres give out, or the motor
    std::printf("%5.0f km/h: hands-off lane keeping holds curves down to R %.1f m (%.2f m/s^2), set by %s\n", kmh,
                radius, speed * speed / radius, ok ? "the EPS's torque" : "the tyres");
    if (kmh == 10.0) {
      const double geometric = v.wheelbase_m() / (available / e.centering_stiffness_nmprad / v.steering_ratio);
      EXPECT_NEAR(radius, geometric, 0.05 * geometric);
    }
    EXPECT_GT(radius, last_radius) << kmh;
    last_radius = radius;
  }
}

}  // namespace
}  // namespace lksim
