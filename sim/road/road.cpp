#include "road/road.h"

#include <algorithm>
#include <cmath>

namespace lksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

}  // namespace

double WrapAngle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

Road::Road(std::vector<RoadSegment> segments, double lane_width_m, RoadPose start)
    : segments_(std::move(segments)), lane_width_m_(lane_width_m) {
  RoadPose pose = start;
  double s = 0;
  for (const RoadSegment& seg : segments_) {
    Built b{seg, s, pose, {}};
    b.start.curvature_1pm = seg.curvature_start_1pm;
    if (seg.kind == RoadSegment::Kind::kClothoid) {
      b.table.push_back(b.start);
      for (double u = 1.0; u <= seg.length_m; u += 1.0) b.table.push_back(PoseInSegment(b, u));
    }
    built_.push_back(b);
    pose = PoseInSegment(b, seg.length_m);
    s += seg.length_m;
  }
  length_m_ = s;
}

LaneBoundaries Road::BoundariesAt(double /*station_m*/) const {
  const double half = lane_width_m_ / 2;
  const double edge = markings.road_edge_offset_m;
  return {half + (markings.left == LaneEdge::kRoadEdge ? edge : 0.0),
          -half - (markings.right == LaneEdge::kRoadEdge ? edge : 0.0)};
}

RoadPose Road::PoseInSegment(const Built& b, double u) const {
  const RoadPose& p0 = b.start;
  RoadPose p;
  const double k0 = b.seg.curvature_start_1pm;
  switch (b.seg.kind) {
    case RoadSegment::Kind::kStraight:
      p.x_m = p0.x_m + u * std::cos(p0.heading_rad);
      p.y_m = p0.y_m + u * std::sin(p0.heading_rad);
      p.heading_rad = p0.heading_rad;
      p.curvature_1pm = 0;
      break;
    case RoadSegment::Kind::kArc: {
      const double h = p0.heading_rad + k0 * u;
      if (std::fabs(k0) < 1e-12) {
        p.x_m = p0.x_m + u * std::cos(p0.heading_rad);
        p.y_m = p0.y_m + u * std::sin(p0.heading_rad);
      } else {
        p.x_m = p0.x_m + (std::sin(h) - std::sin(p0.heading_rad)) / k0;
        p.y_m = p0.y_m - (std::cos(h) - std::cos(p0.heading_rad)) / k0;
      }
      p.heading_rad = h;
      p.curvature_1pm = k0;
      break;
    }
    case RoadSegment::Kind::kClothoid: {
      // Heading is quadratic in u; position by Gauss-Legendre over pieces of
      // at most 2 m (error far below a micrometre for road clothoids).
      const double c = (b.seg.curvature_end_1pm - k0) / b.seg.length_m;
      auto heading = [&](double v) { return p0.heading_rad + k0 * v + 0.5 * c * v * v; };
      // Start from the tabulated pose at or below u, when there is a table.
      const int from = b.table.empty() ? 0 : std::min<int>(static_cast<int>(u), static_cast<int>(b.table.size()) - 1);
      const double u0 = from;
      const double x0 = b.table.empty() ? p0.x_m : b.table[from].x_m;
      const double y0 = b.table.empty() ? p0.y_m : b.table[from].y_m;
      const int pieces = std::max(1, static_cast<int>(std::ceil((u - u0) / 2.0)));
      const double w = (u - u0) / pieces;
      double x = x0, y = y0;
      for (int k = 0; k < pieces; ++k) {
        const double mid = u0 + (k + 0.5) * w;
        for (int g = 0; g < 5; ++g) {
          const double v = mid + 0.5 * w * kGaussX[g];
          x += 0.5 * w * kGaussW[g] * std::cos(heading(v));
          y += 0.5 * w * kGaussW[g] * std::sin(heading(v));
        }
      }
      p.x_m = x;
      p.y_m = y;
      p.heading_rad = heading(u);
      p.curvature_1pm = k0 + c * u;
      break;
    }
  }
  return p;
}

RoadPose Road::PoseAt(double s) const {
  if (built_.empty()) {
    RoadPose p;
    p.x_m = s;
    return p;
  }
  // Beyond the ends: straight tangent extensions.
  if (s < 0) {
    RoadPose p = built_.front().start;
    p.x_m += s * std::cos(p.heading_rad);
    p.y_m += s * std::sin(p.heading_rad);
    p.curvature_1pm = 0;
    return p;
  }
  if (s > length_m_) {
    RoadPose p = PoseInSegment(built_.back(), built_.back().seg.length_m);
    const double extra = s - length_m_;
    p.x_m += extra * std::cos(p.heading_rad);
    p.y_m += extra * std::sin(p.heading_rad);
    p.curvature_1pm = 0;
    return p;
  }
  auto it = std::upper_bound(built_.begin(), built_.end(), s,
                             [](double v, const Built& b) { return v < b.s0; });
  const Built& b = *(it - 1);
  return PoseInSegment(b, s - b.s0);
}

RoadPoint Road::Project(double x, double y, double hint) const {
  // Without a hint, a coarse search on a 1 m grid; then Newton on the
  // tangent condition (P - C(s)) . T(s) = 0.
  double s = hint;
  if (hint < 0) {
    double best_d2 = 1e300;
    for (double c = -50.0; c <= length_m_ + 50.0; c += 1.0) {
      const RoadPose p = PoseAt(c);
      const double d2 = (x - p.x_m) * (x - p.x_m) + (y - p.y_m) * (y - p.y_m);
      if (d2 < best_d2) best_d2 = d2, s = c;
    }
  }
  for (int it = 0; it < 12; ++it) {
    const RoadPose p = PoseAt(s);
    const double tx = std::cos(p.heading_rad), ty = std::sin(p.heading_rad);
    const double dx = x - p.x_m, dy = y - p.y_m;
    const double along = dx * tx + dy * ty;
    const double lateral = -dx * ty + dy * tx;
    const double denom = 1.0 - p.curvature_1pm * lateral;
    const double step = along / (std::fabs(denom) > 0.1 ? denom : 0.1);
    s += std::clamp(step, -5.0, 5.0);
    if (std::fabs(step) < 1e-10) break;
  }
  const RoadPose p = PoseAt(s);
  RoadPoint r;
  r.station_m = s;
  r.heading_rad = p.heading_rad;
  r.curvature_1pm = p.curvature_1pm;
  r.lateral_offset_m = -(x - p.x_m) * std::sin(p.heading_rad) + (y - p.y_m) * std::cos(p.heading_rad);
  return r;
}

}  // namespace lksim
