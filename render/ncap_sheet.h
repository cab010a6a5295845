#pragma once
// The Euro NCAP lane support result sheet: a pass/fail grid per test, as the
// protocol's result sheets lay them out, drawn with Dear ImGui into the
// current frame (between ImGui::NewFrame and ImGui::Render).
#include <string>
#include <vector>

#include "run/ncap.h"

namespace lksim {

// LKA: one table per marking (solid, dashed), rows the lateral velocities,
// columns left and right; ELK road edge: rows the lateral velocities,
// columns the speeds. Each cell is green (pass) or red (fail) with its DTLE.
void DrawNcapSheet(const std::vector<NcapResult>& results, int width, int height, const std::string& title);

}  // namespace lksim
