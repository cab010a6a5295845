// vehicle.initial_trim through the binary: a car that starts on an arc in
// its steady cornering is already where a long run on the same arc settles
// (the oracle: lksim itself, started straight and run for 40 s), and holds
// the lane from the first tick; on a straight start both trims give the same
// run, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_helpers.h"

namespace lksim {
namespace {

std::string ArcRun(const std::string& dir, const std::string& trim, double kmh, double radius_m) {
  const std::string csv = dir + "/" + trim + ".csv";
  std::string out;
  const std::string cmd = test::Lksim() + " run paper_case1_straight --quiet --set vehicle.speed_kmh=" +
                          std::to_string(kmh) + " --set duration_s=40 --set 'driver.torque_nm=[[0,0]]'" +
                          " --set 'road.segments=[{\"type\":\"arc\",\"length_m\":3000,\"radius_m\":" +
                          std::to_string(radius_m) + "}]' --set vehicle.initial_trim=" + trim + " --csv " + csv +
                          " --summary " + dir + "/" + trim + ".json";
  EXPECT_EQ(test::RunCommand(cmd, &out), 0) << out;
  return csv;
}

// The start is the settled run's state to 1e-3 of each value's size (1e-3
// absolute near 0); measured: 1e-7.
TEST(InitialTrim, SteadyStartIsWhereALongRunSettles) {
  for (const auto& [kmh, radius] : {std::pair{60.0, 150.0}, std::pair{40.0, -48.0}, std::pair{100.0, 400.0}}) {
    const std::string dir = test::TempDir();
    const test::Csv steady = test::ReadCsv(ArcRun(dir, "steady", kmh, radius));
    const test::Csv straight = test::ReadCsv(ArcRun(dir, "straight", kmh, radius));
    for (const char* k : {"vx_mps", "vy_mps", "yaw_rate_radps", "road_wheel_angle_rad", "lateral_accel_mps2",
                          "steering_wheel_angle_rad", "motor_current_a", "wheel_speed_fl_radps", "wheel_speed_rr_radps",
                          "fz_fl_n", "fz_rr_n", "slip_angle_fl_rad", "slip_angle_rr_rad", "slip_ratio_fl"}) {
      const double start = steady.Column(k).front(), settled = straight.Column(k).back();
      EXPECT_NEAR(start, settled, 1e-3 * std::max(std::fabs(settled), 1.0)) << k << " at " << kmh << " km/h, R " << radius;
    }
    // Hands off, lane keeping holds it from the first sample, within 5 mm of
    // the centre (measured: 0.15 mm); started straight the car first runs
    // wide, by 0.3-1 m.
    EXPECT_EQ(steady.Text("mode").front(), "lane_keep");
    double steady_worst = 0, straight_worst = 0;
    for (double e : steady.Column("lateral_offset_m")) steady_worst = std::max(steady_worst, std::fabs(e));
    for (double e : straight.Column("lateral_offset_m")) straight_worst = std::max(straight_worst, std::fabs(e));
    EXPECT_LT(steady_worst, 0.005) << kmh << " km/h, R " << radius;
    EXPECT_GT(straight_worst, 0.1) << kmh << " km/h, R " << radius;
  }
}

// A ring of R 47.75 m (300 m round, esmini's circle_300m's size) in an
// OpenDRIVE file, driven hands off at 40 km/h from its driving lane: with
// the default steady start no wheel leaves the lane (measured: 0.92 m
// inside at worst); started straight the car first runs off it.
TEST(InitialTrim, HandsOffRoundARingFromAnOpenDriveFile) {
  const std::string dir = test::TempDir();
  {
    std::ofstream xodr(dir + "/ring.xodr");
    xodr << R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenDRIVE>
  <header revMajor="1" revMinor="6" name="ring R 47.75 m" version="1.0"/>
  <road name="ring" length="300" id="1" junction="-1">
    <planView>
      <geometry s="0" x="0" y="0" hdg="0" length="300">
        <arc curvature="0.020943951023931956"/>
      </geometry>
    </planView>
    <lanes>
      <laneSection s="0">
        <center><lane id="0" type="none" level="false"><roadMark sOffset="0" type="solid" width="0.12"/></lane></center>
        <right>
          <lane id="-1" type="driving" level="false">
            <width sOffset="0" a="3.5" b="0" c="0" d="0"/>
            <roadMark sOffset="0" type="solid" width="0.12"/>
          </lane>
        </right>
      </laneSection>
    </lanes>
  </road>
</OpenDRIVE>
)";
    std::ofstream json(dir + "/ring.json");
    json << R"({"duration_s": 25, "dt_s": 0.005,
      "vehicle": {"file": ")" << LKSIM_SOURCE_DIR << R"(/assets/vehicles/compact_car.json", "speed_kmh": 40},
      "road": {"friction": 1.0, "file": "ring.xodr", "road_id": "1", "lane_id": -1},
      "driver": {"torque_nm": [[0, 0]]}})";
  }
  auto worst_margin = [&](const std::string& sets) {
    std::string out;
    EXPECT_EQ(test::RunCommand(test::Lksim() + " run " + dir + "/ring.json --quiet" + sets + " --csv " + dir +
                                   "/r.csv --summary " + dir + "/r.json",
                               &out),
              0)
        << out;
    const test::Csv csv = test::ReadCsv(dir + "/r.csv");
    double worst = 1e9;
    for (double m : csv.Column("edge_margin_m")) worst = std::min(worst, m);
    return worst;
  };
  EXPECT_GT(worst_margin(""), 0.5);
  // Started straight, the comfort law alone leaves the lane (the issue's
  // 0.53 m); the recovery sees that coming and steers at the EPS's limits
  // (measured 0.50 m inside at worst).
  EXPECT_LT(worst_margin(" --set vehicle.initial_trim=straight --set lks.shaped.recovery=false"), 0.0);
  EXPECT_GT(worst_margin(" --set vehicle.initial_trim=straight"), 0.0);
}

