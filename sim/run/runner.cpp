#include "run/runner.h"

#include <cmath>

namespace lksim {

Summary RunScenario(const Scenario& sc, const TelemetrySink& sink, double dt_override_s) {
  Params p = sc.params;
  int every = sc.OutputEverySteps();
  if (dt_override_s > 0) {
    const double ratio = p.dt_s / dt_override_s;
    every = std::max(1, static_cast<int>(std::lround(every * ratio)));
    p.control_every_steps = std::max(1, static_cast<int>(std::lround(p.control_every_steps * ratio)));
    p.dt_s = dt_override_s;
  }
  const long total_steps = std::lround(sc.duration_s / p.dt_s);
  State s = sc.Start(p);
  Summary sum;
  sum.scenario = sc.name;
  auto emit = [&] {
    const Telemetry t = Observe(p, s);
    sum.Add(t);
    if (sink) sink(t);
  };
  emit();
  for (long k = 1; k <= total_steps; ++k) {
    Step(p, s);
    const std::string bad = FirstNonFinite(s);
    if (!bad.empty()) throw NumericalError(s.time_s, bad);
    if (k % every == 0) emit();
  }
  sum.steps = total_steps;
  return sum;
}

}  // namespace lksim
