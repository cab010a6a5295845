#pragma once
#include "session.h"

namespace lksim {
// The tyre explorer's body, in the current ImGui window at its full width:
// Fy-alpha, Fx-kappa and Mz-alpha at each wheel's present load, with a dot at
// the wheel's operating point.
void TyreExplorerBody(Session& s);
}  // namespace lksim
