#include "road/network.h"

#include <algorithm>
#include <cmath>

namespace lksim {

RoadPose NetworkRoad::ReferencePose(double s) const {
  if (geometry.empty()) return {s, 0, 0, 0};
  if (s < 0) {
    RoadPose p = geometry.front().PoseAt(0);
    p.x_m += s * std::cos(p.heading_rad), p.y_m += s * std::sin(p.heading_rad), p.curvature_1pm = 0;
    return p;
  }
  const PlanGeometry& last = geometry.back();
  if (s > last.s_m + last.length_m) {
    RoadPose p = last.EndPose();
    const double extra = s - last.s_m - last.length_m;
    p.x_m += extra * std::cos(p.heading_rad), p.y_m += extra * std::sin(p.heading_rad), p.curvature_1pm = 0;
    return p;
  }
  auto it = std::upper_bound(geometry.begin(), geometry.end(), s,
                             [](double v, const PlanGeometry& g) { return v < g.s_m; });
  const PlanGeometry& g = *(it == geometry.begin() ? it : it - 1);
  return g.PoseAt(s - g.s_m);
}

int NetworkRoad::SectionIndexAt(double s) const {
  auto it = std::upper_bound(sections.begin(), sections.end(), s,
                             [](double v, const LaneSection& ls) { return v < ls.s_m; });
  return std::max(0, static_cast<int>(it - sections.begin()) - 1);
}

void NetworkRoad::BorderAt(int section, int lane_id, double s, double* t, double* slope, double* second) const {
  double o, o1, o2;
  lane_offset.Eval(s, &o, &o1, &o2);
  *t = o, *slope = o1, *second = o2;
  if (sections.empty() || lane_id == 0) return;
  const LaneSection& ls = sections[section];
  double b, b1, b2;
  ls.Border(lane_id, s - ls.s_m, &b, &b1, &b2);
  *t += b, *slope += b1, *second += b2;
}

const Junction* RoadNetwork::FindJunction(const std::string& id) const {
  for (const Junction& j : junctions)
    if (j.id == id) return &j;
  return nullptr;
}

const NetworkRoad* RoadNetwork::Find(const std::string& id) const {
  for (const NetworkRoad& r : roads)
    if (r.id == id) return &r;
  return nullptr;
}

}  // namespace lksim
