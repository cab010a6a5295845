// `lksim bench`: real-time factor and accuracy of the shipped scenarios.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "io/scenario_loader.h"
#include "io/text_source.h"
#include "run/runner.h"

namespace lksim {
namespace {

const char* kHelp = R"(usage: lksim bench [SCENARIO]... [--repeat N] [--set PATH=VALUE]...

For each scenario (default: every shipped one) prints JSON with
  real_time_factor   simulated seconds per wall-clock second, median of N runs
                     (default 5), single thread, no output written
  max_lateral_position_error_m
                     max |y - y_ref| over the output samples, where y_ref is the
                     same scenario at a 10x finer step
)";

std::vector<double> LateralTrace(const Scenario& sc, double dt) {
  std::vector<double> y;
  RunScenario(sc, [&](const Telemetry& t) { y.push_back(t.vehicle.y_m); }, dt);
  return y;
}

}  // namespace

int CmdBench(const Args& args) {
  const CliArgs a(args, {"--repeat", "--set"}, {"--help"});
  if (a.Has("--help")) {
    std::cout << kHelp;
    return 0;
  }
  const long repeat = a.Integer("--repeat", 5);
  if (repeat < 1 || repeat > 1000) throw UsageError{"--repeat must be 1..1000"};
  std::vector<std::string> paths = a.positionals();
  if (paths.empty()) paths = EmbeddedScenarioPaths();
  nlohmann::json out = nlohmann::json::array();
  for (const auto& path : paths) {
    const Scenario sc = LoadScenario(path, a.Values("--set"));
    std::vector<double> rtf;
    for (long k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      RunScenario(sc, nullptr);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rtf.push_back(sc.duration_s / std::max(wall, 1e-9));
    }
    std::sort(rtf.begin(), rtf.end());
    const auto y = LateralTrace(sc, sc.params.dt_s);
    const auto y_ref = LateralTrace(sc, sc.params.dt_s / 10);
    double err = 0;
    for (size_t i = 0; i < std::min(y.size(), y_ref.size()); ++i) err = std::max(err, std::fabs(y[i] - y_ref[i]));
    out.push_back({{"scenario", sc.name},
                   {"dt_s", sc.params.dt_s},
                   {"duration_s", sc.duration_s},
                   {"repeat", repeat},
                   {"real_time_factor", rtf[rtf.size() / 2]},
                   {"real_time_factor_min", rtf.front()},
                   {"real_time_factor_max", rtf.back()},
                   {"max_lateral_position_error_m", err}});
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

int CmdList(const Args& args) {
  const CliArgs a(args, {}, {"--help"});
  if (a.Has("--help")) {
    std::cout << "usage: lksim list\n\nPrints the shipped scenarios, one per line: name and description.\n";
    return 0;
  }
  for (const auto& path : EmbeddedScenarioPaths()) {
    const Scenario sc = LoadScenario(path);
    std::cout << sc.name << "\t" << sc.description << "\n";
  }
  return 0;
}

}  // namespace lksim
