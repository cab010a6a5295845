#pragma once
// Magic Formula 6.1 steady-state tyre forces (Pacejka, Tire and Vehicle
// Dynamics, 2006/2012, ch. 4), in the variant that TNO's MF-Tyre solver and
// MFeval compute; see docs/model.md "Tyre" for every choice made.
//
// Axes and signs (ISO-W, as in the .tir file): x forward along the wheel
// heading, y to the left, z up.
//   kappa     longitudinal slip, -Vsx/|Vcx|, positive when driving.
//   alpha_rad slip angle, atan(Vcy/|Vcx|): positive when the contact point
//             slides to the left, which with PKY1 < 0 gives Fy < 0.
//   gamma_rad inclination (camber) angle, positive leaning to the right.

#include "tyre/mf_params.h"

namespace lksim {

struct MfInput {
  double fz_n = 0;        // vertical load, >= 0 (no force when <= 0)
  double kappa = 0;       // longitudinal slip ratio, -
  double alpha_rad = 0;   // slip angle
  double gamma_rad = 0;   // inclination angle
  double vx_mps = 0;      // wheel-centre forward speed (sign of Mz trail terms, My)
  double friction = 1.0;  // road friction relative to the test surface: scales LMUX, LMUY
  bool aligning_moment = true;  // false: skip Mz (left 0), for callers that do not use it
  bool slip_slope = false;      // true: also dFx/dkappa (MfOutput::dfx_dkappa_n)
};

struct MfOutput {
  double fx_n = 0;   // longitudinal force
  double fy_n = 0;   // lateral force
  double mz_nm = 0;  // self-aligning moment about z
  double my_nm = 0;  // rolling-resistance moment, opposes forward rolling (< 0 for vx > 0)
  double slip_stiffness_n = 0;          // Kxk at this load, N (for relaxation lengths)
  // Local slope dFx/dkappa at this point, N: the pure-slip curve's slope times
  // the combined-slip weight Gxa (whose own kappa dependence is left out); 0
  // outside the file's slip range, where the input is clipped. The plant's
  // linearly implicit step uses it (docs/model.md, "Integration").
  double dfx_dkappa_n = 0;
  double cornering_stiffness_nprad = 0; // Kya at this load and camber, N/rad
};

// Combined-slip forces and moments. Inputs are clipped to the file's ranges.
MfOutput MfSteadyState(const MfParams& p, const MfInput& in);

// Pure-slip longitudinal slip stiffness dFx/dkappa at kappa = 0, N.
double MfSlipStiffness(const MfParams& p, double fz_n);
// Pure-slip cornering stiffness dFy/dalpha at alpha = 0, gamma = 0, N/rad
// (negative for the usual ISO-W sets).
double MfCorneringStiffness(const MfParams& p, double fz_n);

// Relaxation lengths of the first-order transient slip model, m. From PTX/PTY
// when the file has them, else from the slip stiffness over the structural
// stiffness (MF-Tyre 6.2 files), else a fixed 0.3 m / 0.5 m fallback.
struct MfRelaxation {
  double sigma_kappa_m = 0;
  double sigma_alpha_m = 0;
};
MfRelaxation MfRelaxationLengths(const MfParams& p, double fz_n);
// The same from stiffnesses already computed at this load (MfOutput).
MfRelaxation MfRelaxationLengths(const MfParams& p, double fz_n, double kxk_n, double kya_nprad);

// Effective rolling radius Re (MF 6.1 eq. with BREFF, DREFF, FREFF), m: the
// radius for which omega*Re is the forward speed of a free-rolling wheel.
// Falls back to the unloaded radius when the file gives no vertical data.
double MfEffectiveRollingRadius(const MfParams& p, double fz_n);
// True unless the file's TYRESIDE says RIGHT (a file with no TYRESIDE counts
// as a left tyre, as in MF-Tyre).
bool MfIsLeftTyre(const MfParams& p);

// Loaded radius R0 - Fz/Cz, m: the lever arm of Fx about the wheel centre.
double MfLoadedRadius(const MfParams& p, double fz_n);

}  // namespace lksim
