#pragma once
// A scenario: the simulation Params plus what a run needs around them.
// Its file format is in docs/scenario-format.md.

#include <string>

#include "simulation.h"

namespace lksim {

struct Scenario {
  std::string name;         // from the file name unless the file sets "name"
  std::string description;
  std::string source;       // the file it was read from
  double duration_s = 10;
  double output_rate_hz = 100;
  double controller_rate_hz = 100;
  double initial_speed_mps = -1;  // < 0: start at the target speed
  Params params;

  // Output every N integration steps (output_rate_hz divides 1/dt_s).
  int OutputEverySteps() const;
};

}  // namespace lksim
