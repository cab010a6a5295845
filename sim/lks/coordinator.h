#pragma once
// The coordinator (paper Fig. 2): the driver always wins; hands off and TLC
// under the threshold starts lane keeping; lane keeping then ends by the
// release rule (lks_params.h): the paper's (TLC back above the threshold), or
// the default "settled" one; otherwise standby, motor off. Letting go itself
// is a ramp of the motor (lane_keeping.h), still in lane_keep.
#include <cmath>

#include "lks/lks_params.h"

namespace lksim {

// kExternal: the motor voltage comes from the caller (Python's
// Simulation.step(motor_voltage_v=...)) in place of lane keeping.
enum class Mode { kStandby = 0, kAssist = 1, kLaneKeep = 2, kExternal = 3 };

inline const char* ModeName(Mode m) {
  switch (m) {
    case Mode::kAssist: return "assist";
    case Mode::kLaneKeep: return "lane_keep";
    case Mode::kStandby: return "standby";
    case Mode::kExternal: return "external";
  }
  return "standby";
}

// What the "settled" rule looks at.
struct ReleaseView {
  double lateral_offset_m = 0;    // CG from the lane centre
  double heading_error_rad = 0;
  double lateral_speed_mps = 0;   // across the lane
  double target_angle_rad = 0;    // the steering the controller asks for now
  double tlc_wheels_straight_s = 0;  // TLC if the wheel went back to the centre (settled: the whole horizon)
};

inline bool Settled(const LksParams& p, const ReleaseView& r) {
  return std::fabs(r.lateral_offset_m) < p.release_offset_m &&
         std::fabs(r.heading_error_rad) < p.release_heading_rad &&
         std::fabs(r.lateral_speed_mps) < p.release_lateral_speed_mps &&
         std::fabs(r.target_angle_rad) < p.release_steering_rad && r.tlc_wheels_straight_s >= p.tlc_horizon_s;
}

inline Mode DecideMode(const LksParams& p, Mode previous, bool driver_operating, double tlc_s, const ReleaseView& r) {
  if (driver_operating) return Mode::kAssist;
  if (!p.enabled) return Mode::kStandby;
  if (tlc_s < p.tlc_threshold_s) return Mode::kLaneKeep;
  if (previous == Mode::kLaneKeep && p.release_rule == ReleaseRule::kSettled && !Settled(p, r))
    return Mode::kLaneKeep;
  return Mode::kStandby;
}

}  // namespace lksim
