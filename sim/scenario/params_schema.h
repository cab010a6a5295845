#pragma once
// Every scalar parameter of a scenario, in one table: its dotted path in the
// scenario file (vehicle and EPS file keys under vehicle.params. and
// eps.params.), its unit as written there, its range, default, whether it may
// change mid-run, and a one-line doc. The scenario loader, --set, Python's
// Simulation.params, the window's tuning panel, `lksim params` and the
// generated tables of docs/scenario-format.md all read this table.
//
// Values go in and out in the file's units (deg, km/h); the accessors convert
// to the SI values Params holds. Tables (driver torque, steer profiles), road
// geometry and other road users are structure, not parameters: their keys are
// in docs/scenario-format.md.

#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "scenario/scenario.h"

namespace lksim {

enum class ParamType { kNumber, kBool, kChoice };

struct ParamSpec {
  std::string path{};  // "lks.tlc_threshold_s"
  std::string unit{};  // as written in the file: "s", "N m", "deg", "km/h"; "" for none
  ParamType type = ParamType::kNumber;
  Range range{};     // kNumber: the values allowed, in `unit`
  bool required = false;  // the file must give it (no default)
  bool tunable = false;   // Runner::SetParam may change it mid-run (takes effect at the next step)
  // How the default is found when it is not one number ("speed_kmh",
  // "derived from the EPS"); "" when the default is get() of a default Scenario.
  std::string default_note{};
  std::string doc{};
  std::vector<std::string> choices{};  // kChoice: the names, by value 0, 1, ...
  std::vector<std::pair<std::string, int>> aliases{};  // kChoice: older names still read
  // The value in the file's unit (bools 0/1, choices their index), on the
  // Params it lives in; get_run/set_run instead for what the Scenario holds
  // around them (duration_s, the start pose). Without a setter: a key the
  // loader builds structure from (the road's lane width and edges), read once.
  double (*get)(const Params&) = nullptr;
  void (*set)(Params&, double) = nullptr;
  double (*get_run)(const Scenario&) = nullptr;
  void (*set_run)(Scenario&, double) = nullptr;
  // When the key is absent: the value to use instead of the present one (a
  // default that follows another key, as body_front_m follows cg_to_front_axle_m).
  double (*fallback)(const Params&) = nullptr;

  bool settable() const { return set || set_run; }
  // The file key: the path's last part.
  std::string Key() const { return path.substr(path.rfind('.') + 1); }
};

// Every parameter, in the order the docs list them.
const std::vector<ParamSpec>& ParamSchema();
// nullptr when no parameter has that path.
const ParamSpec* FindParam(const std::string& path);
// The parameter, or InputError(who, path, "unknown parameter (did you mean ...)").
const ParamSpec& ParamOrThrow(const std::string& path, const std::string& who);

// A parameter's value in a scenario, and setting it (unchecked: the loader
// and Runner::SetParam check first).
double ParamGet(const ParamSpec& p, const Scenario& sc);
void ParamSet(const ParamSpec& p, Scenario& sc, double value);
// The one default value, in the file's unit; none when the parameter is
// required or its default depends on other keys (default_note says how).
std::optional<double> ParamDefault(const ParamSpec& p);
// A value as the file writes it: 3.5, true, "shaped".
std::string ParamValueText(const ParamSpec& p, double value);
// "\"shaped\" or \"preview_pid\""
std::string ChoiceNames(const ParamSpec& p);
// A choice's value by name (aliases too), or -1.
int ChoiceIndex(const ParamSpec& p, const std::string& name);
// "" when `value` is allowed for p, else why not ("out of range: ...",
// "expected true or false", "expected \"shaped\" or \"preview_pid\"").
std::string ParamValueProblem(const ParamSpec& p, double value);

// A cross-check between parameters that failed: the path to blame, and why.
struct ParamProblem {
  std::string path;
  std::string reason;
};
// The checks no single range can make (tlc_horizon_s >= tlc_threshold_s, the
// jerk limits in order, a vehicle a car can be).
std::optional<ParamProblem> ValidateParams(const Params& p);
std::optional<ParamProblem> ValidateVehicle(const VehicleParams& v);

// The table as `lksim params --json` prints it: a list of objects with path,
// unit, default (null when required or derived), min, max (null when
// unbounded), min_exclusive, max_exclusive, tunable, doc, type, required,
// default_note, and choices for a choice.
std::string ParamSchemaJson(bool only_tunable = false);
// A Markdown table of the parameters whose path starts with `prefix` (the
// prefix left off the key column), as docs/scenario-format.md holds it.
std::string ParamTableMarkdown(const std::string& prefix);

}  // namespace lksim
