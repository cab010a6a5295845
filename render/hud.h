#pragma once
// The HUD and the paper-style figure, drawn with Dear ImGui into the current
// frame (between ImGui::NewFrame and ImGui::Render). Functions of the
// parameters and the telemetry only: ImGui holds no model state.
#include <vector>

#include "simulation.h"

namespace lksim {

// Strip charts of the last `window_s` seconds and a status box, laid out for
// a frame of width x height pixels.
void DrawHud(const Params& p, const std::vector<Telemetry>& history, int width, int height, double window_s = 10);

// Stacked time plots (steering-wheel angle, TLC, motor voltage) over the mode
// band, and the centroid's lateral offset between the lane boundaries.
void DrawFigure(const Params& p, const std::vector<Telemetry>& history, int width, int height,
                const std::string& title);

}  // namespace lksim
