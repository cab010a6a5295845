#pragma once
// Magic Formula 6.1/6.2 tyre parameters, as read from a TNO/ADAMS .tir file.
// All values are SI (N, m, rad, Pa) in the ISO-W axis system of the file:
// x forward along the wheel heading, y to the left, z up. With PKY1 < 0, a
// positive slip angle gives a negative lateral force.

#include <string>

namespace lksim {

struct MfParams {
#define MF_COEF(name, def) double name = def;
#include "tyre/mf_coefficients.def"
#undef MF_COEF
  int fittyp = 61;          // [MODEL] FITTYP: 6/21 = MF 5.2, 61 = MF 6.1, 62 = MF 6.2
  std::string tyre_side;    // [MODEL] TYRESIDE as written
  bool right_side = false;  // TYRESIDE starts with RIGHT (no TYRESIDE: a left tyre)
  std::string source_name;  // file the set was read from, for messages
};

}  // namespace lksim
