#pragma once
// Guo's single-point preview driver (paper eq. 3) evaluated in road
// coordinates: delta_sw = (2 i L / d^2) [f(t+T) - y(t) - T y'(t)], d = v T,
// where the bracket is minus the lateral offset from the centreline of the
// point the car reaches in T on its present velocity. On a circle of
// curvature rho this gives i L rho (docs/model.md).

#include "road/road.h"
#include "vehicle/vehicle_state.h"

namespace lksim {

struct PreviewParams {
  double steering_ratio = 0;     // i
  double wheelbase_m = 0;        // L
  double preview_time_s = 0;     // T
  double min_distance_m = 0;     // d = max(v T, this)
};

// Target steering-wheel angle, rad (left positive). `station_m` is the car's
// station, used as the projection hint.
double PreviewSteeringWheelAngle(const PreviewParams& p, const Road& road, const VehicleState& v,
                                 double station_m);

}  // namespace lksim
