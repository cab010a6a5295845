#pragma once
// The coordinator (paper Fig. 2), with the hysteresis documented in
// docs/model.md: the driver always wins; hands off and TLC under the
// threshold starts lane keeping; lane keeping then holds until the car is
// back near the lane centre, pointing along the lane, with TLC at or above
// the threshold and no steering needed (so that on a curve it does not let
// go, re-centre the wheel and start again); otherwise standby, motor off.
#include <cmath>

#include "lks/lks_params.h"

namespace lksim {

enum class Mode { kStandby = 0, kAssist = 1, kLaneKeep = 2 };

inline const char* ModeName(Mode m) {
  switch (m) {
    case Mode::kAssist: return "assist";
    case Mode::kLaneKeep: return "lane_keep";
    case Mode::kStandby: return "standby";
  }
  return "standby";
}

inline Mode DecideMode(const LksParams& p, Mode previous, bool driver_operating, double tlc_s,
                       double lateral_offset_m, double heading_error_rad, double preview_angle_rad) {
  if (driver_operating) return Mode::kAssist;
  if (!p.enabled) return Mode::kStandby;
  if (tlc_s < p.tlc_threshold_s) return Mode::kLaneKeep;
  if (previous == Mode::kLaneKeep) {
    const bool centred = std::fabs(lateral_offset_m) < p.release_offset_m &&
                         std::fabs(heading_error_rad) < p.release_heading_rad &&
                         std::fabs(preview_angle_rad) < p.release_steering_rad;
    if (!centred) return Mode::kLaneKeep;
  }
  return Mode::kStandby;
}

}  // namespace lksim
