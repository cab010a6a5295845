#pragma once
// The JSON summary of a run (keys documented in docs/scenario-format.md).
#include <nlohmann/json.hpp>

#include "run/summary.h"
#include "scenario/scenario.h"

namespace lksim {

nlohmann::json SummaryToJson(const Scenario& sc, const Summary& s);

}  // namespace lksim
