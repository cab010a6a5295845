#include "lks/preview.h"

#include <algorithm>
#include <cmath>

namespace lksim {

double PreviewSteeringWheelAngle(const PreviewParams& p, const Road& road, const VehicleState& v,
                                 double station_m) {
  const double c = std::cos(v.yaw_rad), s = std::sin(v.yaw_rad);
  const double vx = c * v.vx_mps - s * v.vy_mps, vy = s * v.vx_mps + c * v.vy_mps;
  const double t = p.preview_time_s;
  const double speed = std::hypot(vx, vy);
  const double d = std::max(speed * t, p.min_distance_m);
  const RoadPoint ahead = road.Project(v.x_m + t * vx, v.y_m + t * vy, std::max(0.0, station_m + speed * t));
  return -2.0 * p.steering_ratio * p.wheelbase_m * ahead.lateral_offset_m / (d * d);
}

}  // namespace lksim
