#pragma once
// One classical fourth-order Runge-Kutta step, shared by the plant alone and
// the coupled vehicle + EPS model. `f(y)` returns dy/dt; `f0` is dy/dt at y0
// (callers evaluate it on their structured state). Inputs are held.
namespace lksim {

template <class Vec, class Deriv>
Vec Rk4Step(const Vec& y0, const Vec& f0, double h, Deriv&& f) {
  const Vec k2 = f(Vec(y0 + 0.5 * h * f0));
  const Vec k3 = f(Vec(y0 + 0.5 * h * k2));
  const Vec k4 = f(Vec(y0 + h * k3));
  return y0 + (h / 6.0) * (f0 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace lksim
