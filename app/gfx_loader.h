#pragma once
// Loads lksim_gfx.so (gfx_api.h) the first time a command renders. It is
// looked for in $LKSIM_GFX_MODULE, then next to the code that asks for it
// (the lksim binary, or the Python module), then in ../lib/lksim/ from there
// (the installed layout). Throws std::runtime_error naming where it looked.
#include "gfx_api.h"

namespace lksim {

const GfxApi& Gfx();

}  // namespace lksim
