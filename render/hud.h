#pragma once
// The HUD and the paper-style figure, drawn with Dear ImGui into the current
// frame (between ImGui::NewFrame and ImGui::Render). Functions of the
// parameters and the telemetry only: ImGui holds no model state.
#include <vector>

#include "render/screen_box.h"
#include "simulation.h"

namespace lksim {

// Where the HUD's opaque boxes go in a frame of width x height pixels: the
// four strip charts (top to bottom), then the status box. The renderer
// leaves these pixels to the HUD: it does not shade the scene under them.
std::vector<ScreenBox> HudBoxes(int width, int height);

// The middle of the space left of the charts, as a share of the width: where
// the camera puts the car when the HUD is on, so the charts never cover it.
float HudFreeCentreX(int width, int height);

// Strip charts of the last `window_s` seconds and a status box, laid out for
// a frame of width x height pixels (in HudBoxes).
void DrawHud(const Params& p, const std::vector<Telemetry>& history, int width, int height, double window_s = 10);

// Stacked time plots (steering-wheel angle, TLC, motor voltage) over the mode
// band, and the centroid's lateral offset between the lane boundaries.
void DrawFigure(const Params& p, const std::vector<Telemetry>& history, int width, int height,
                const std::string& title);

}  // namespace lksim
