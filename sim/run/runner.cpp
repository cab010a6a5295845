#include "run/runner.h"

#include <cmath>
#include <cstdio>

#include "io/input_error.h"
#include "scenario/params_schema.h"

namespace lksim {
namespace {

// The scenario's parameters at another step, controllers and outputs at
// their own rates; returns the output spacing in steps.
int Retime(Params& p, int every, double dt_s) {
  if (!(dt_s > 0)) return every;
  const double ratio = p.dt_s / dt_s;
  p.control_every_steps = std::max(1, static_cast<int>(std::lround(p.control_every_steps * ratio)));
  p.dt_s = dt_s;
  return std::max(1, static_cast<int>(std::lround(every * ratio)));
}

Params RetimedParams(const Scenario& sc, double dt_s, int* every) {
  Params p = sc.params;
  *every = Retime(p, sc.OutputEverySteps(), dt_s);
  return p;
}

}  // namespace

void Runner::SetParam(const std::string& path, double value) {
  const ParamSpec& p = ParamOrThrow(path, "params");
  if (!p.tunable || !p.set)
    throw InputError("params", 0, path, "not tunable live: it shapes the run from its start (set it in the scenario or with --set)");
  if (const std::string problem = ParamValueProblem(p, value); !problem.empty())
    throw InputError("params", 0, path, problem);
  // Checked on a copy, so a value the cross-checks refuse changes nothing.
  Params changed = params_;
  p.set(changed, value);
  if (const auto problem = ValidateParams(changed)) throw InputError("params", 0, problem->path, problem->reason);
  params_ = std::move(changed);
}

double Runner::GetParam(const std::string& path) const {
  const ParamSpec& p = ParamOrThrow(path, "params");
  if (!p.get) throw InputError("params", 0, path, "not a value of the running simulation (it shapes the run from its start)");
  return p.get(params_);
}

Runner::Runner(Params params, State start, int output_every_steps)
    : params_(std::move(params)), state_(std::move(start)), output_every_(std::max(1, output_every_steps)) {}

Runner::Runner(const Scenario& sc, double dt_override_s) : output_every_(1) {
  params_ = RetimedParams(sc, dt_override_s, &output_every_);
  state_ = sc.Start(params_);
}

void Runner::Step(const Inputs& in) {
  State next = state_;
  lksim::Step(params_, next, in);
  const std::string bad = FirstNonFinite(next);
  if (!bad.empty()) throw NumericalError(next.time_s, bad);
  state_ = next;
}

void Runner::StepUntil(double time_s, const std::function<void(const Telemetry&)>& sink) {
  while (state_.time_s < time_s - 1e-9 && !AtRoadEnd()) {
    Step();
    if (sink && AtOutputSample()) sink(Observe());
  }
}

std::string Runner::RoadEndMessage() const {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", state_.time_s);
  return std::string("the road ends at t = ") + t + " s: " + params_.road.end_reason();
}

Summary RunScenario(const Scenario& sc, const TelemetrySink& sink, double dt_override_s) {
  Runner runner(sc, dt_override_s);
  Summary sum;
  sum.scenario = sc.name;
  auto emit = [&](const Telemetry& t) {
    sum.Add(t);
    if (sink) sink(t);
  };
  emit(runner.Observe());
  const long total_steps = std::lround(sc.duration_s / runner.params().dt_s);
  for (long k = 1; k <= total_steps; ++k) {
    runner.Step();
    const bool end = runner.AtRoadEnd();
    if (runner.AtOutputSample() || end) emit(runner.Observe());
    if (end) {
      sum.end_reason = runner.RoadEndMessage();
      sum.steps = k;
      return sum;
    }
  }
  sum.steps = total_steps;
  return sum;
}

}  // namespace lksim
