#pragma once
// Roads as an OpenDRIVE file holds them (the subset lksim reads, see
// docs/opendrive.md): each road's reference line, lane offset, lane sections
// and links to the roads before and after it.

#include <memory>
#include <string>
#include <vector>

#include "road/geometry.h"
#include "road/lanes.h"

namespace lksim {

struct RoadLink {
  bool present = false;
  std::string element_type;  // "road" or "junction"
  std::string element_id;
  bool at_end = false;  // contactPoint "end": the linked road is entered at its end
  // Set when the file's link breaks the rules (it names a road that is not
  // there): "FILE:LINE: what"; the map loads, a route that needs it fails.
  std::string broken;
};

struct NetworkRoad {
  std::string id, name, junction = "-1";
  double length_m = 0;
  RoadLink predecessor, successor;
  std::vector<PlanGeometry> geometry;  // in order of s
  CubicRecords lane_offset;            // t of the centre lane, m (left positive)
  std::vector<LaneSection> sections;   // in order of s
  int line = 0;

  // The reference line's pose at s (straight tangents beyond either end).
  RoadPose ReferencePose(double s_m) const;
  // The lane section holding s (index), clamped to the first and last.
  int SectionIndexAt(double s_m) const;
  // Lateral position t of lane `id`'s outer border at s (id 0: the centre
  // lane), with its first two derivatives in s.
  void BorderAt(int section, int lane_id, double s_m, double* t, double* slope, double* second) const;
};

// A junction's connection: from the incoming road into a connecting road
// (whose own link leads on), lane by lane.
struct JunctionConnection {
  std::string id;
  std::string incoming_road, connecting_road;
  bool at_end = false;  // contactPoint "end": the connecting road is entered at its end
  bool direct = false;  // a direct junction's connection: connecting_road is the linked road itself
  std::vector<std::pair<int, int>> lane_links;  // (incoming lane, connecting road's lane)
  int line = 0;
};

struct Junction {
  std::string id, name;
  std::vector<JunctionConnection> connections;
  int line = 0;
};

struct RoadNetwork {
  std::string file;  // as named in messages
  std::vector<NetworkRoad> roads;
  std::vector<Junction> junctions;
  std::vector<std::string> ignored;  // the unsupported elements the file uses (warned once)
  std::vector<std::string> skipped;  // what breaks the rules and was left out: "line N: what" (warned once)
  const NetworkRoad* Find(const std::string& id) const;
  const Junction* FindJunction(const std::string& id) const;
};

}  // namespace lksim
