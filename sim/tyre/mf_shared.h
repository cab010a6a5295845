#pragma once
// Pieces the Magic Formula versions share (sim/tyre only): guarded
// arithmetic, the shape function, the combined-slip weight, the load and
// pressure increments, and the rolling-resistance moment.
#include <algorithm>
#include <cmath>

#include "angles.h"
#include "tyre/mf_params.h"
#include "tyre/tyre.h"

namespace lksim::mf {

using lksim::kPi;  // angles.h
constexpr double kEps = 1e-6;  // guards divisions; keeps the sign of the divisor

inline double Sgn(double x) { return x < 0 ? -1.0 : 1.0; }
inline double SafeDen(double x) { return std::fabs(x) < kEps ? Sgn(x) * kEps : x; }
inline double Clip(double x, double lo, double hi) { return std::min(std::max(x, lo), hi); }
// tanh(x), skipping the call where it is 1 to double precision (|x| > 19.1).
inline double SmoothSign(double x) { return x > 19.5 ? 1.0 : x < -19.5 ? -1.0 : std::tanh(x); }
// cos(atan(x)), exactly, without the two transcendental calls.
inline double CosAtan(double x) { return 1.0 / std::sqrt(1.0 + x * x); }

// The Magic Formula's core: C atan(Bx - E(Bx - atan Bx)).
inline double Shape(double b, double c, double e, double x) {
  const double bx = b * x;
  return c * std::atan(bx - e * (bx - std::atan(bx)));
}

// Combined-slip weight cos(Shape(x)) / cos(Shape(shift)).
inline double Weight(double b, double c, double e, double shift, double x) {
  return std::cos(Shape(b, c, e, x)) / std::cos(Shape(b, c, e, shift));
}

// Load and pressure terms shared by the pure-slip evaluations at one load.
struct LoadTerms {
  double fz, fz0s, dfz, dpi;
};

inline LoadTerms Load(const MfParams& p, double fz) {
  LoadTerms t;
  t.fz = fz;
  t.fz0s = p.FNOMIN * p.LFZO;
  t.dfz = (fz - t.fz0s) / t.fz0s;
  t.dpi = p.NOMPRES > 0 && p.INFLPRES > 0 ? (p.INFLPRES - p.NOMPRES) / p.NOMPRES : 0.0;
  return t;
}

// The inputs clipped to the file's ranges: the forces take the load up to
// FZMAX, Mz's peaks Dt and Dr at least FZMIN (TNO's solver, MFeval); the
// friction scales the friction coefficients.
struct Clipped {
  double fz, fz_mz, kappa, alpha, gamma, lmux, lmuy;
};
inline Clipped ClipInputs(const MfParams& p, const TyreInput& in) {
  Clipped c;
  c.fz = Clip(in.fz_n, 1e-3, p.FZMAX);
  c.fz_mz = std::max(c.fz, p.FZMIN);
  c.kappa = Clip(in.kappa, p.KPUMIN, p.KPUMAX);
  c.alpha = Clip(in.alpha_rad, p.ALPMIN, p.ALPMAX);
  c.gamma = Clip(in.gamma_rad, p.CAMMIN, p.CAMMAX);
  c.lmux = p.LMUX * in.friction;
  c.lmuy = p.LMUY * in.friction;
  return c;
}

// The combined-slip equivalent angle atan(sqrt(tan^2 a + k2)) sgn(a), with
// k2 = (Kxk / Kya)^2 kappa^2.
inline double EquivalentAngle(double a, double k2) {
  const double t = std::tan(a);
  return std::atan(std::sqrt(t * t + k2)) * Sgn(a);
}

// A Magic Formula curve D sin(Shape(x)) + Sv with its slope in x.
struct Curve {
  double value, slope;
};
inline Curve SineCurve(double b, double c, double d, double e, double sv, double x, bool want_slope) {
  const double bx = b * x;
  const double phi = bx - e * (bx - std::atan(bx));
  const double theta = c * std::atan(phi);
  Curve r{d * std::sin(theta) + sv, 0.0};
  if (want_slope) r.slope = d * std::cos(theta) * c / (1 + phi * phi) * b * (1 - e + e / (1 + bx * bx));
  return r;
}

// Rolling-resistance moment (QSY1-QSY8; MF 5.2 files carry QSY1-QSY4 only),
// opposing forward rolling.
inline double RollingMoment(const MfParams& p, double fz, double fx, double gs, double vx) {
  const double v_ratio = vx / p.LONGVL;
  const double fz_ratio = fz / p.FNOMIN;
  const double p_ratio = p.NOMPRES > 0 && p.INFLPRES > 0 ? p.INFLPRES / p.NOMPRES : 1.0;
  const double load_term = (p.QSY7 != 0 ? std::pow(fz_ratio, p.QSY7) : 1.0) *
                           (p.QSY8 != 0 ? std::pow(p_ratio, p.QSY8) : 1.0);
  return -fz * p.UNLOADED_RADIUS *
         (p.QSY1 + p.QSY2 * fx / p.FNOMIN + p.QSY3 * std::fabs(v_ratio) +
          p.QSY4 * v_ratio * v_ratio * v_ratio * v_ratio + (p.QSY5 + p.QSY6 * fz_ratio) * gs * gs) *
         load_term * p.LMY * SmoothSign(vx / 0.1);
}

}  // namespace lksim::mf
