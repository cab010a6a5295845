// Fuzzes the OpenDRIVE reader; a file that parses is made into a route on its
// first road's first lane, sensed and drawn along its first 200 m.
#include <stdexcept>

#include "io/input_error.h"
#include "io/opendrive_reader.h"
#include "road/road.h"
#include "render/road_drawing.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::shared_ptr<const lksim::RoadNetwork> net;
  try {
    net = lksim::ParseOpenDrive(std::string(reinterpret_cast<const char*>(data), size), "fuzz.xodr");
  } catch (const lksim::InputError&) {
    return 0;
  }
  const lksim::NetworkRoad& first = net->roads.front();
  lksim::RoadDrawing drawing;
  lksim::DrawRoad(first, 0, std::min(first.length_m, 200.0), 1.0, false, &drawing);
  for (int lane : {-1, 1}) {
    try {
      const lksim::Road road(net, first.id, lane, 0);
      for (double s : {0.0, 0.5 * road.length_m(), road.length_m(), road.length_m() + 5}) {
        const lksim::RoadPose p = road.PoseAt(s);
        (void)road.BoundariesAt(s);
        (void)road.Project(p.x_m + 1.0, p.y_m - 0.5, s);
      }
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
