// Fuzzes the vehicle-model loader: assimp parses an OBJ, and our validation
// (wheel nodes, finite vertices, non-empty meshes) must reject bad ones cleanly.
#include <stdexcept>

#include "fuzz_common.h"
#include "render/vehicle_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = lksim::fuzz::WriteInput(data, size, ".obj");
  const std::array<lksim::Vec3f, 4> hubs = {lksim::Vec3f(1, 0.7f, 0.3f), lksim::Vec3f(1, -0.7f, 0.3f),
                                            lksim::Vec3f(-1.5f, 0.7f, 0.3f), lksim::Vec3f(-1.5f, -0.7f, 0.3f)};
  try {
    (void)lksim::LoadVehicleModel(path, hubs);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
