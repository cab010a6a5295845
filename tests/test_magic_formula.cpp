// Magic Formula checks: values against a separate, line-by-line evaluation of
// the book's pure-slip equations, symmetry, combined-slip bounds, scaling.
#include <gtest/gtest.h>

#include <cmath>

#include "test_helpers.h"
#include "tyre/magic_formula.h"

namespace lksim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Pure-slip Fy0 at zero camber and nominal pressure, written out from
// Pacejka (2012) eqs. 4.E19-4.E30 independently of sim/tyre/.
double HandFy0(const MfParams& p, double fz, double alpha, double mu = 1) {
  const double fz0 = p.FNOMIN * p.LFZO, dfz = (fz - fz0) / fz0;
  const double kya = p.PKY1 * fz0 * std::sin(2 * std::atan(fz / (p.PKY2 * fz0))) * p.LKY;
  const double svy = fz * (p.PVY1 + p.PVY2 * dfz) * p.LVY * p.LMUY * mu;
  // At zero camber the camber terms of SHy (Kyg0*gamma - SVyg)/Kya vanish.
  const double shy = (p.PHY1 + p.PHY2 * dfz) * p.LHY;
  const double ay = alpha + shy;
  const double cy = p.PCY1 * p.LCY;
  const double dy = (p.PDY1 + p.PDY2 * dfz) * p.LMUY * mu * fz;
  double ey = (p.PEY1 + p.PEY2 * dfz) * (1 - p.PEY3 * (ay < 0 ? -1 : 1)) * p.LEY;
  if (ey > 1) ey = 1;
  const double by = kya / (cy * dy);
  return dy * std::sin(cy * std::atan(by * ay - ey * (by * ay - std::atan(by * ay)))) + svy;
}

// Pure-slip Fx0 (Pacejka 2012 eqs. 4.E9-4.E18), zero camber.
double HandFx0(const MfParams& p, double fz, double kappa) {
  const double fz0 = p.FNOMIN * p.LFZO, dfz = (fz - fz0) / fz0;
  const double kx = kappa + (p.PHX1 + p.PHX2 * dfz) * p.LHX;
  const double cx = p.PCX1 * p.LCX;
  const double dx = (p.PDX1 + p.PDX2 * dfz) * p.LMUX * fz;
  double ex = (p.PEX1 + p.PEX2 * dfz + p.PEX3 * dfz * dfz) * (1 - p.PEX4 * (kx < 0 ? -1 : 1)) * p.LEX;
  if (ex > 1) ex = 1;
  const double kxk = fz * (p.PKX1 + p.PKX2 * dfz) * std::exp(p.PKX3 * dfz) * p.LKX;
  const double bx = kxk / (cx * dx);
  const double svx = fz * (p.PVX1 + p.PVX2 * dfz) * p.LVX * p.LMUX;
  return dx * std::sin(cx * std::atan(bx * kx - ex * (bx * kx - std::atan(bx * kx)))) + svx;
}

MfOutput Eval(const MfParams& p, double fz, double alpha_deg, double kappa, double mu = 1) {
  MfInput in;
  in.fz_n = fz;
  in.alpha_rad = alpha_deg * kDeg;
  in.kappa = kappa;
  in.vx_mps = 16.7;
  in.friction = mu;
  return MfSteadyState(p, in);
}

// The evaluations differ only in rounding: relative 1e-12.
constexpr double kRelTol = 1e-12;

TEST(MagicFormula, PureLateralMatchesHandEvaluation) {
  const MfParams p = test::ShippedTyre();
  for (double fz : {2000.0, 4000.0, 6000.0}) {
    for (double a : {-12.0, -4.0, -1.0, 0.5, 2.0, 6.0, 15.0}) {
      const double expect = HandFy0(p, fz, a * kDeg);
      EXPECT_NEAR(Eval(p, fz, a, 0).fy_n, expect, kRelTol * std::fabs(expect) + 1e-9)
          << "Fz " << fz << " alpha " << a;
    }
  }
}

TEST(MagicFormula, PureLongitudinalMatchesHandEvaluation) {
  const MfParams p = test::ShippedTyre();
  for (double fz : {2000.0, 4000.0, 6000.0}) {
    for (double k : {-0.5, -0.1, -0.02, 0.0, 0.01, 0.05, 0.2, 0.8}) {
      const double expect = HandFx0(p, fz, k);
      EXPECT_NEAR(Eval(p, fz, 0, k).fx_n, expect, kRelTol * std::fabs(expect) + 1e-9)
          << "Fz " << fz << " kappa " << k;
    }
  }
}

