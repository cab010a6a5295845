#pragma once
// Lane keeping across the envelope (issue: speeds 10-130 km/h, straights and
// curves up to 3 m/s^2, mu 0.6-1.0, driver pushes up to +-3.5 N m for up to
// 1.5 s): one case as a scenario, run, and judged by the criterion below.
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "smoothness.h"

namespace lksim::test {

struct EnvelopeCase {
  double speed_kmh = 72;
  double curve_accel_mps2 = 0;  // the arc's v^2 / R, signed: positive turns left; 0 a straight
  double friction = 1.0;
  double push_nm = 0;           // the driver's torque (positive steers left)...
  double push_s = 0;            // ...held this long (0.1 s ramps either side)
  std::vector<std::string> sets;  // more --set overrides ("lks.shaped.recovery=true")
  std::string Describe() const;
  std::vector<std::string> Sets() const;  // --set overrides of paper_case1_straight
};

// What the run showed, and whether it passes; `why` says what failed.
struct EnvelopeResult {
  bool finite = true;
  bool false_hands_on = false;   // the detector read a driver more than the hold time after Th returned to 0
  double excursion_m = 0;        // after the release: how far a wheel got past the lane boundary (<= 0: never past)
  double allowed_m = 0;          // what physics allows (EnvelopeAllowance)
  bool back_in_lane = false;     // after the excursion, all wheels inside again, and stayed inside to the end
  double final_offset_m = 0, final_lateral_speed_mps = 0;
  Smoothness smoothness;         // of lane keeping after the release (smoothness.h)
  bool pass = false;
  std::string why;
  // The same verdict against the fair bound (FairAllowance) in place of
  // allowed_m: what an ideal system achieves, not this controller's latency.
  double fair_allowed_m = 0;
  bool fair_pass = false;
  std::string fair_why;
};

EnvelopeResult RunEnvelopeCase(const EnvelopeCase& c);

// How far past the line an ideal system lets the car go after a release at
// `release_s` toward `side` (+1 left): the free car (lane keeping off) runs
// on for the hands-off hold plus a fixed 0.3 s; then the system holds the
// road's curvature and adds R79's 3 m/s^2 (less where the friction the curve
// leaves is less, or where the EPS's motor cannot hold the wheels further:
// steering_authority.h) against the outward speed; plus Euro NCAP's 0.3 m.
// It does not grow with the controller's own latency.
double FairAllowance(const Scenario& sc, double release_s, double side);

// How far a car moving out at v (its acceleration outward a) goes before an
// ideal system that may change the lateral acceleration at `jerk_mps3` up
// to `max_accel_mps2` has stopped it, m (a time-optimal profile, stepped).
double IdealStopDistance(double v_mps, double a_mps2, double jerk_mps3, double max_accel_mps2);

}  // namespace lksim::test
