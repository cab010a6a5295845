// The paper's cases and the coordinated lane keeping logic, run through the
// same code as `lksim run` (scenario files, --set overrides, the runner):
// departure with lane keeping off and none with it on, the mode timeline of
// Fig. 2, settling, robustness beyond the shipped numbers, and the detector
// not reading the lane keeping motor as a driver.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/scenario_loader.h"
#include "run/runner.h"

namespace lksim {
namespace {

struct CaseRun {
  std::vector<Telemetry> rows;
  Summary summary;
  Scenario scenario;
};

CaseRun RunCase(const std::string& name, const std::vector<std::string>& sets = {}) {
  CaseRun r;
  r.scenario = LoadScenario(name, sets);
  r.summary = RunScenario(r.scenario, [&](const Telemetry& t) { r.rows.push_back(t); });
  return r;
}

std::string Describe(const std::string& name, const std::vector<std::string>& sets) {
  std::ostringstream ss;
  ss << name;
  for (const auto& s : sets) ss << " --set " << s;
  return ss.str();
}

// The invariants of Fig. 2 that must hold on every row of every run.
void ExpectCoordinatorInvariants(const CaseRun& r, const std::string& what) {
  const Params& p = r.scenario.params;
  for (size_t i = 1; i < r.rows.size(); ++i) {
    const Telemetry& t = r.rows[i];
    // The driver always wins.
    ASSERT_FALSE(t.mode == Mode::kLaneKeep && t.driver_operating) << what << " t=" << t.time_s;
    // Standby: motor voltage 0.
    if (t.mode == Mode::kStandby) {
      ASSERT_EQ(t.motor_voltage_v, 0.0) << what << " t=" << t.time_s;
    }
    // Lane keeping starts only with the hands off and TLC under the threshold.
    if (t.mode == Mode::kLaneKeep && r.rows[i - 1].mode != Mode::kLaneKeep) {
      ASSERT_LT(t.tlc_s, p.lks.tlc_threshold_s) << what << " t=" << t.time_s;
    }
    ASSERT_LE(std::fabs(t.motor_voltage_v), p.eps.supply_voltage_v);
    ASSERT_LE(std::fabs(t.eps.motor_current_a), p.eps.current_limit_a);
    ASSERT_TRUE(std::isfinite(t.tlc_s) && t.tlc_s >= 0 && t.tlc_s <= p.lks.tlc_horizon_s);
  }
}

// With the driver's torque at 0 the detector must not trip: lane keeping's
// own actuation reaches the torsion bar only through the wheel's inertia.
void ExpectNoFalseHandsOn(const CaseRun& r, const std::string& what) {
  const Params& p = r.scenario.params;
  double last_torque_time = -1e9;
  for (const auto& t : r.rows) {
    if (std::fabs(t.driver_torque_nm) > 0) last_torque_time = t.time_s;
    const bool settled = t.time_s > last_torque_time + p.lks.hands_off_hold_s + 0.2;
    if (settled) {
      ASSERT_FALSE(t.driver_operating) << what << " t=" << t.time_s;
    }
  }
}

const char* const kPaperCases[] = {"paper_case1_straight", "paper_case2_curve", "hil_case1", "hil_case2"};

TEST(PaperCases, LaneKeepingPreventsTheDepartureThatHappensWithoutIt) {
  for (const char* name : kPaperCases) {
    const CaseRun on = RunCase(name);
    const CaseRun off = RunCase(name, {"lks.enabled=false"});
    EXPECT_FALSE(on.summary.lane_departure) << name;
    EXPECT_TRUE(off.summary.lane_departure) << name;
    EXPECT_GE(on.summary.lk_activations, 1) << name;
    EXPECT_EQ(off.summary.lk_activations, 0) << name;
    EXPECT_FALSE(on.summary.lane_keep_while_operating) << name;
    ExpectCoordinatorInvariants(on, name);
    ExpectCoordinatorInvariants(off, name);
    ExpectNoFalseHandsOn(on, name);
  }
}

// Fig. 2/3 timeline: assist from when the driver's torque, as the detector
// estimates it, passes the threshold until the hold time after it falls
// back; then lane keeping only with TLC under the threshold. One controller
// period (10 ms) of tolerance on each edge, plus one output sample.
TEST(PaperCases, ModeTimelineFollowsTheDetector) {
  for (const char* name : kPaperCases) {
    const CaseRun r = RunCase(name);
    const Params& p = r.scenario.params;
    double above_first = -1, above_last = -1;
    for (const auto& t : r.rows) {
      if (std::fabs(t.estimated_driver_torque_nm) > p.lks.torque_threshold_nm) {
        if (above_first < 0) above_first = t.time_s;
        above_last = t.time_s;
      }
    }
    ASSERT_GT(above_first, 0) << name;
    double assist_first = -1, assist_last = -1;
    for (const auto& t : r.rows)
      if (t.mode == Mode::kAssist) {
        if (assist_first < 0) assist_first = t.time_s;
        assist_last = t.time_s;
      }
    EXPECT_NEAR(assist_first, above_first, 0.021) << name;
    EXPECT_NEAR(assist_last, above_last + p.lks.hands_off_hold_s, 0.021) << name;
    // Assist mode commands a motor voltage (the assist), and it helps the driver.
    double assist_torque = 0;
    for (const auto& t : r.rows)
      if (t.mode == Mode::kAssist) assist_torque = std::max(assist_torque, std::fabs(t.assist_torque_nm));
    EXPECT_GT(assist_torque, 1.0) << name;
  }
}

// After lane keeping takes over in case 1, the car returns to within 0.3 m of
// the centre and stays there.
TEST(PaperCases, CaseOneSettlesNearTheCentre) {
  const CaseRun r = RunCase("paper_case1_straight");
  double lk_start = -1;
  for (const auto& t : r.rows)
    if (t.mode == Mode::kLaneKeep) {
      lk_start = t.time_s;
      break;
    }
  ASSERT_GT(lk_start, 0);
  double back = -1;
  for (const auto& t : r.rows) {
    if (t.time_s < lk_start) continue;
    if (std::fabs(t.lateral_offset_m) < 0.3) {
      if (back < 0) back = t.time_s;
    } else {
      back = -1;  // left the band again: not settled yet
    }
  }
  ASSERT_GT(back, 0) << "never settled";
  EXPECT_LT(back, lk_start + 8.0) << "settled too late";
  EXPECT_LT(r.summary.max_abs_lateral_offset_m, 0.9);
}

// Robustness: numbers nobody tuned for. Each keeps the situation at the
// driver's release recoverable (the driver does not steer the car out of the
// lane themselves); lane keeping must then prevent every departure.
TEST(PaperCases, RobustBeyondTheShippedNumbers) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
      {"paper_case1_straight", {"road.friction=0.5"}},
      {"paper_case2_curve", {"road.friction=0.5"}},
      {"hil_case1", {"road.friction=0.5"}},
      {"paper_case1_straight", {"vehicle.speed_kmh=10"}},
      {"paper_case1_straight", {"vehicle.speed_kmh=30", "driver.torque_nm=[[0,0],[3,0],[3.1,1.5],[3.4,1.5],[3.5,0],[20,0]]"}},
      {"paper_case1_straight", {"vehicle.speed_kmh=45", "driver.torque_nm=[[0,0],[3,0],[3.1,1.5],[3.4,1.5],[3.5,0],[20,0]]"}},
      {"paper_case1_straight", {"vehicle.speed_kmh=60", "driver.torque_nm=[[0,0],[3,0],[3.1,1.5],[3.4,1.5],[3.5,0],[20,0]]"}},
      {"hil_case2", {"vehicle.speed_kmh=10"}},
      {"hil_case2", {"vehicle.speed_kmh=40", "driver.torque_nm=[[0,0],[0.5,0],[0.6,-1.5],[0.9,-1.5],[1,0],[20,0]]"}},
      {"hil_case2", {"road.segments.1.end_radius_m=50", "road.segments.2.radius_m=50"}},
      {"hil_case2", {"road.segments.1.end_radius_m=-50", "road.segments.2.radius_m=-50"}},
      {"hil_case2", {"road.segments.1.end_radius_m=70", "road.segments.2.radius_m=70", "road.friction=0.5"}},
      {"paper_case1_straight", {"driver.torque_nm=[[0,0],[1,0],[1.1,-2],[2,-2],[2.1,0],[20,0]]"}},
      {"paper_case1_straight", {"driver.torque_nm=[[0,0],[6,0],[6.1,1.2],[7.5,1.2],[7.6,0],[20,0]]"}},
      {"paper_case1_straight", {"driver.torque_nm=[[0,0],[2,0],[2.2,3],[2.6,3],[2.8,0],[20,0]]"}},
      {"hil_case1", {"driver.torque_nm=[[0,0],[2,0],[2.1,-1.8],[3,-1.8],[3.1,0],[9,0],[9.1,1.3],[9.8,1.3],[9.9,0],[20,0]]"}},
      {"paper_case1_straight", {"lks.hands_off_hold_s=0.2", "lks.tlc_threshold_s=2.5"}},
  };
  for (const auto& [name, sets] : variants) {
    const std::string what = Describe(name, sets);
    const CaseRun r = RunCase(name, sets);
    EXPECT_FALSE(r.summary.lane_departure) << what;
    ExpectCoordinatorInvariants(r, what);
    ExpectNoFalseHandsOn(r, what);
  }
}