TEST(MagicFormula, StiffnessesMatchClosedFormAndSlope) {
  const MfParams p = test::ShippedTyre();
  // Kya = PKY1 Fz0 sin(2 atan(Fz / (PKY2 Fz0))) at Fz = Fz0 (MF 5.2 form).
  const double kya = p.PKY1 * 4000 * std::sin(2 * std::atan(1 / p.PKY2));
  EXPECT_NEAR(MfCorneringStiffness(p, 4000), kya, 1e-9 * std::fabs(kya));
  // Published value for this set: about -46 kN/rad at the nominal load
  // (Pacejka 2006 Fig. 4.x); a transcription error would move it far.
  EXPECT_NEAR(kya, -4.6e4, 0.1e4);
  // The curve's slope at the origin equals the stiffness (central difference,
  // the offsets shift the curve, so differentiate about alpha = -SHy).
  const double h = 1e-5;
  const double shy = p.PHY1;
  const double slope = (HandFy0(p, 4000, -shy + h) - HandFy0(p, 4000, -shy - h)) / (2 * h);
  EXPECT_NEAR(slope, kya, 2e-3 * std::fabs(kya));
  const double kxk = MfSlipStiffness(p, 4000);
  EXPECT_NEAR(kxk, 4000 * p.PKX1, 1e-9 * kxk);  // dfz = 0 at the nominal load
}

TEST(MagicFormula, PeakLateralForceNearPublishedShape) {
  const MfParams p = test::ShippedTyre();
  double peak = 0, at = 0;
  for (double a = 0; a <= 20; a += 0.05) {
    const double f = std::fabs(Eval(p, 4000, a, 0).fy_n);
    if (f > peak) peak = f, at = a;
  }
  // |Dy| + |SVy| bounds the peak; it sits at a passenger-car slip angle.
  EXPECT_GT(peak, 0.9 * std::fabs(p.PDY1) * 4000);
  EXPECT_LT(peak, 1.05 * std::fabs(p.PDY1) * 4000 + std::fabs(p.PVY1) * 4000);
  EXPECT_GT(at, 5.0);
  EXPECT_LT(at, 15.0);
}

// A copy with every offset and asymmetry term zeroed: the curves must then be
// exactly odd in slip.
MfParams Symmetric(MfParams p) {
  p.PHX1 = p.PHX2 = p.PVX1 = p.PVX2 = p.PEX4 = p.RHX1 = 0;
  p.PHY1 = p.PHY2 = p.PVY1 = p.PVY2 = p.PVY3 = p.PVY4 = p.PEY3 = p.PEY4 = 0;
  p.RHY1 = p.RHY2 = p.RVY1 = p.RVY2 = p.RVY3 = p.RBY3 = 0;
  p.QHZ1 = p.QHZ2 = p.QHZ3 = p.QHZ4 = p.QDZ6 = p.QDZ7 = p.SSZ1 = p.SSZ2 = 0;
  p.QEZ4 = 0;  // makes the trail curve itself asymmetric: Et depends on atan(Bt Ct at)
  return p;
}

TEST(MagicFormula, SymmetricSetIsOddInSlip) {
  const MfParams p = Symmetric(test::ShippedTyre());
  for (double a : {0.5, 3.0, 9.0}) {
    for (double k : {0.0, 0.03, 0.2}) {
      const MfOutput pos = Eval(p, 4000, a, k), neg = Eval(p, 4000, -a, k);
      EXPECT_DOUBLE_EQ(pos.fy_n, -neg.fy_n);
      EXPECT_DOUBLE_EQ(pos.fx_n, neg.fx_n);
      EXPECT_NEAR(pos.mz_nm, -neg.mz_nm, 1e-9);
      const MfOutput kneg = Eval(p, 4000, a, -k);
      EXPECT_DOUBLE_EQ(Eval(p, 4000, a, k).fx_n, -kneg.fx_n);
    }
  }
  // ISO-W sign: positive slip angle gives negative lateral force (PKY1 < 0).
  EXPECT_LT(Eval(p, 4000, 2, 0).fy_n, 0);
  EXPECT_GT(Eval(p, 4000, 2, 0).mz_nm, 0);  // aligning: turns the wheel toward its motion
}

