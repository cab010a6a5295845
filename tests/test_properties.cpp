// Property tests over random valid scenarios (seeded, reproducible: every
// failure prints the seed and the scenario), and metamorphic checks: a
// mirrored road and torque mirror the trajectory; a run restarted from a saved
// mid-run state continues exactly as the whole run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "io/scenario_loader.h"
#include "run/runner.h"
#include "test_helpers.h"

namespace lksim {
namespace {

struct Generated {
  std::vector<std::string> sets;
  std::string text;
};

// A random valid scenario as --set overrides of paper_case1_straight: roads of
// straight, arc and clothoid pieces (|R| >= 30 m), 5-80 km/h, mu 0.3-1.0,
// random driver-torque tables, random thresholds in their documented ranges.
Generated Generate(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto pick = [&](int n) { return static_cast<int>(std::uniform_int_distribution<int>(0, n - 1)(rng)); };
  Generated g;
  auto set = [&](const std::string& s) { g.sets.push_back(s); g.text += " --set '" + s + "'"; };
  const double speed = uni(5, 80);
  const double duration = uni(6, 14);
  set("duration_s=" + std::to_string(duration));
  set("vehicle.speed_kmh=" + std::to_string(speed));
  set("road.friction=" + std::to_string(uni(0.3, 1.0)));
  set("road.lane_width_m=" + std::to_string(uni(3.0, 4.5)));
  std::string road = "[";
  const double needed = speed / 3.6 * duration + 50;
  double length = 0, curvature = 0;
  for (int i = 0; length < needed; ++i) {
    const double piece = uni(20, 120);
    const int kind = pick(3);
    const double radius = (pick(2) ? 1 : -1) * uni(30, 400);
    if (i) road += ",";
    if (kind == 0) {
      road += "{\"type\":\"straight\",\"length_m\":" + std::to_string(piece) + "}";
      curvature = 0;
    } else if (kind == 1) {
      road += "{\"type\":\"arc\",\"length_m\":" + std::to_string(piece) + ",\"radius_m\":" + std::to_string(radius) + "}";
      curvature = 1 / radius;
    } else {
      const std::string from = curvature == 0 ? "\"inf\"" : std::to_string(1 / curvature);
      road += "{\"type\":\"clothoid\",\"length_m\":" + std::to_string(piece) + ",\"start_radius_m\":" + from +
              ",\"end_radius_m\":" + std::to_string(radius) + "}";
      curvature = 1 / radius;
    }
    length += piece;
  }
  set("road.segments=" + road + "]");
  std::string table = "[[0,0]";
  double t = 0;
  while (t < duration) {
    t += uni(0.3, 3.0);
    table += ",[" + std::to_string(t) + "," + std::to_string(pick(3) ? 0.0 : uni(-3, 3)) + "]";
  }
  set("driver.torque_nm=" + table + "]");
  set("lks.tlc_threshold_s=" + std::to_string(uni(1.0, 5.0)));
  set("lks.torque_threshold_nm=" + std::to_string(uni(0.5, 2.0)));
  set("lks.hands_off_hold_s=" + std::to_string(uni(0.1, 1.5)));
  set("lks.preview_time_s=" + std::to_string(uni(0.8, 2.5)));
  set("lks.enabled=" + std::string(pick(4) ? "true" : "false"));
  return g;
}

TEST(Properties, RandomScenariosKeepEveryInvariant) {
  const int count = 200;
  for (std::uint64_t seed = 1; seed <= count; ++seed) {
    const Generated g = Generate(seed);
    const std::string what = "seed " + std::to_string(seed) + ": lksim run paper_case1_straight" + g.text;
    Scenario sc;
    ASSERT_NO_THROW(sc = LoadScenario("paper_case1_straight", g.sets)) << what;
    std::vector<Telemetry> rows;
    Summary sum;
    try {
      sum = RunScenario(sc, [&](const Telemetry& t) { rows.push_back(t); });
    } catch (const NumericalError& e) {
      FAIL() << what << ": " << e.what();
    }
    const Params& p = sc.params;
    for (const Telemetry& t : rows) {
      for (double v : {t.vehicle.x_m, t.vehicle.y_m, t.vehicle.vx_mps, t.eps.motor_current_a, t.motor_voltage_v,
                       t.torsion_bar_torque_nm, t.lateral_offset_m, t.forces.ay_mps2})
        ASSERT_TRUE(std::isfinite(v)) << what << " t=" << t.time_s;
      ASSERT_FALSE(t.mode == Mode::kLaneKeep && t.driver_operating) << what << " t=" << t.time_s;
      if (t.mode == Mode::kStandby) {
        ASSERT_EQ(t.motor_voltage_v, 0.0) << what << " t=" << t.time_s;
      }
      ASSERT_LE(std::fabs(t.eps.motor_current_a), p.eps.current_limit_a) << what;
      ASSERT_LE(std::fabs(t.motor_voltage_v), p.eps.supply_voltage_v) << what;
      ASSERT_TRUE(t.tlc_s >= 0 && t.tlc_s <= p.lks.tlc_horizon_s) << what << " tlc=" << t.tlc_s;
    }
    // Bitwise determinism on a rerun (every 10th seed, to bound the time).
    if (seed % 10 == 0) {
      std::vector<Telemetry> again;
      RunScenario(sc, [&](const Telemetry& t) { again.push_back(t); });
      ASSERT_EQ(again.size(), rows.size()) << what;
      for (size_t i = 0; i < rows.size(); ++i)
        ASSERT_EQ(std::memcmp(&rows[i].vehicle, &again[i].vehicle, sizeof(VehicleState)), 0) << what;
    }
  }
}

// Output is whole: every 20th generated scenario through the real binary, its
// CSV read back complete (a header, equal-length rows, a final newline, the
// right number of rows) and its summary parseable.
TEST(Properties, BinaryOutputIsWholeForGeneratedScenarios) {
  const std::string dir = test::TempDir();
  for (std::uint64_t seed = 20; seed <= 200; seed += 20) {
    const Generated g = Generate(seed);
    std::string out;
    ASSERT_EQ(test::RunCommand(test::Lksim() + " run paper_case1_straight --quiet" + g.text + " --csv " + dir +
                                   "/a.csv --summary " + dir + "/a.json", &out), 0) << "seed " << seed << ": " << out;
    const std::string csv = test::ReadFile(dir + "/a.csv");
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.back(), '\n') << "seed " << seed;
    size_t rows = 0, commas = std::string::npos, start = 0;
    while (start < csv.size()) {
      const size_t end = csv.find('\n', start);
      const size_t c = std::count(csv.begin() + start, csv.begin() + end, ',');
      if (commas == std::string::npos) commas = c;
      EXPECT_EQ(c, commas) << "seed " << seed << " row " << rows;
      ++rows;
      start = end + 1;
    }
    const Scenario sc = LoadScenario("paper_case1_straight", g.sets);
    EXPECT_EQ(rows, 1 + 1 + static_cast<size_t>(std::lround(sc.duration_s * sc.output_rate_hz))) << "seed " << seed;
    EXPECT_NE(test::ReadFile(dir + "/a.json").find("\"lane_departure\""), std::string::npos);
  }
}

// A road mirrored left-right with the driver's torque mirrored gives the
// mirrored trajectory (the car, its tyres and the controllers are symmetric).
TEST(Properties, MirroredRoadAndTorqueMirrorTheTrajectory) {
  const std::vector<std::string> base = {
      R"(road.segments=[{"type":"straight","length_m":10},{"type":"clothoid","length_m":20,"start_radius_m":"inf","end_radius_m":90},{"type":"arc","length_m":200,"radius_m":90}])",
      "driver.torque_nm=[[0,0],[0.5,0],[0.6,-1.4],[1.4,-1.4],[1.5,0],[20,0]]"};
  const std::vector<std::string> mirror = {
      R"(road.segments=[{"type":"straight","length_m":10},{"type":"clothoid","length_m":20,"start_radius_m":"inf","end_radius_m":-90},{"type":"arc","length_m":200,"radius_m":-90}])",
      "driver.torque_nm=[[0,0],[0.5,0],[0.6,1.4],[1.4,1.4],[1.5,0],[20,0]]"};
  std::vector<Telemetry> a, b;
  RunScenario(LoadScenario("paper_case1_straight", base), [&](const Telemetry& t) { a.push_back(t); });
  RunScenario(LoadScenario("paper_case1_straight", mirror), [&](const Telemetry& t) { b.push_back(t); });
  ASSERT_EQ(a.size(), b.size());
  double moved = 0, worst = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    moved = std::max(moved, std::fabs(a[i].vehicle.y_m));
    worst = std::max({worst, std::fabs(a[i].vehicle.y_m + b[i].vehicle.y_m), std::fabs(a[i].vehicle.x_m - b[i].vehicle.x_m),
                      std::fabs(a[i].lateral_offset_m + b[i].lateral_offset_m)});
    ASSERT_EQ(a[i].mode, b[i].mode) << "t=" << a[i].time_s;
  }
  // 1e-4 m: mirroring swaps the roles of the left and right wheel edges (TLC,
  // departure), which reorders float operations; the closed loop carries those
  // last-bit differences to 3.7e-5 m over this 20 s run (measured). The modes
  // must agree exactly, sample by sample.
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(moved, 5.0);
}

// The state is a plain value: copying it mid-run and continuing from the copy
// gives exactly the remainder of the whole run.
TEST(Properties, RestartFromSavedStateIsExact) {
  const Scenario sc = LoadScenario("hil_case2");
  Params p = sc.params;
  State s = sc.Start(p);
  State saved;
  for (int k = 0; k < 1000; ++k) {
    if (k == 437) saved = s;
    Step(p, s);
  }
  State r = saved;
  for (int k = 437; k < 1000; ++k) Step(p, r);
  EXPECT_EQ(std::memcmp(&r.vehicle, &s.vehicle, sizeof(VehicleState)), 0);
  EXPECT_EQ(std::memcmp(&r.eps, &s.eps, sizeof(EpsState)), 0);
  EXPECT_EQ(r.mode, s.mode);
  EXPECT_EQ(r.time_s, s.time_s);
}

}  // namespace
}  // namespace lksim
