#include "scenario/profile.h"

#include <algorithm>
#include <cmath>

namespace lksim {

double Profile::At(double t) const {
  constexpr double kTwoPi = 6.28318530717958647692;
  switch (kind) {
    case Kind::kZero:
      return 0;
    case Kind::kStep:
      if (t < start_s) return 0;
      if (rise_s <= 0 || t >= start_s + rise_s) return amplitude;
      return amplitude * (t - start_s) / rise_s;
    case Kind::kRamp: {
      if (t < start_s) return 0;
      const double v = rate_per_s * (t - start_s);
      return limit > 0 ? std::clamp(v, -limit, limit) : v;
    }
    case Kind::kSine: {
      if (t < start_s) return 0;
      const double phase = frequency_hz * (t - start_s);
      if (cycles > 0 && phase >= cycles) return 0;
      return amplitude * std::sin(kTwoPi * phase);
    }
    case Kind::kTable: {
      if (table.empty()) return 0;
      if (t <= table.front().first) return table.front().second;
      if (t >= table.back().first) return table.back().second;
      const auto it = std::upper_bound(table.begin(), table.end(), t,
                                       [](double x, const auto& p) { return x < p.first; });
      const auto& [t1, v1] = *it;
      const auto& [t0, v0] = *(it - 1);
      if (t1 == t0) return v1;  // a jump: two points at one time
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  }
  return 0;
}

}  // namespace lksim