TEST(MagicFormula, CombinedSlipStaysWithinFrictionBounds) {
  const MfParams p = test::ShippedTyre();
  for (double fz : {2000.0, 4000.0, 7000.0}) {
    const double fz0 = p.FNOMIN, dfz = (fz - fz0) / fz0;
    const double mux = (p.PDX1 + p.PDX2 * dfz), muy = std::fabs(p.PDY1 + p.PDY2 * dfz);
    for (double a = -20; a <= 20; a += 2.5) {
      for (double k = -0.8; k <= 0.8; k += 0.1) {
        const MfOutput c = Eval(p, fz, a, k);
        const MfOutput px = Eval(p, fz, 0, k), py = Eval(p, fz, a, 0);
        // Combined slip only takes force away: |Fx| <= |Fx0|, and |Fy| <= |Fy0|
        // plus the kappa-induced ply-steer force SVyk, bounded by DVyk.
        const double dvyk = std::fabs(p.RVY1 + p.RVY2 * dfz) * muy * fz;
        EXPECT_LE(std::fabs(c.fx_n), std::fabs(px.fx_n) * 1.0001 + 1.0) << a << " " << k;
        EXPECT_LE(std::fabs(c.fy_n), std::fabs(py.fy_n) * 1.0001 + dvyk) << a << " " << k;
        // And the resultant stays inside the friction ellipse, widened only by
        // the vertical shift SVy of the pure curve (+1 % for the curvature E).
        const double svy = std::fabs(p.PVY1 + p.PVY2 * dfz) / muy;
        const double e = std::hypot(c.fx_n / (mux * fz), c.fy_n / (muy * fz));
        EXPECT_LE(e, 1.01 + svy) << a << " " << k;
      }
    }
  }
}

TEST(MagicFormula, RoadFrictionScalesPeakForces) {
  const MfParams p = test::ShippedTyre();
  double peak1 = 0, peak05 = 0, peakx1 = 0, peakx05 = 0;
  for (double a = 0; a <= 30; a += 0.1) {
    peak1 = std::max(peak1, std::fabs(Eval(p, 4000, a, 0, 1.0).fy_n));
    peak05 = std::max(peak05, std::fabs(Eval(p, 4000, a, 0, 0.5).fy_n));
  }
  for (double k = 0; k <= 1; k += 0.005) {
    peakx1 = std::max(peakx1, Eval(p, 4000, 0, k, 1.0).fx_n);
    peakx05 = std::max(peakx05, Eval(p, 4000, 0, k, 0.5).fx_n);
  }
  EXPECT_NEAR(peak05 / peak1, 0.5, 0.01);
  EXPECT_NEAR(peakx05 / peakx1, 0.5, 0.01);
  // The cornering stiffness does not depend on friction (LMUY cancels in By*Cy*Dy).
  const double s1 = Eval(p, 4000, 0.1, 0, 1.0).fy_n - Eval(p, 4000, -0.1, 0, 1.0).fy_n;
  const double s05 = Eval(p, 4000, 0.1, 0, 0.5).fy_n - Eval(p, 4000, -0.1, 0, 0.5).fy_n;
  EXPECT_NEAR(s05 / s1, 1.0, 0.02);
}

TEST(MagicFormula, NoLoadNoForce) {
  const MfParams p = test::ShippedTyre();
  const MfOutput o = Eval(p, 0, 5, 0.1);
  EXPECT_EQ(o.fx_n, 0);
  EXPECT_EQ(o.fy_n, 0);
  EXPECT_EQ(o.mz_nm, 0);
}

TEST(MagicFormula, RollingRadiusAndRelaxationArePlausible) {
  const MfParams p = test::ShippedTyre();
  const double re = MfEffectiveRollingRadius(p, 4000);
  EXPECT_LT(re, p.UNLOADED_RADIUS);
  EXPECT_GT(re, MfLoadedRadius(p, 4000));  // Re lies between loaded and free radius
  const MfRelaxation r = MfRelaxationLengths(p, 4000);
  EXPECT_NEAR(r.sigma_kappa_m, MfSlipStiffness(p, 4000) / p.LONGITUDINAL_STIFFNESS, 1e-12);
  EXPECT_NEAR(r.sigma_alpha_m, std::fabs(MfCorneringStiffness(p, 4000)) / p.LATERAL_STIFFNESS, 1e-12);
}

}  // namespace
}  // namespace lksim

