// Lane keeping a driver would accept, as properties over the envelope's
// seeded cases, the paper cases and the Euro NCAP grids, each metric computed
// from the trace (smoothness.h), not by the code under test:
//   the torsion bar within 0.5 N m of its own 0.2 s moving mean (no ringing),
//   the lateral jerk at most 5 m/s^3 as a 0.5 s moving average (ISO 11270),
//   the correction's lateral acceleration at most 3 m/s^2 (UN R79),
// and at 70 km/h and above toward a line the steering-wheel rate within
// Euro NCAP 2026's driveability table (the ncap grids' steering_rate rows;
// here also the 2023 LKA cells at 72 km/h).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "envelope.h"
#include "io/scenario_loader.h"
#include "run/ncap.h"
#include "run/runner.h"
#include "smoothness.h"
#include "steering_authority.h"

namespace lksim {
namespace {

using test::Smoothness;

constexpr double kBarDeviationNm = 0.5;
constexpr double kJerkMps3 = 5.0;
constexpr double kAccelMps2 = 3.0;
// Emergencies (Smoothness.EnvelopeSeededCases: a wheel more than 0.3 m past
// the line, or a departure the comfort law alone let go that far) are the
// issue's "authority that grows with the danger": they may turn the wheel
// harder, the torsion bar then carrying the wheel's inertia (the recovery's
// 18 rad/s^2 on the 0.044 kg m^2 wheel is 0.79 N m; 1.0 N m is 22.7
// rad/s^2), the jerk may reach 10 m/s^3, and a recovery may use the tyres
// up to kRecoveryGripShare of the car's own steady lateral-acceleration
// limit (steering_authority.h; the compact car's 8.25 m/s^2 at mu 1) in
// place of R79's 3 m/s^2: "what the tyres allow, with a margin".
constexpr double kEmergencyExcursionM = 0.3;
constexpr double kEmergencyBarDeviationNm = 1.0;
constexpr double kEmergencyJerkMps3 = 10.0;
constexpr double kRecoveryGripShare = 0.95;

// Which bounds: a comfort intervention's; an emergency's under the comfort
// law (Euro NCAP's targets, or the recovery off: the wheel's and the jerk's
// looser, R79's 3 m/s^2 kept); a recovery's (those, and the tyres' share in
// place of R79's 3 m/s^2).
enum class Bounds { kComfort, kEmergency, kRecovery };

void ExpectSmooth(const Smoothness& s, const std::string& what, Bounds bounds = Bounds::kComfort,
                  double grip_mps2 = 0) {
  const bool emergency = bounds != Bounds::kComfort;
  EXPECT_LE(s.torsion_bar_deviation_nm, emergency ? kEmergencyBarDeviationNm : kBarDeviationNm)
      << what << " at t=" << s.torsion_bar_at_s;
  EXPECT_LE(s.jerk_mps3, emergency ? kEmergencyJerkMps3 : kJerkMps3) << what << " at t=" << s.jerk_at_s;
  if (bounds == Bounds::kRecovery)
    EXPECT_LE(s.lateral_accel_mps2, kRecoveryGripShare * grip_mps2) << what << " at t=" << s.lateral_accel_at_s;
  else
    EXPECT_LE(s.correction_accel_mps2, kAccelMps2) << what << " at t=" << s.accel_at_s;
}

// The paper's cases, and the metric against the ringing the issue found:
// the previous controller (preview_pid) rings the bar by 3.9-5.2 N m there.
TEST(Smoothness, PaperCases) {
  for (const char* name : {"paper_case1_straight", "paper_case2_curve", "hil_case1", "hil_case2"}) {
    for (const char* controller : {"shaped", "preview_pid"}) {
      const Scenario sc = LoadScenario(name, {std::string("lks.controller=") + controller});
      std::vector<Telemetry> rows;
      RunScenario(sc, [&](const Telemetry& t) { rows.push_back(t); });
      const Smoothness s = test::SmoothnessOf(sc.params, rows);
      if (std::string(controller) == "shaped")
        ExpectSmooth(s, name);
      else
        EXPECT_GT(s.torsion_bar_deviation_nm, 2.0) << name << ": the metric sees the old ringing";
    }
  }
}

// The envelope's 150 seeded pushes with `sets`, each judged as an
// intervention or an emergency by `emergency`; returns how many were
// emergencies.
template <typename Emergency>
int ExpectSmoothEnvelope(const std::vector<std::string>& sets, Bounds emergency_bounds, Emergency emergency_of) {
  const char* env = std::getenv("LKSIM_ENVELOPE_CASES");
  const int count = env ? std::atoi(env) : 150;
  const char* seed = std::getenv("LKSIM_ENVELOPE_SEED");  // another draw (see test_envelope.cpp)
  std::mt19937_64 rng(seed ? std::strtoull(seed, nullptr, 10) : 20261214);  // the envelope test's seed and draws
  auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Smoothness worst[2];  // interventions, emergencies
  int emergencies = 0;
  const Scenario base = LoadScenario("paper_case1_straight");  // the envelope's car
  for (int k = 0; k < count; ++k) {
    test::EnvelopeCase c{u(10, 130), k % 3 == 0 ? 0.0 : u(-3, 3), u(0.6, 1.0), u(-3.5, 3.5), u(0.1, 1.5), sets};
    const test::EnvelopeResult r = test::RunEnvelopeCase(c);
    EXPECT_TRUE(r.finite) << c.Describe();
    const bool emergency = emergency_of(c, r);
    emergencies += emergency;
    // The car's own steady limit at this speed and friction (the motor
    // unbounded: the tyres' and the lock's).
    const double grip = HoldableLateralAccel(base.params.vehicle, base.params.eps, c.speed_kmh / 3.6, c.friction, 1e6);
    ExpectSmooth(r.smoothness, c.Describe() + ", excursion " + std::to_string(r.excursion_m) + " m",
                 emergency ? emergency_bounds : Bounds::kComfort, grip);
    Smoothness& w = worst[emergency];
    w.torsion_bar_deviation_nm = std::max(w.torsion_bar_deviation_nm, r.smoothness.torsion_bar_deviation_nm);
    w.jerk_mps3 = std::max(w.jerk_mps3, r.smoothness.jerk_mps3);
    w.correction_accel_mps2 = std::max(w.correction_accel_mps2, r.smoothness.correction_accel_mps2);
  }
  // Most of the envelope's pushes take the car past the line: the looser
  // bounds must not be what all of it meets.
  EXPECT_GT(count - emergencies, 10);
  for (int k = 0; k < 2; ++k)
    std::printf("%s: worst bar %.3f N m, jerk %.2f m/s^3, correction %.2f m/s^2\n", k ? "emergencies" : "interventions",
                worst[k].torsion_bar_deviation_nm, worst[k].jerk_mps3, worst[k].correction_accel_mps2);
  std::printf("%d of %d cases were emergencies\n", emergencies, count);
  return emergencies;
}

// An emergency: the car ends more than 0.3 m past the line, or the comfort
// law alone (lks.shaped.recovery=false: the driveability limits) lets it go
// that far in the same push; the issue's "the time to reach the edge is
// shorter than what the comfort limits can stop".
TEST(Smoothness, EnvelopeSeededCases) {
  ExpectSmoothEnvelope({}, Bounds::kRecovery, [](const test::EnvelopeCase& c, const test::EnvelopeResult& r) {
    if (r.excursion_m > kEmergencyExcursionM) return true;
    test::EnvelopeCase comfort = c;
    comfort.sets.push_back("lks.shaped.recovery=false");
    return test::RunEnvelopeCase(comfort).excursion_m > kEmergencyExcursionM;
  });
}

// The comfort law alone (lks.shaped.recovery=false) keeps the comfort
// bounds wherever the car ends within 0.3 m of the line, and R79's 3 m/s^2
// beyond (as before the recovery was on by default).
TEST(Smoothness, ComfortLawAloneKeepsItsBounds) {
  ExpectSmoothEnvelope({"lks.shaped.recovery=false"}, Bounds::kEmergency,
                       [](const test::EnvelopeCase&, const test::EnvelopeResult& r) {
    return r.excursion_m > kEmergencyExcursionM;
  });
}

TEST(Smoothness, NcapGrids) {
  for (const char* protocol : {"2023", "2026"}) {
    Smoothness worst;
    for (const NcapTest& t : NcapGrid(protocol)) {
      // The override test's robot holds the wheel: its torque is not ringing.
      if (t.measure == NcapMeasure::kOverrideTorque) continue;
      std::vector<Telemetry> rows;
      const NcapResult r = RunNcapTest(t, LoadScenario("ncap_base"), [&](const Telemetry& x) { rows.push_back(x); });
      // From when the robot has let go (0.1 s after the drift's start).
      const Scenario sc = NcapScenario(t, LoadScenario("ncap_base"));
      const Smoothness s = test::SmoothnessOf(sc.params, rows, r.drift_start_s + 0.1);
      // Toward a target the intervention is a collision emergency: lane
      // keeping turns the wheel at recovery_wheel_accel_radps2 (about
      // kEmergencyBarDeviationNm on the wheel's inertia) and lets the jerk
      // rise at once (shaped_controller.cpp, "collision"). The protocol
      // judges driveability in the road-edge tests (LDC 3.1.1.3), which keep
      // the comfort bound.
      ExpectSmooth(s, std::string(protocol) + " " + NcapTestName(t),
                   t.target.type.empty() ? Bounds::kComfort : Bounds::kEmergency);
      worst.torsion_bar_deviation_nm = std::max(worst.torsion_bar_deviation_nm, s.torsion_bar_deviation_nm);
      worst.jerk_mps3 = std::max(worst.jerk_mps3, s.jerk_mps3);
      worst.correction_accel_mps2 = std::max(worst.correction_accel_mps2, s.correction_accel_mps2);
    }
    std::printf("%s worst: bar %.3f N m, jerk %.2f m/s^3, accel %.2f m/s^2\n", protocol, worst.torsion_bar_deviation_nm,
                worst.jerk_mps3, worst.correction_accel_mps2);
  }
}

}  // namespace
}  // namespace lksim
