// Fuzzes the vehicle and EPS parameter files: the first byte picks which.
#include "fuzz_common.h"
#include "io/eps_loader.h"
#include "io/input_error.h"
#include "io/vehicle_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string path = lksim::fuzz::WriteInput(data + 1, size - 1, ".json");
  try {
    if (data[0] & 1) (void)lksim::LoadEps(path);
    else (void)lksim::LoadVehicle(path);
  } catch (const lksim::InputError&) {
  }
  return 0;
}
