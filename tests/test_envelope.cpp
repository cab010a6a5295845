// Lane keeping wherever a user can put the car, and a plant that survives the
// limit: the envelope property over random driver pushes (criterion in
// envelope.cpp), the Euro NCAP lane support grid, no ping-pong, the paper's
// release rule, no false hands-on detection, spins and wheel lift, and every
// extreme the scenario loader accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "envelope.h"
#include "io/scenario_loader.h"
#include "run/ncap.h"
#include "run/runner.h"
#include "sensing.h"
#include "smoothness.h"

namespace lksim {
namespace {

using test::EnvelopeCase;
using test::EnvelopeResult;
using test::RunEnvelopeCase;

// Seeded random pushes over the whole envelope, plus its corners. 150 cases
// by default (about 6 s); LKSIM_ENVELOPE_CASES raises it (600 were run while
// designing the controller: all pass).
TEST(Envelope, LaneKeepingRecoversFromAnyPushAndSettles) {
  std::vector<EnvelopeCase> cases;
  for (double kmh : {10.0, 130.0})
    for (double curve : {-3.0, 0.0, 3.0})
      for (double push : {-3.5, 3.5}) cases.push_back({kmh, curve, 0.6, push, 1.5});
  const char* env = std::getenv("LKSIM_ENVELOPE_CASES");
  const int count = env ? std::atoi(env) : 150;
  std::mt19937_64 rng(20261214);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int k = 0; k < count; ++k)
    cases.push_back({u(10, 130), k % 3 == 0 ? 0.0 : u(-3, 3), u(0.6, 1.0), u(-3.5, 3.5), u(0.1, 1.5)});
  int failures = 0;
  for (const EnvelopeCase& c : cases) {
    const EnvelopeResult r = RunEnvelopeCase(c);
    EXPECT_TRUE(r.finite) << c.Describe() << ": " << r.why;
    EXPECT_FALSE(r.false_hands_on) << c.Describe();
    if (!r.pass) ++failures;
    EXPECT_TRUE(r.pass) << c.Describe() << ": " << r.why;
  }
  EXPECT_EQ(failures, 0);
}

// 40 pushes (1.5-3.5 N m either way for 0.3-1.2 s, 10-110 km/h, mu
// 0.6-1.0, three in four on curves up to 3 m/s^2) judged against the fair
// bound (FairAllowance: what an ideal system within the limits achieves, not
// the controller's own latency). Returns how many pass; `sets` are added to
// every case. LKSIM_ENVELOPE_CASE="km/h,curve m/s^2,mu,push N m,push s" runs
// that one case alone (for a look at it).
int FairPasses(const std::vector<std::string>& sets) {
  // LKSIM_ENVELOPE_SEED draws another 40 (a check that the controller was
  // not fitted to these).
  const char* seed = std::getenv("LKSIM_ENVELOPE_SEED");
  std::mt19937_64 rng(seed ? std::strtoull(seed, nullptr, 10) : 20261221);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<EnvelopeCase> cases;
  for (int k = 0; k < 40; ++k) {
    const double push = u(1.5, 3.5) * (u(0, 1) < 0.5 ? -1 : 1);
    cases.push_back({u(10, 110), k % 4 == 0 ? 0.0 : u(-3, 3), u(0.6, 1.0), push, u(0.3, 1.2), sets});
  }
  if (const char* one = std::getenv("LKSIM_ENVELOPE_CASE")) {
    EnvelopeCase c;
    std::sscanf(one, "%lf,%lf,%lf,%lf,%lf", &c.speed_kmh, &c.curve_accel_mps2, &c.friction, &c.push_nm, &c.push_s);
    c.sets = sets;
    cases.assign(1, c);
  }
  int passed = 0;
  for (const EnvelopeCase& c : cases) {
    const EnvelopeResult r = RunEnvelopeCase(c);
    passed += r.fair_pass;
    std::printf("%-70s excursion %6.2f m, ideal %5.2f m%s%s\n", c.Describe().c_str(), r.excursion_m,
                r.fair_allowed_m, r.fair_pass ? "" : "  over: ", r.fair_why.c_str());
  }
  std::printf("%d of %zu within the fair bound\n", passed, cases.size());
  return passed;
}

// 40 of 40 within the fair bound, with the shipped default (the recovery
// on) and with it named; the comfort law alone, lks.shaped.recovery=false,
// meets 30 (held there: a change that loses one fails).
constexpr int kFairPassesWithoutRecovery = 30;
TEST(Envelope, FortyPushesAgainstTheFairBound) {
  if (std::getenv("LKSIM_ENVELOPE_CASE")) GTEST_SKIP() << "one case asked for: FortyPushesWithRecovery runs it";
  EXPECT_EQ(FairPasses({}), 40);
  EXPECT_GE(FairPasses({"lks.shaped.recovery=false"}), kFairPassesWithoutRecovery);
}
TEST(Envelope, FortyPushesWithRecovery) {
  const int passed = FairPasses({"lks.shaped.recovery=true"});
  if (!std::getenv("LKSIM_ENVELOPE_CASE")) {
    EXPECT_EQ(passed, 40);
  }
}

// The issue's case: 94 km/h on R 410 m (mu 0.8), 3.4 N m for 0.8 s toward
// the curve's outside. Without the recovery the car ends 10 m past the line
// (the fair bound 7.1 m); with it the preview law's kill brings it back
// within the bound, and into the lane to stay.
TEST(Envelope, RecoveryBringsTheCarBackFromThePush) {
  EnvelopeCase c{94, 1.66, 0.8, -3.4, 0.8};
  c.sets = {"lks.shaped.recovery=false"};
  const EnvelopeResult without = RunEnvelopeCase(c);
  c.sets = {};
  const EnvelopeResult with = RunEnvelopeCase(c);
  EXPECT_GT(without.excursion_m, without.fair_allowed_m);
  EXPECT_TRUE(with.fair_pass) << with.fair_why;
  EXPECT_LT(with.excursion_m, without.excursion_m - 2.0);
}

// An ELK road edge beyond the grid (80 km/h, the car drifting at 1.3 m/s
// where the grid stops at 0.6; Euro NCAP's ncap_base): the comfort law alone
// ends 1.80 m past the edge, the recovery 1.67 m (the robot's release and
// the hands-off hold come first, as in every cell). From the trace: the
// recovery turns the wheel harder than comfort allows (the torsion bar past
// the comfort bound's 0.5 N m, 0.82 measured; the comfort law 0.53) and
// within the emergency bound.
TEST(Envelope, RecoveryAtARoadEdgeBeyondComfort) {
  NcapTest t;
  t.test = "elk_road_edge";
  t.speed_kmh = 80;
  t.lateral_velocity_mps = 1.3;
  t.marking = "road_edge";
  auto run = [&](const char* recovery) {
    const Scenario base = LoadScenario("ncap_base", {std::string("lks.shaped.recovery=") + recovery});
    std::vector<Telemetry> rows;
    const NcapResult r = RunNcapTest(t, base, [&](const Telemetry& x) { rows.push_back(x); });
    return std::make_pair(r, test::SmoothnessOf(NcapScenario(t, base).params, rows, r.drift_start_s + 0.1));
  };
  const auto [with, with_smooth] = run("true");
  const auto [without, without_smooth] = run("false");
  EXPECT_GT(with.dtle_m, without.dtle_m + 0.1);
  EXPECT_GT(with_smooth.torsion_bar_deviation_nm, 0.6);
  EXPECT_LE(with_smooth.torsion_bar_deviation_nm, 1.0);
  EXPECT_LE(with_smooth.jerk_mps3, 10.0);
}

// The criterion can fail: a push with lane keeping off never comes back.
TEST(Envelope, CriterionFailsWithoutLaneKeeping) {
  EnvelopeCase c{72, 0, 1.0, 2.0, 0.5};
  const Scenario sc = LoadScenario("paper_case1_straight", [&] {
    auto sets = c.Sets();
    sets.push_back("lks.enabled=false");
    return sets;
  }());
  double worst = 1e300, last = 0;
  RunScenario(sc, [&](const Telemetry& t) {
    worst = std::min(worst, t.min_edge_margin_m);
    last = t.min_edge_margin_m;
  });
  EXPECT_LT(worst, -1.0);
  EXPECT_LT(last, 0.0);
  EXPECT_TRUE(RunEnvelopeCase(c).pass);
  // The fair bound is tighter than the latency bound, and the car with lane
  // keeping off goes past it: that criterion fails without lane keeping too.
  const EnvelopeResult r = RunEnvelopeCase(c);
  EXPECT_GE(r.fair_allowed_m, 0.3);
  EXPECT_LT(r.fair_allowed_m, r.allowed_m);
  EXPECT_GT(-worst, r.fair_allowed_m);
}

// The Euro NCAP lane support grid: 52 tests, every one passing, and the
// drift each started from within the protocol's tolerance (the lateral
// velocity at the release +-0.05 m/s).
TEST(Ncap, EveryTestOfTheGridPasses) {
  const auto grid = NcapGrid();
  ASSERT_EQ(grid.size(), 52u);
  for (const NcapTest& t : grid) {
    const NcapResult r = RunNcapTest(t, LoadScenario("ncap_base"));
    EXPECT_TRUE(r.pass) << t.test << " " << t.speed_kmh << " km/h " << t.lateral_velocity_mps << " m/s " << t.side
                        << ": DTLE " << r.dtle_m;
    EXPECT_NEAR(r.drift_lateral_velocity_mps, t.lateral_velocity_mps, 0.05) << t.test;
    EXPECT_GT(r.drift_start_s, 2.0);  // after the protocol's 2 s straight
  }
}

// The grid can fail: with lane keeping off every test departs.
TEST(Ncap, FailsWithoutLaneKeeping) {
  NcapTest t;
  t.test = "lka_solid", t.speed_kmh = 72, t.lateral_velocity_mps = 0.3, t.side = "left";
  const NcapResult r = RunNcapTest(t, LoadScenario("paper_case1_straight", {"lks.enabled=false"}));
  EXPECT_FALSE(r.pass);
  EXPECT_LT(r.dtle_m, -0.3);
}

// No ping-pong: hands off at 72 km/h for 300 s, starting at 0.3 m/s toward
// the left line. Lane keeping brings the car back and leaves it parallel:
// at most 3 interventions (measured: 2), and no departure.
TEST(Envelope, NoPingPongOverFiveMinutes) {
  const Scenario sc = LoadScenario(
      "paper_case1_straight",
      {"vehicle.speed_kmh=72", "duration_s=300", "driver.torque_nm=[[0,0]]",
       "vehicle.initial_heading_deg=" + std::to_string(std::asin(0.3 / 20.0) * 180 / 3.14159265358979323846),
       R"(road.segments=[{"type":"straight","length_m":7000}])"});
  const Summary s = RunScenario(sc, nullptr);
  EXPECT_FALSE(s.lane_departure);
  EXPECT_GE(s.lk_activations, 1);
  EXPECT_LE(s.lk_activations, 3);
}

// The paper's release rule (lane keeping ends as soon as TLC is back above
// the threshold) with the paper's law (preview_pid): all four paper cases
// still keep the car in its lane, and the torsion bar's ringing at each
// let-go is not read as a driver. (The shaped law, which only stops the
// drift, is let go by that rule while the car still creeps outward: it is
// made for its own release.)
TEST(Envelope, PaperReleaseRuleKeepsEveryPaperCaseInLane) {
  for (const char* name : {"paper_case1_straight", "paper_case2_curve", "hil_case1", "hil_case2"}) {
    const Scenario sc = LoadScenario(name, {"lks.release_rule=paper", "lks.controller=preview_pid"});
    double last_torque = -1e9;
    bool false_hands_on = false;
    const Summary s = RunScenario(sc, [&](const Telemetry& t) {
      if (t.driver_torque_nm != 0) last_torque = t.time_s;
      if (t.driver_operating && t.time_s > last_torque + sc.params.lks.hands_off_hold_s + 0.025) false_hands_on = true;
    });
    EXPECT_FALSE(s.lane_departure) << name;
    EXPECT_GE(s.lk_activations, 1) << name;
    EXPECT_FALSE(false_hands_on) << name;
  }
}

// With the driver's torque at 0 throughout, the detector never rises,
// whatever lane keeping does to the column: hands off from a bad start
// (offset, heading), fast and slow, straight and curved.
TEST(Envelope, DetectorNeverRisesWithoutADriver) {
  std::mt19937_64 rng(99);
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int k = 0; k < 40; ++k) {
    const double kmh = u(10, 130), v = kmh / 3.6;
    const double radius = std::max(30.0, v * v / u(0.1, 3.0)) * (k % 2 ? 1 : -1);
    const std::vector<std::string> sets = {
        "duration_s=15", "vehicle.speed_kmh=" + std::to_string(kmh), "driver.torque_nm=[[0,0]]",
        "vehicle.initial_offset_m=" + std::to_string(u(-1.5, 1.5)),
        "vehicle.initial_heading_deg=" + std::to_string(u(-4, 4)),
        "road.segments=[{\"type\":\"arc\",\"length_m\":3000,\"radius_m\":" + std::to_string(radius) + "}]"};
    bool rose = false;
    RunScenario(LoadScenario("paper_case1_straight", sets), [&](const Telemetry& t) { rose |= t.driver_operating; });
    EXPECT_FALSE(rose) << kmh << " km/h, R " << radius;
  }
}

