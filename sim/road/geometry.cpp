#include "road/geometry.h"

#include <algorithm>
#include <cmath>

namespace lksim {
namespace {

// 5-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
constexpr double kGaussW[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};

// Moves a local (u, v) point of a piece into the ground frame.
void ToGround(const PlanGeometry& g, double u, double v, double* x, double* y) {
  const double c = std::cos(g.heading_rad), s = std::sin(g.heading_rad);
  *x = g.x_m + c * u - s * v;
  *y = g.y_m + s * u + c * v;
}

}  // namespace

void PlanGeometry::Local(double p, double* u, double* v, double* u1, double* v1, double* u2, double* v2) const {
  if (kind == Kind::kPoly3) {
    *u = p, *u1 = 1, *u2 = 0;
    *v = a + p * (b + p * (c + p * d));
    *v1 = b + p * (2 * c + 3 * d * p);
    *v2 = 2 * c + 6 * d * p;
    return;
  }
  *u = au + p * (bu + p * (cu + p * du));
  *v = av + p * (bv + p * (cv + p * dv));
  *u1 = bu + p * (2 * cu + 3 * du * p);
  *v1 = bv + p * (2 * cv + 3 * dv * p);
  *u2 = 2 * cu + 6 * du * p;
  *v2 = 2 * cv + 6 * dv * p;
}

double PlanGeometry::Speed(double p) const {
  double u, v, u1, v1, u2, v2;
  Local(p, &u, &v, &u1, &v1, &u2, &v2);
  return std::hypot(u1, v1);
}

double PlanGeometry::ArcBetween(double p0, double p1) const {
  // Pieces of at most a parameter length of 1 (a metre, or 1/N of a normalized range).
  const double span = kind == Kind::kParamPoly3 && normalized ? 1.0 / std::max(1.0, std::ceil(length_m)) : 1.0;
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::fabs(p1 - p0) / span)));
  const double w = (p1 - p0) / pieces;
  double arc = 0;
  for (int k = 0; k < pieces; ++k) {
    const double mid = p0 + (k + 0.5) * w;
    for (int g = 0; g < 5; ++g) arc += 0.5 * w * kGaussW[g] * Speed(mid + 0.5 * w * kGaussX[g]);
  }
  return arc;
}

void PlanGeometry::Prepare() {
  table_.clear();
  arc_scale_ = 1;
  if (kind == Kind::kSpiral) {
    // The pose every 1 m, each integrated from the one before.
    table_.push_back({0, 0, x_m, y_m});
    for (double u = 1.0; u <= length_m; u += 1.0) {
      const RoadPose p = SpiralPose(u);
      table_.push_back({u, u, p.x_m, p.y_m});
    }
  } else if (kind == Kind::kParamPoly3) {
    const double p_end = normalized ? 1.0 : length_m;
    const int n = std::max(4, static_cast<int>(std::ceil(length_m)));
    table_.push_back({0, 0, 0, 0});
    for (int i = 1; i <= n; ++i) {
      const double p0 = p_end * (i - 1) / n, p1 = p_end * i / n;
      table_.push_back({p1, table_.back().arc_m + ArcBetween(p0, p1), 0, 0});
    }
    if (length_m > 0 && table_.back().arc_m > 0) arc_scale_ = table_.back().arc_m / length_m;
  } else if (kind == Kind::kPoly3) {
    // The parameter u (local x) advances at most as fast as the arc: step 1 m
    // in u until the arc passes the length.
    table_.push_back({0, 0, 0, 0});
    while (table_.back().arc_m < length_m && table_.size() < 1000000) {
      const double p0 = table_.back().p;
      table_.push_back({p0 + 1.0, table_.back().arc_m + ArcBetween(p0, p0 + 1.0), 0, 0});
    }
  }
}

RoadPose PlanGeometry::SpiralPose(double ds) const {
  // Heading is quadratic in ds; position by Gauss-Legendre over pieces of at
  // most 2 m from the tabulated point at or below ds.
  const double k0 = curvature_start_1pm;
  const double rate = length_m > 0 ? (curvature_end_1pm - k0) / length_m : 0.0;
  auto heading = [&](double v) { return heading_rad + k0 * v + 0.5 * rate * v * v; };
  const int from = table_.empty() ? 0 : std::clamp(static_cast<int>(ds), 0, static_cast<int>(table_.size()) - 1);
  const double u0 = table_.empty() ? 0.0 : table_[from].p;
  double x = table_.empty() ? x_m : table_[from].x_m;
  double y = table_.empty() ? y_m : table_[from].y_m;
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::fabs(ds - u0) / 2.0)));
  const double w = (ds - u0) / pieces;
  for (int k = 0; k < pieces; ++k) {
    const double mid = u0 + (k + 0.5) * w;
    for (int g = 0; g < 5; ++g) {
      const double v = mid + 0.5 * w * kGaussX[g];
      x += 0.5 * w * kGaussW[g] * std::cos(heading(v));
      y += 0.5 * w * kGaussW[g] * std::sin(heading(v));
    }
  }
  return {x, y, heading(ds), k0 + rate * ds};
}

RoadPose PlanGeometry::CubicPose(double ds) const {
  // The parameter whose arc from the start is ds (scaled to the curve's own
  // length): from the table's knot below it, Newton on arc(p) - target.
  const double target = ds * arc_scale_;
  auto it = std::upper_bound(table_.begin(), table_.end(), target,
                             [](double t, const Knot& k) { return t < k.arc_m; });
  const Knot& k = *(it == table_.begin() ? it : it - 1);
  double p = k.p + (target - k.arc_m) / std::max(Speed(k.p), 1e-9);
  for (int i = 0; i < 8; ++i) {
    const double f = k.arc_m + ArcBetween(k.p, p) - target;
    p -= f / std::max(Speed(p), 1e-9);
    if (std::fabs(f) < 1e-13) break;
  }
  double u, v, u1, v1, u2, v2;
  Local(p, &u, &v, &u1, &v1, &u2, &v2);
  RoadPose r;
  ToGround(*this, u, v, &r.x_m, &r.y_m);
  r.heading_rad = heading_rad + std::atan2(v1, u1);
  const double speed = std::max(std::hypot(u1, v1), 1e-12);
  r.curvature_1pm = (u1 * v2 - v1 * u2) / (speed * speed * speed);
  return r;
}

RoadPose PlanGeometry::PoseAt(double ds) const {
  const double k0 = curvature_start_1pm;
  switch (kind) {
    case Kind::kLine:
      return {x_m + ds * std::cos(heading_rad), y_m + ds * std::sin(heading_rad), heading_rad, 0};
    case Kind::kArc: {
      const double h = heading_rad + k0 * ds;
      if (std::fabs(k0) < 1e-12)
        return {x_m + ds * std::cos(heading_rad), y_m + ds * std::sin(heading_rad), h, k0};
      return {x_m + (std::sin(h) - std::sin(heading_rad)) / k0, y_m - (std::cos(h) - std::cos(heading_rad)) / k0, h,
              k0};
    }
    case Kind::kSpiral:
      return SpiralPose(ds);
    case Kind::kPoly3:
    case Kind::kParamPoly3:
      return CubicPose(ds);
  }
  return {};
}

}  // namespace lksim
