#include "traffic/traffic.h"

#include <cmath>

#include "angles.h"

namespace lksim {
namespace {


// The station's rate of a point moving at unit speed along the target's line.
double StationRate(const Road& road, const TrafficObject& o, double station) {
  const Road::LaneLine line = road.LaneBeside(station, o.lane);
  const double t = line.offset_m + o.lateral_offset_m;
  const double k = road.ReferencePoseAt(station).curvature_1pm;
  const double stretch = std::hypot(1.0 - k * t, line.slope);
  return 1.0 / std::max(stretch, 0.1);
}

}  // namespace

OrientedBox TargetBox(const Road& road, const TrafficObject& o, double station) {
  const Road::LaneLine line = road.LaneBeside(station, o.lane);
  const RoadPose at = road.OffsetPose(station, line.offset_m + o.lateral_offset_m, line.slope);
  OrientedBox b;
  b.x_m = at.x_m, b.y_m = at.y_m;
  b.heading_rad = o.oncoming ? WrapAngle(at.heading_rad + kPi) : at.heading_rad;
  b.half_length_m = o.length_m / 2, b.half_width_m = o.width_m / 2;
  return b;
}

void StepTarget(const Road& road, const TrafficObject& o, TargetPlace& place, double dt) {
  const double v = o.oncoming ? -o.speed_mps : o.speed_mps;
  const double mid = place.station_m + 0.5 * dt * v * StationRate(road, o, place.station_m);
  place.station_m += dt * v * StationRate(road, o, mid);
}

void RecordTraffic(const OrientedBox& ego, const std::vector<OrientedBox>& targets, double time_s,
                   TrafficRecord& record) {
  for (const OrientedBox& t : targets) {
    const bool touching = BoxesOverlap(ego, t);
    if (touching && !record.collision) record.collision = true, record.first_collision_time_s = time_s;
    const double gap = touching ? 0.0 : LateralGapAlongside(t, ego);
    if (gap >= 0 && (record.min_gap_m < 0 || gap < record.min_gap_m)) record.min_gap_m = gap;
  }
}

OrientedBox EgoBox(const VehicleParams& v, const VehicleState& s) {
  OrientedBox b;
  const double ahead = 0.5 * (v.body_front_m - v.body_rear_m);  // the box centre ahead of the CG
  b.x_m = s.x_m + ahead * std::cos(s.yaw_rad);
  b.y_m = s.y_m + ahead * std::sin(s.yaw_rad);
  b.heading_rad = s.yaw_rad;
  b.half_length_m = 0.5 * (v.body_front_m + v.body_rear_m);
  b.half_width_m = 0.5 * v.body_width_m;
  return b;
}

}  // namespace lksim