TEST(PaperCases, DisabledLaneKeepingNeverDrivesTheMotorWithoutTheDriver) {
  const CaseRun r = RunCase("paper_case1_straight", {"lks.enabled=false"});
  for (const auto& t : r.rows) {
    EXPECT_NE(t.mode, Mode::kLaneKeep);
    if (!t.driver_operating) {
      EXPECT_EQ(t.motor_voltage_v, 0.0) << t.time_s;
    }
  }
}

// Bitwise determinism of the whole coupled model.
TEST(PaperCases, CoupledRunIsBitwiseDeterministic) {
  const CaseRun a = RunCase("hil_case2"), b = RunCase("hil_case2");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].vehicle.y_m, b.rows[i].vehicle.y_m);
    ASSERT_EQ(a.rows[i].eps.motor_current_a, b.rows[i].eps.motor_current_a);
    ASSERT_EQ(a.rows[i].mode, b.rows[i].mode);
  }
}

// The bench's accuracy criterion for the coupled model: max lateral offset
// error against a 10x finer step under 1 cm.
TEST(PaperCases, CoupledModelConvergesToFinerStep) {
  for (const char* name : kPaperCases) {
    const Scenario sc = LoadScenario(name);
    std::vector<double> coarse, fine;
    RunScenario(sc, [&](const Telemetry& t) { coarse.push_back(t.lateral_offset_m); });
    RunScenario(sc, [&](const Telemetry& t) { fine.push_back(t.lateral_offset_m); }, sc.params.dt_s / 10);
    ASSERT_EQ(coarse.size(), fine.size());
    double err = 0;
    for (size_t i = 0; i < coarse.size(); ++i) err = std::max(err, std::fabs(coarse[i] - fine[i]));
    EXPECT_LT(err, 0.01) << name;
  }
}

}  // namespace
}  // namespace lksim
