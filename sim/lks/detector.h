#pragma once
// Driver-operating detection on the torsion-bar torque (paper Fig. 3): above
// the threshold the driver is operating; below it, the driver still counts as
// operating until the torque has stayed below for longer than the hold time.
#include <cmath>

namespace lksim {

struct DetectorState {
  bool operating = false;
  double below_for_s = 1e9;  // time the torque has been below the threshold
};

inline void UpdateDetector(DetectorState& d, double torsion_bar_nm, double threshold_nm, double hold_s,
                           double dt_s) {
  if (std::fabs(torsion_bar_nm) > threshold_nm) {
    d.below_for_s = 0;
    d.operating = true;
  } else {
    d.below_for_s += dt_s;
    // "More than the hold time": 1 ns slack so that sums of dt that should
    // equal the hold exactly do not flip on rounding.
    d.operating = d.below_for_s <= hold_s + 1e-9;
  }
}

}  // namespace lksim
