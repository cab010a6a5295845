#pragma once
// The one stepping loop. Every front end (lksim run, render, bench, sweep,
// the window, the tests) steps a scenario through a Runner: it advances the
// state, checks it after every step, and says when an output sample is due.
// A state that turns non-finite is never kept: Step() throws NumericalError
// and the runner still holds the last finite state.

#include <functional>
#include <stdexcept>
#include <string>

#include "run/summary.h"
#include "scenario/scenario.h"

namespace lksim {

// Thrown when the state turns NaN or infinite; what() names time and variable.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(double at_time_s, const std::string& what_variable)
      : std::runtime_error("state became non-finite at t = " + std::to_string(at_time_s) +
                           " s: " + what_variable),
        time_s(at_time_s), variable(what_variable) {}
  double time_s;
  std::string variable;
};

class Runner {
 public:
  // Starts at `start`, with an output sample every `output_every_steps`.
  Runner(Params params, State start, int output_every_steps);
  // A scenario's run: its start state; `dt_override_s` > 0 runs with another
  // step (convergence checks), keeping the controller and output times.
  explicit Runner(const Scenario& sc, double dt_override_s = 0);

  // One integration step. Throws NumericalError (and keeps the previous
  // state) if the new state is not finite.
  void Step(const Inputs& in = {});
  // Steps until time_s (within rounding), or the end of a road that ends;
  // the sink sees each output sample.
  void StepUntil(double time_s, const std::function<void(const Telemetry&)>& sink = nullptr);
  // True when the state just reached is an output sample.
  bool AtOutputSample() const { return state_.step_index % output_every_ == 0; }
  Telemetry Observe(const Inputs& in = {}) const { return lksim::Observe(params_, state_, in); }
  // True once the car's CG has passed the end of a road that ends (a file's
  // last road, or where its lane ends); the run must stop there.
  bool AtRoadEnd() const { return params_.road.ends() && state_.station_m >= params_.road.length_m(); }
  // "the road ends at t = 12.3 s: road '3' has no successor"
  std::string RoadEndMessage() const;

  const State& state() const { return state_; }
  void Restore(const State& s) { state_ = s; }  // rewind, restart
  const Params& params() const { return params_; }
  // Live tuning, through the parameter schema (scenario/params_schema.h):
  // `path` as in the scenario file ("lks.tlc_threshold_s"), `value` in its
  // unit there (bools 0/1, choices their index). Takes effect at the next
  // step. Throws InputError("params", path, why) for an unknown path, one that
  // is not tunable live, a value out of range, or one that fails the
  // cross-checks; the parameters are then unchanged.
  void SetParam(const std::string& path, double value);
  // The value SetParam would have set, in the same unit.
  double GetParam(const std::string& path) const;
  // Back to a whole set of parameters taken from a runner (a snapshot, the
  // scenario's own at a reset).
  void RestoreParams(const Params& p) { params_ = p; }
  int output_every_steps() const { return output_every_; }

 private:
  Params params_;
  State state_;
  int output_every_;
};

using TelemetrySink = std::function<void(const Telemetry&)>;

// Runs a scenario from t = 0 to its duration through a Runner. The sink sees
// the t = 0 sample first, then one every OutputEverySteps(). At the end of a
// road that ends, the run stops early (with the sample there) and the
// summary's end_reason says why.
Summary RunScenario(const Scenario& sc, const TelemetrySink& sink, double dt_override_s = 0);

}  // namespace lksim
