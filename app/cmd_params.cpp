// `lksim params`: the parameter schema (sim/scenario/params_schema.h) as a
// table, as JSON, or as the Markdown tables of docs/scenario-format.md.
#include <algorithm>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "scenario/params_schema.h"

namespace lksim {
namespace {

const char* kHelp = R"(usage: lksim params [--json | --markdown PREFIX] [--tunable]

Every scalar parameter of a scenario: its dotted path (as in the scenario file
and --set; vehicle and EPS file keys under vehicle.params. and eps.params.),
its unit as written in the file, its default, its range, whether it can change
mid-run (the window's tuning panel, Python's Simulation.params) and what it does.
  --json             a list of objects: path, unit, default (null: required or
                     derived, see default_note), min, max (null: unbounded),
                     min_exclusive, max_exclusive, tunable, doc, type
                     (number, bool, choice), required, default_note, choices
  --markdown PREFIX  the Markdown table of the parameters under PREFIX ("" for
                     the top level, "vehicle.", "vehicle.params.", "road.",
                     "eps.params.", "lks."), as docs/scenario-format.md holds it
  --tunable          only the parameters that can change mid-run
)";

// What values the parameter takes, as the text listing says it.
std::string AllowedValues(const ParamSpec& p) {
  if (p.type == ParamType::kBool) return "true | false";
  if (p.type == ParamType::kChoice) return ChoiceNames(p);
  return RangeText(p.range);
}

}  // namespace

int CmdParams(const Args& args) {
  const CliArgs a(args, {"--markdown"}, {"--json", "--tunable", "--help"});
  if (a.Has("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (!a.positionals().empty()) throw UsageError{"unexpected argument '" + a.positionals().front() + "' (see --help)"};
  if (a.Has("--json") && a.Has("--markdown")) throw UsageError{"give --json or --markdown, not both"};
  if (a.Has("--json")) {
    std::cout << ParamSchemaJson(a.Has("--tunable"));
    return 0;
  }
  if (const auto prefix = a.Value("--markdown")) {
    std::cout << ParamTableMarkdown(*prefix);
    return 0;
  }
  size_t width = 0;
  for (const ParamSpec& p : ParamSchema()) width = std::max(width, p.path.size());
  for (const ParamSpec& p : ParamSchema()) {
    if (a.Has("--tunable") && !p.tunable) continue;
    const std::optional<double> def = ParamDefault(p);
    const std::string def_text = p.required ? "required" : def ? ParamValueText(p, *def) : p.default_note;
    std::cout << p.path << std::string(width + 2 - p.path.size(), ' ') << (p.tunable ? "live  " : "      ") << "["
              << (p.unit.empty() ? "-" : p.unit) << "] default " << def_text << "; " << AllowedValues(p) << "\n"
              << std::string(width + 8, ' ') << p.doc << "\n";
  }
  return 0;
}

}  // namespace lksim
