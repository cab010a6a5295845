#include "scenario/scenario.h"

#include <algorithm>
#include <cmath>

namespace lksim {

int Scenario::OutputEverySteps() const {
  return std::max(1, static_cast<int>(std::lround(1.0 / (output_rate_hz * params.dt_s))));
}

}  // namespace lksim
