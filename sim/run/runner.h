#pragma once
// Runs a scenario from t = 0 to its duration, handing every output sample to a
// sink, and stops with a diagnostic if the state turns non-finite.

#include <functional>
#include <stdexcept>
#include <string>

#include "run/summary.h"
#include "scenario/scenario.h"

namespace lksim {

// Thrown when the state turns NaN or infinite; what() names time and variable.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(double time_s, const std::string& variable)
      : std::runtime_error("state became non-finite at t = " + std::to_string(time_s) +
                           " s: " + variable),
        time_s(time_s), variable(variable) {}
  double time_s;
  std::string variable;
};

using TelemetrySink = std::function<void(const Telemetry&)>;

// The sink sees the t = 0 sample first, then one every OutputEverySteps().
// `dt_override_s` > 0 runs with another step (convergence checks), keeping the
// output times.
Summary RunScenario(const Scenario& sc, const TelemetrySink& sink, double dt_override_s = 0);

}  // namespace lksim
