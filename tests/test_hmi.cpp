// UN R79's warning signals (sim/lks/hmi.h): the rules on hand-written
// sequences, and the real binary on the S-bends scenario with several
// interventions, checked from its CSV.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lks/hmi.h"
#include "test_helpers.h"

namespace lksim {
namespace {

constexpr double kDt = 0.01;

struct Trace {
  std::vector<bool> optical, acoustic;
};

// Feeds UpdateHmi a sequence of (duration, intervening, driver) stretches.
Trace Feed(const HmiParams& p, const std::vector<std::tuple<double, bool, bool>>& stretches) {
  HmiState h;
  Trace tr;
  for (const auto& [seconds, intervening, driver] : stretches)
    for (long k = 0; k < std::lround(seconds / kDt); ++k) {
      UpdateHmi(p, h, intervening, driver, kDt);
      tr.optical.push_back(h.optical);
      tr.acoustic.push_back(h.acoustic);
    }
  return tr;
}

long CountOn(const std::vector<bool>& v, size_t from, size_t to) {
  long n = 0;
  for (size_t i = from; i < to && i < v.size(); ++i) n += v[i];
  return n;
}

TEST(Hmi, OpticalLastsAtLeastASecond) {
  const HmiParams p;
  // A 0.3 s intervention: optical for exactly 1.0 s (100 ticks), no sound.
  const Trace a = Feed(p, {{1, false, false}, {0.3, true, false}, {3, false, false}});
  EXPECT_EQ(CountOn(a.optical, 0, a.optical.size()), 100);
  EXPECT_FALSE(a.optical[99]);
  EXPECT_TRUE(a.optical[100]) << "on from the intervention's first tick";
  EXPECT_EQ(CountOn(a.acoustic, 0, a.acoustic.size()), 0);
  // A 2.5 s one: optical for its 2.5 s.
  const Trace b = Feed(p, {{0.5, false, false}, {2.5, true, false}, {3, false, false}});
  EXPECT_EQ(CountOn(b.optical, 0, b.optical.size()), 250);
}

TEST(Hmi, RepeatsWithoutTheDriverSound) {
  const HmiParams p;  // 180 s window
  // Second intervention 50 s after the first: acoustic for all of its 2 s.
  const Trace repeat = Feed(p, {{2, true, false}, {48, false, false}, {2, true, false}, {2, false, false}});
  EXPECT_EQ(CountOn(repeat.acoustic, 0, 5000), 0);
  EXPECT_EQ(CountOn(repeat.acoustic, 5000, 5200), 200);
  EXPECT_EQ(CountOn(repeat.acoustic, 5200, repeat.acoustic.size()), 0);
  // 190 s after: outside the window, no sound.
  const Trace late = Feed(p, {{2, true, false}, {188, false, false}, {2, true, false}});
  EXPECT_EQ(CountOn(late.acoustic, 0, late.acoustic.size()), 0);
  // The driver steered in between: a first again.
  const Trace steered = Feed(p, {{2, true, false}, {20, false, false}, {1, false, true}, {20, false, false},
                                 {2, true, false}});
  EXPECT_EQ(CountOn(steered.acoustic, 0, steered.acoustic.size()), 0);
  // A third after that one is a repeat of it.
  const Trace third = Feed(p, {{2, true, false}, {5, false, true}, {2, true, false}, {5, false, false},
                               {0.4, true, false}, {2, false, false}});
  EXPECT_EQ(CountOn(third.acoustic, 0, 900), 0);
  EXPECT_EQ(CountOn(third.acoustic, 900, third.acoustic.size()), 100) << "0.4 s of repeat, held to 1 s";
}

TEST(Hmi, ProlongedInterventionSoundsFromItsLimit) {
  HmiParams p;
  p.prolonged_intervention_s = 10;
  const Trace t = Feed(p, {{12, true, false}, {3, false, false}});
  // Intervening from tick 0; more than 10 s from tick 1001 (10.01 s) to its end at 12 s.
  EXPECT_EQ(CountOn(t.acoustic, 0, 1000), 0);
  EXPECT_EQ(CountOn(t.acoustic, 1000, 1200), 199);
  EXPECT_EQ(CountOn(t.acoustic, 1200, t.acoustic.size()), 0);
}

// The S-bends: five interventions (the four bends, and the correction after
// the driver's nudge at 40 s). From the CSV alone: the optical signal is on
// at every lane_keep row and each stretch of it lasts at least 1 s; the
// acoustic one is on through each intervention that began within 180 s of
// the previous one with no driver steering between (derived here from the
// mode and driver_operating columns), or from 10 s into one that lasts; and
// the summary counts the onsets of both.
TEST(Hmi, SBendsSignalEveryInterventionAndSoundTheRepeats) {
  const std::string dir = test::TempDir();
  std::string out;
  ASSERT_EQ(test::RunCommand(test::Lksim() + " run r79_s_bends --quiet --csv " + dir + "/s.csv --summary " + dir +
                                 "/s.json", &out), 0) << out;
  const test::Csv csv = test::ReadCsv(dir + "/s.csv");
  const auto& time = csv.Column("time_s");
  const auto& mode = csv.Text("mode");
  const auto& driver = csv.Column("driver_operating");
  const auto& optical = csv.Column("hmi_intervention");
  const auto& acoustic = csv.Column("hmi_acoustic");
  int interventions = 0, sounded = 0, optical_onsets = 0, acoustic_onsets = 0;
  double last_start = -1e9, start = 0, optical_from = 0;
  bool steered_since = true;
  bool expect_sound = false;
  for (size_t i = 0; i < time.size(); ++i) {
    const bool lk = mode[i] == "lane_keep", was = i > 0 && mode[i - 1] == "lane_keep";
    if (driver[i] == 1) steered_since = true;
    if (lk && !was) {
      ++interventions;
      start = time[i];
      expect_sound = !steered_since && start - last_start <= 180;
      sounded += expect_sound;
      last_start = start, steered_since = false;
    }
    if (lk) {
      EXPECT_EQ(optical[i], 1) << "t=" << time[i];
      const bool want = expect_sound || time[i] - start > 10 + 0.011;
      if (time[i] - start > 0.011 && time[i] - start < 9.99) {
        EXPECT_EQ(acoustic[i] == 1, want) << "t=" << time[i];
      }
    }
    if (optical[i] == 1 && (i == 0 || optical[i - 1] == 0)) ++optical_onsets, optical_from = time[i];
    if (optical[i] == 0 && i > 0 && optical[i - 1] == 1) {
      EXPECT_GE(time[i] - optical_from, 1.0 - 1e-9);
    }
    acoustic_onsets += acoustic[i] == 1 && (i == 0 || acoustic[i - 1] == 0);
  }
  EXPECT_EQ(interventions, 5);
  EXPECT_EQ(sounded, 3);  // the second bend, the third, the last
  const auto summary = nlohmann::json::parse(test::ReadFile(dir + "/s.json"));
  EXPECT_EQ(summary["hmi_intervention_count"], optical_onsets);
  EXPECT_EQ(summary["hmi_acoustic_count"], acoustic_onsets);
  EXPECT_EQ(acoustic_onsets, 3);
}

}  // namespace
}  // namespace lksim
