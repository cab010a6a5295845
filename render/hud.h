#pragma once
// The HUD and the paper-style figure, drawn with Dear ImGui into the current
// frame (between ImGui::NewFrame and ImGui::Render). Functions of the
// parameters and the telemetry only: ImGui holds no model state.
#include <vector>

#include "render/plot.h"
#include "render/screen_box.h"
#include "simulation.h"

namespace lksim {

// How many strip charts the HUD shows in a frame of width x height pixels:
// 4 (steering-wheel angle, torque, motor, TLC), 3 in a narrow view (no
// motor), 2 in a very narrow one (angle and TLC).
int HudChartCount(int width, int height);

// Where the HUD's opaque boxes go in a frame of width x height pixels: the
// HudChartCount strip charts (top to bottom), then the status box (last). The renderer
// leaves these pixels to the HUD: it does not shade the scene under them.
std::vector<ScreenBox> HudBoxes(int width, int height);

// The middle of the space left of the charts, as a share of the width: where
// the camera puts the car when the HUD is on, so the charts never cover it.
float HudFreeCentreX(int width, int height);

// The strip charts' specs (ranges, traces, bands), one per HudBoxes chart
// box, top to bottom: what DrawHud draws (the layout tests read them).
std::vector<PlotSpec> HudCharts(const Params& p, const std::vector<Telemetry>& history, int width, int height,
                                double window_s = 10);

// Strip charts of the last `window_s` seconds and a status box, laid out for
// a frame of width x height pixels (in HudBoxes).
void DrawHud(const Params& p, const std::vector<Telemetry>& history, int width, int height, double window_s = 10);

// Stacked time plots (steering-wheel angle, TLC, motor voltage) over the mode
// band, and the centroid's lateral offset between the lane boundaries.
void DrawFigure(const Params& p, const std::vector<Telemetry>& history, int width, int height,
                const std::string& title);

}  // namespace lksim
