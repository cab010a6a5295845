// `lksim bench`: real-time factor and accuracy of the shipped scenarios.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "gfx_loader.h"
#include "io/scenario_loader.h"
#include "io/text_source.h"
#include "run/runner.h"

namespace lksim {
namespace {

const char* kHelp = R"(usage: lksim bench [SCENARIO]... [--repeat N] [--set PATH=VALUE]...
       lksim bench --render [SCENARIO] [--no-export] [--frames-timed N]

--render: offscreen frames per second at 1280x720 with the HUD, for the
render alone (scene, HUD, readback; median of 150 frames) and for the whole
30 fps video export of the scenario (default paper_case1_straight);
render_only_cpu_ms_per_frame is the process's CPU time a frame, all threads.
--no-export: the render-only figures alone; --frames-timed N (default 150).

For each scenario (default: every shipped one) prints JSON with
  plant_real_time_factor
                     simulated seconds per wall-clock second of the stepping
                     alone (plant, controllers), median of N runs (default 5)
  real_time_factor   the same for a whole run with telemetry at the output rate
                     (what lksim run does, less the file), single thread
  max_lateral_position_error_m, max_lateral_offset_error_m
                     max |y - y_ref| and max |offset - offset_ref| over the
                     output samples, the reference being the same scenario at a
                     10x finer step
)";

// Max |a - b| of the lateral position y and of the lateral offset from the
// lane centre, between the scenario at dt and at dt/10.
std::pair<double, double> AccuracyAgainstFinerStep(const Scenario& sc) {
  std::vector<std::pair<double, double>> coarse, fine;
  RunScenario(sc, [&](const Telemetry& t) { coarse.emplace_back(t.vehicle.y_m, t.lateral_offset_m); });
  RunScenario(sc, [&](const Telemetry& t) { fine.emplace_back(t.vehicle.y_m, t.lateral_offset_m); }, sc.params.dt_s / 10);
  double ey = 0, ee = 0;
  for (size_t i = 0; i < std::min(coarse.size(), fine.size()); ++i) {
    ey = std::max(ey, std::fabs(coarse[i].first - fine[i].first));
    ee = std::max(ee, std::fabs(coarse[i].second - fine[i].second));
  }
  return {ey, ee};
}

}  // namespace

int CmdBench(const Args& args) {
  const CliArgs a(args, {"--repeat", "--set", "--frames-timed"}, {"--help", "--render", "--no-export"});
  if (a.Has("--help")) {
    std::cout << kHelp;
    return 0;
  }
  if (a.Has("--render")) return Gfx().render_bench(args);
  const long repeat = a.Integer("--repeat", 5);
  if (repeat < 1 || repeat > 1000) throw UsageError{"--repeat must be 1..1000"};
  std::vector<std::string> paths = a.positionals();
  if (paths.empty()) paths = EmbeddedScenarioPaths();
  nlohmann::json out = nlohmann::json::array();
  for (const auto& path : paths) {
    const Scenario sc = LoadScenario(path, a.Values("--set"));
    // The run: what `lksim run` does, telemetry at the output rate (no file).
    std::vector<double> rtf, plant;
    for (long k = 0; k < repeat; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      RunScenario(sc, nullptr);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rtf.push_back(sc.duration_s / std::max(wall, 1e-9));
    }
    // The plant alone: the integration steps (and the controllers in them),
    // no telemetry; the runner checks every state, as every run does.
    for (long k = 0; k < repeat; ++k) {
      Runner runner(sc);
      const long steps = std::lround(sc.duration_s / runner.params().dt_s);
      const auto t0 = std::chrono::steady_clock::now();
      for (long i = 0; i < steps; ++i) runner.Step();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      plant.push_back(sc.duration_s / std::max(wall, 1e-9));
    }
    std::sort(rtf.begin(), rtf.end());
    std::sort(plant.begin(), plant.end());
    const auto [err, offset_err] = AccuracyAgainstFinerStep(sc);
    out.push_back({{"scenario", sc.name},
                   {"dt_s", sc.params.dt_s},
                   {"duration_s", sc.duration_s},
                   {"repeat", repeat},
                   {"plant_real_time_factor", plant[plant.size() / 2]},
                   {"real_time_factor", rtf[rtf.size() / 2]},
                   {"real_time_factor_min", rtf.front()},
                   {"real_time_factor_max", rtf.back()},
                   {"coupled_eps_model", sc.params.steering == SteeringInput::kDriverTorque},
                   {"max_lateral_position_error_m", err},
                   {"max_lateral_offset_error_m", offset_err}});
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
  // The name and description only: no vehicle or tyre is loaded to list them.
  for (const auto& path : EmbeddedScenarioPaths()) {
    const SourceText src = ReadSource(path);
    const nlohmann::json doc = nlohmann::json::parse(src.text, nullptr, false);
    const std::string stem = std::filesystem::path(path).stem().string();
    std::string name = stem, description;
    if (doc.is_object()) {
      if (doc.contains("name") && doc["name"].is_string()) name = doc["name"].get<std::string>();
      if (doc.contains("description") && doc["description"].is_string()) description = doc["description"].get<std::string>();
    }
    std::cout << name << "\t" << description << "\n";
  }
  return 0;
}

}  // namespace lksim