// Spins and wheel lift run to their end with finite output and bounded
// energy: coasting (no drive torque), the kinetic energy of body, yaw and
// wheels never grows beyond its start (tyres only dissipate), within 0.1 %.
double KineticEnergy(const Params& p, const VehicleState& s) {
  double e = 0.5 * p.vehicle.mass_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps) +
             0.5 * p.vehicle.yaw_inertia_kgm2 * s.yaw_rate_radps * s.yaw_rate_radps;
  for (int i = 0; i < 4; ++i)
    e += 0.5 * (i < 2 ? p.vehicle.wheel_inertia_front_kgm2 : p.vehicle.wheel_inertia_rear_kgm2) *
         s.wheel_speed_radps[i] * s.wheel_speed_radps[i];
  return e;
}

TEST(Plant, SpinAndWheelLiftStayFiniteWithBoundedEnergy) {
  struct Case {
    std::string scenario;
    std::vector<std::string> sets;
  };
  const std::vector<Case> cases = {
      // The issue's two: a 30 deg step at 120 km/h, and mu 1.2 on the circle (an inner wheel lifts).
      {"iso7401_step_steer", {"vehicle.speed_kmh=120", "steer.amplitude_deg=30"}},
      {"iso4138_steady_circle", {"road.friction=1.2"}},
      // Wheel lift for certain: a high CG on a grippy circle takes the inner wheels off the ground.
      {"iso4138_steady_circle", {"road.friction=1.5", "vehicle.params.cg_height_m=0.8"}},
      // Coasting spins: a big, fast step and a sine at the friction limit.
      {"iso7401_step_steer", {"vehicle.speed_kmh=150", "steer.amplitude_deg=25", "vehicle.speed_control=false"}},
      {"sine_steer", {"vehicle.speed_kmh=130", "steer.amplitude_deg=12", "road.friction=0.6", "vehicle.speed_control=false"}},
      {"iso7401_step_steer", {"vehicle.speed_kmh=100", "steer.amplitude_deg=45", "road.friction=1.5", "vehicle.speed_control=false"}},
  };
  for (const Case& c : cases) {
    const Scenario sc = LoadScenario(c.scenario, c.sets);
    Runner runner(sc);
    const double e0 = KineticEnergy(runner.params(), runner.state().vehicle);
    double e_max = e0, min_load = 1e300, max_yaw = 0;
    const long steps = std::lround(sc.duration_s / sc.params.dt_s);
    ASSERT_NO_THROW({
      for (long k = 0; k < steps; ++k) {
        runner.Step();
        const Telemetry t = runner.Observe();
        e_max = std::max(e_max, KineticEnergy(runner.params(), t.vehicle));
        for (int i = 0; i < 4; ++i) min_load = std::min(min_load, t.forces.wheel[i].fz_n);
        max_yaw = std::max(max_yaw, std::fabs(t.vehicle.yaw_rate_radps));
      }
    }) << c.scenario;
    if (!sc.params.speed.enabled) {
      EXPECT_LT(e_max, e0 * 1.001) << c.scenario << " " << c.sets.front();
    }
    if (c.sets.size() > 1 && c.sets[1] == "vehicle.params.cg_height_m=0.8") {
      EXPECT_EQ(min_load, 0.0);  // a wheel lifted
    }
  }
}

