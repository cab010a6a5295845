#pragma once
// One-time warnings about input that lksim reads past (docs/opendrive.md).
#include "scenario/scenario.h"

namespace lksim {

// Prints each of the scenario's warnings to stderr, once per process.
void WarnOnce(const Scenario& sc);

}  // namespace lksim
