#pragma once
// A road centreline made of straight, arc and clothoid segments, with a lane
// width, and the vehicle's position in road coordinates.
//
// Frenet frame: station s along the centreline from its start, lateral offset
// e positive to the LEFT of the centreline, heading error = vehicle heading
// minus centreline heading (wrapped to [-pi, pi]). Curvature is positive for a
// left turn. Past either end the road continues as a straight tangent line.

#include <vector>

namespace lksim {

struct RoadSegment {
  enum class Kind { kStraight, kArc, kClothoid };
  Kind kind = Kind::kStraight;
  double length_m = 0;
  double curvature_start_1pm = 0;  // arc: the constant curvature
  double curvature_end_1pm = 0;    // clothoid: linear in s from start to end
};

struct RoadPose {
  double x_m = 0, y_m = 0, heading_rad = 0, curvature_1pm = 0;
};

struct RoadPoint {  // a ground point in road coordinates
  double station_m = 0;
  double lateral_offset_m = 0;
  double heading_rad = 0;     // centreline heading at the station
  double curvature_1pm = 0;   // centreline curvature at the station
};

// What bounds the lane on one side.
enum class LaneEdge {
  kSolid,     // a solid line
  kDashed,    // a dashed line: a neighbouring lane lies beyond it (drawn by the renderer)
  kRoadEdge,  // no marking: the paved road ends road_edge_offset_m beyond where the line would be
};

struct LaneMarkings {
  LaneEdge left = LaneEdge::kSolid;
  LaneEdge right = LaneEdge::kSolid;
  double road_edge_offset_m = 0.25;  // kRoadEdge: distance of the road edge beyond the lane's nominal edge
  bool left_dashed() const { return left == LaneEdge::kDashed; }
  bool right_dashed() const { return right == LaneEdge::kDashed; }
};

// The lateral offsets (left positive) of what the lane keeping system keeps
// the car between: the inner edges of the lines, or an unmarked road edge.
struct LaneBoundaries {
  double left_m = 0;   // > 0
  double right_m = 0;  // < 0
};

class Road {
 public:
  Road() = default;
  // `start` is the pose of the centreline's first point.
  Road(std::vector<RoadSegment> segments, double lane_width_m, RoadPose start = {});

  double lane_width_m() const { return lane_width_m_; }
  double length_m() const { return length_m_; }
  LaneMarkings markings;
  // The lane's boundaries at a station (the lines' inner edges, or the road
  // edge on an unmarked side).
  LaneBoundaries BoundariesAt(double station_m) const;
  const std::vector<RoadSegment>& segments() const { return segments_; }

  RoadPose PoseAt(double station_m) const;
  // Projects a ground point onto the centreline. With `station_hint_m` >= 0
  // (a station within a few metres, e.g. the last one) this is a few Newton
  // steps from the hint; with a negative hint, a 1 m grid search over the
  // whole road comes first.
  RoadPoint Project(double x_m, double y_m, double station_hint_m = -1) const;

 private:
  struct Built {
    RoadSegment seg;
    double s0;
    RoadPose start;
    std::vector<RoadPose> table;  // clothoids: the pose every 1 m from the start
  };
  RoadPose PoseInSegment(const Built& b, double u) const;
  std::vector<RoadSegment> segments_;
  std::vector<Built> built_;
  double lane_width_m_ = 3.5;
  double length_m_ = 0;
};

// Wraps an angle to [-pi, pi].
double WrapAngle(double a);

}  // namespace lksim