// Hands off through any curve the EPS can hold: on arcs 10 % wider than the
// tightest the motor's torque holds at each speed (docs/model.md, the
// authority limit's table, from SteadyCornering.HandsOffAuthorityRadius),
// started steady, no wheel leaves the lane and the car stays within 0.1 m
// of the centre (measured: 24 mm at 100 km/h, under 10 mm below).
TEST(InitialTrim, HandsOffThroughEveryCurveTheEpsCanHold) {
  for (const auto& [kmh, tightest] : {std::pair{20.0, 19.9}, std::pair{40.0, 28.0}, std::pair{60.0, 42.2},
                                       std::pair{80.0, 64.6}, std::pair{100.0, 96.6}}) {
    const std::string dir = test::TempDir();
    const test::Csv run = test::ReadCsv(ArcRun(dir, "steady", kmh, 1.1 * tightest));
    double offset = 0, margin = 1e9;
    for (double e : run.Column("lateral_offset_m")) offset = std::max(offset, std::fabs(e));
    for (double m : run.Column("edge_margin_m")) margin = std::min(margin, m);
    EXPECT_GT(margin, 0) << kmh << " km/h";
    EXPECT_LT(offset, 0.1) << kmh << " km/h";
  }
}

TEST(InitialTrim, StraightStartIsTheSameEitherWay) {
  const std::string dir = test::TempDir();
  std::string out;
  for (const char* trim : {"steady", "straight"})
    ASSERT_EQ(test::RunCommand(test::Lksim() + " run paper_case2_curve --quiet --set vehicle.initial_trim=" + trim +
                                   " --csv " + dir + "/" + trim + ".csv --summary " + dir + "/" + trim + ".json",
                               &out),
              0)
        << out;
  EXPECT_EQ(test::ReadFile(dir + "/steady.csv"), test::ReadFile(dir + "/straight.csv"));
}

TEST(InitialTrim, AnUnknownTrimIsRefused) {
  std::string out;
  EXPECT_EQ(test::RunCommand(test::Lksim() + " run --quiet --set vehicle.initial_trim=bent --csv /dev/null", &out), 2);
  EXPECT_NE(out.find("initial_trim"), std::string::npos) << out;
}

}  // namespace
}  // namespace lksim
