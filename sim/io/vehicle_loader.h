#pragma once
// Loading a vehicle parameter file (JSON, assets/vehicles/) and its tyre files.
#include <string>

#include "io/json_reader.h"
#include "vehicle/vehicle_params.h"

namespace lksim {

// `patch` (an object, may be empty) overrides keys of the file before checking.
VehicleParams LoadVehicle(const std::string& path, const Json& patch = Json::object());

}  // namespace lksim
