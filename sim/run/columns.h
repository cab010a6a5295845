#pragma once
// The CSV trace's columns: name (with unit) and how to read it from Telemetry.
// One table, shared by `lksim run`, the window's --log and the tests; each
// column is documented in docs/csv-columns.md.

#include <string>
#include <vector>

#include "simulation.h"

namespace lksim {

struct Column {
  std::string name;
  double (*value)(const Telemetry&);
  const char* (*text)(const Telemetry&) = nullptr;  // set for text columns (mode)
};

const std::vector<Column>& TelemetryColumns();

}  // namespace lksim
