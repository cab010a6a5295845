#pragma once
// A top-down map of an OpenDRIVE file (lksim road --png): every road with its
// lanes coloured by type, its marks, its id, and arrows along its s
// direction; a legend and a scale bar. Drawn with Dear ImGui into the
// current frame (between ImGui::NewFrame and ImGui::Render).
#include <string>

#include "road/network.h"

namespace lksim {

void DrawRoadMap(const RoadNetwork& net, int width, int height, const std::string& title);

}  // namespace lksim
