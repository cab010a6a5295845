#pragma once
// One piece of a road's reference line (OpenDRIVE's planView/geometry): a
// line, an arc, an Euler spiral (clothoid), a cubic polynomial in local
// coordinates (poly3) or a parametric cubic (paramPoly3).
//
// Evaluated by distance `ds_m` along the piece from its start (arc length);
// heading counter-clockwise from +x, curvature positive to the left.
// Accuracy (docs/model.md, "Roads"): lines and arcs are closed form; spirals
// use 5-point Gauss-Legendre on pieces of at most 2 m from a 1 m table, an
// error below 1e-12 m for road curvatures (|dk/ds| < 0.1 /m^2); the cubics
// map arc length to their parameter by the same quadrature and Newton's
// method, to 1e-12 m.

#include <vector>

namespace lksim {

struct RoadPose {
  double x_m = 0, y_m = 0, heading_rad = 0, curvature_1pm = 0;
};

struct PlanGeometry {
  enum class Kind { kLine, kArc, kSpiral, kPoly3, kParamPoly3 };
  Kind kind = Kind::kLine;
  double s_m = 0;  // start along the road's reference line
  double x_m = 0, y_m = 0, heading_rad = 0;
  double length_m = 0;
  double curvature_start_1pm = 0;  // arc: its curvature; spiral: at the start
  double curvature_end_1pm = 0;    // spiral: at the end (linear in between)
  // poly3: v(u) = a + b u + c u^2 + d u^3 in the local frame (u along the
  // start heading, v to its left). paramPoly3: u(p) = au.., v(p) = av..
  double a = 0, b = 0, c = 0, d = 0;
  double au = 0, bu = 0, cu = 0, du = 0, av = 0, bv = 0, cv = 0, dv = 0;
  bool normalized = true;  // paramPoly3's pRange: [0, 1] (true) or [0, length] ("arcLength")

  // Builds the lookup tables; call once the fields are set.
  void Prepare();
  RoadPose PoseAt(double ds_m) const;
  RoadPose EndPose() const { return PoseAt(length_m); }

 private:
  struct Knot {
    double p;      // the curve's parameter (spirals: arc length)
    double arc_m;  // arc length from the start
    double x_m, y_m;
  };
  // The cubics' local curve and its first two derivatives in the parameter.
  void Local(double p, double* u, double* v, double* u1, double* v1, double* u2, double* v2) const;
  double Speed(double p) const;
  double ArcBetween(double p0, double p1) const;
  RoadPose SpiralPose(double ds_m) const;
  RoadPose CubicPose(double ds_m) const;
  std::vector<Knot> table_;
  double arc_scale_ = 1;  // the cubics: the curve's own arc length over length_m
};

}  // namespace lksim
