#pragma once
// Time to lane crossing (docs/model.md, "TLC"): the first time a front
// wheel's outer edge reaches its lane boundary, on the path predicted from the
// present motion. In the road frame the heading error grows at
// v * (vehicle curvature - road curvature); the offset follows as
// e' = v sin(psi_e). Both are integrated in closed form, so each edge's
// crossing time is a root of A + R cos(psi - phi), found exactly.

namespace lksim {

struct TlcInput {
  double left_edge_offset_m = 0;   // lateral offset of the front-left wheel's outer edge now
  double right_edge_offset_m = 0;  // ...of the front-right wheel's outer edge
  double heading_error_rad = 0;    // vehicle (velocity) heading minus road heading
  double speed_mps = 0;
  double vehicle_curvature_1pm = 0;  // yaw rate / speed
  double road_curvature_1pm = 0;
  double edge_ahead_m = 0;         // distance of the front axle ahead of the CG (a)
  double edge_half_width_m = 0;    // distance of the edges from the centre line of the car
  double left_bound_m = 0;         // the lane boundaries' offsets: left (> 0)
  double right_bound_m = 0;        // ...and right (< 0)
  double horizon_s = 10;
  bool left = true, right = true;  // which boundaries count (lane keeping may guard one side only)
};

// Seconds until the first crossing of a boundary that counts, in
// [0, horizon_s]; 0 when an edge is already outside one, horizon_s when no
// edge crosses one within the horizon.
double TimeToLaneCrossing(const TlcInput& in);

}  // namespace lksim
