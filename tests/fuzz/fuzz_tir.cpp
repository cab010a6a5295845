// Fuzzes the .tir reader; a file that parses is evaluated over a grid of
// loads and slips (UB or a crash in the Magic Formula shows here).
#include "io/input_error.h"
#include "io/tir_reader.h"
#include "tyre/magic_formula.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const lksim::MfParams p = lksim::ParseTir(std::string(reinterpret_cast<const char*>(data), size), "fuzz.tir");
    for (double fz : {0.0, 500.0, 4000.0, 12000.0})
      for (double a : {-0.3, 0.0, 0.05})
        for (double k : {-0.5, 0.0, 0.1}) {
          lksim::MfInput in;
          in.fz_n = fz;
          in.alpha_rad = a;
          in.kappa = k;
          in.vx_mps = 10;
          (void)lksim::MfSteadyState(p, in);
        }
    (void)lksim::MfRelaxationLengths(p, 3000);
    (void)lksim::MfEffectiveRollingRadius(p, 3000);
  } catch (const lksim::InputError&) {
  }
  return 0;
}