// Every range the scenario format allows, at its extremes, stays finite:
// standstill and 250 km/h, mu 0 and 1.5, the largest step, a car started
// sideways off its lane, the driver's 50 N m either way, and a spin.
TEST(Plant, EveryLoaderExtremeStaysFinite) {
  std::mt19937_64 rng(4138);
  auto pick = [&](std::vector<std::string> v) { return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)]; };
  for (int k = 0; k < 60; ++k) {
    const std::vector<std::string> sets = {
        "duration_s=8",
        "dt_s=" + pick({"0.001", "0.01", "0.02"}),
        "controller_rate_hz=" + pick({"50"}),
        "output_rate_hz=" + pick({"50"}),
        "vehicle.speed_kmh=" + pick({"0", "5", "130", "250"}),
        "vehicle.initial_speed_kmh=" + pick({"0", "60", "250"}),
        "vehicle.initial_heading_deg=" + pick({"-45", "0", "45"}),
        "vehicle.initial_offset_m=" + pick({"-10", "0", "10"}),
        "road.friction=" + pick({"0", "0.1", "1.5"}),
        "driver.torque_nm=" + pick({"[[0,0]]", "[[0,50],[2,50],[2.1,-50],[8,-50]]", "[[0,0],[1,20],[1.5,0]]"}),
        "vehicle.speed_control=" + pick({"true", "false"})};
    std::string what;
    for (const auto& s : sets) what += " --set " + s;
    Scenario sc;
    ASSERT_NO_THROW(sc = LoadScenario("paper_case1_straight", sets)) << what;
    EXPECT_NO_THROW(RunScenario(sc, nullptr)) << "lksim run paper_case1_straight" << what;
  }
}

}  // namespace
}  // namespace lksim

