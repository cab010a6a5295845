#pragma once
// Conventional power assist: the boost curve from torsion-bar torque to assist
// torque at the column (dead band, a gain that falls with speed, saturation).
#include <algorithm>
#include <cmath>

#include "eps/eps_params.h"

namespace lksim {

inline double BoostCurve(const AssistParams& a, double torsion_bar_nm, double speed_mps) {
  const double excess = std::fabs(torsion_bar_nm) - a.deadband_nm;
  if (excess <= 0) return 0;
  const double gain = a.gain_standstill / (1.0 + std::fabs(speed_mps) * 3.6 / a.gain_halving_speed_kmh);
  return std::copysign(std::min(gain * excess, a.max_assist_nm), torsion_bar_nm);
}

}  // namespace lksim
