#pragma once
// Loading an EPS parameter file (JSON, assets/eps/).
#include <string>

#include "eps/eps_params.h"
#include "io/json_reader.h"

namespace lksim {

// `patch` (an object, may be empty) overrides keys of the file before checking.
EpsParams LoadEps(const std::string& path, const Json& patch = Json::object());

}  // namespace lksim
