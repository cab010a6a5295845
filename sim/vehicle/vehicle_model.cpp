#include "vehicle/vehicle_model.h"

#include <cmath>
#include <complex>

#include "angles.h"
#include "integrator.h"
#include "tyre/tyre.h"

namespace lksim {
namespace {

// Low-speed slip damping (Pacejka 2006 §7.2.2, k_Vlow0 = 770 N s/m): keeps the
// transient slip states damped when the |vx|/sigma term vanishes near standstill.
constexpr double kLowSpeedDampingNspm = 770.0;

double SmoothSign(double x, double width) { return std::tanh(x / width); }

// Wheel positions in the body frame, left wheels at +y.
std::array<double, 4> WheelX(const VehicleParams& p) {
  return {p.cg_to_front_axle_m, p.cg_to_front_axle_m, -p.cg_to_rear_axle_m, -p.cg_to_rear_axle_m};
}
std::array<double, 4> WheelY(const VehicleParams& p) {
  return {p.track_front_m / 2, -p.track_front_m / 2, p.track_rear_m / 2, -p.track_rear_m / 2};
}

// Wheel-centre velocity, body frame, rotated into the wheel frame by the
// steer angle's cosine c and sine sn.
void WheelFrameVelocity(const VehicleState& s, double px, double py, double c, double sn, double* vxw, double* vyw) {
  const double vbx = s.vx_mps - s.yaw_rate_radps * py;
  const double vby = s.vy_mps + s.yaw_rate_radps * px;
  *vxw = c * vbx + sn * vby;
  *vyw = -sn * vbx + c * vby;
}

}  // namespace

void WheelCentreVelocity(const VehicleParams& p, const VehicleState& s, double delta, int wheel, double* vxw,
                         double* vyw) {
  const bool front = wheel < 2;
  WheelFrameVelocity(s, WheelX(p)[wheel], WheelY(p)[wheel], front ? std::cos(delta) : 1.0,
                     front ? std::sin(delta) : 0.0, vxw, vyw);
}

VehicleState::Vec VehicleState::Pack() const {
  Vec v;
  v[kVx] = vx_mps, v[kVy] = vy_mps, v[kYawRate] = yaw_rate_radps;
  v[kX] = x_m, v[kY] = y_m, v[kYaw] = yaw_rad;
  for (int i = 0; i < 4; ++i)
    v[kWheelSpeed + i] = wheel_speed_radps[i], v[kKappa + i] = kappa_t[i], v[kTanAlpha + i] = tan_alpha_t[i];
  v[kAxLt] = ax_lt_mps2, v[kAyLt] = ay_lt_mps2;
  return v;
}

void VehicleState::Unpack(const Vec& v) {
  vx_mps = v[kVx], vy_mps = v[kVy], yaw_rate_radps = v[kYawRate];
  x_m = v[kX], y_m = v[kY], yaw_rad = v[kYaw];
  for (int i = 0; i < 4; ++i)
    wheel_speed_radps[i] = v[kWheelSpeed + i], kappa_t[i] = v[kKappa + i], tan_alpha_t[i] = v[kTanAlpha + i];
  ax_lt_mps2 = v[kAxLt], ay_lt_mps2 = v[kAyLt];
}

const char* VehicleState::Name(int index) {
  static const char* const kNames[kSize] = {
      "vx_mps", "vy_mps", "yaw_rate_radps", "wheel_speed_fl_radps", "wheel_speed_fr_radps",
      "wheel_speed_rl_radps", "wheel_speed_rr_radps", "x_m", "y_m", "yaw_rad",
      "kappa_fl", "kappa_fr", "kappa_rl", "kappa_rr",
      "tan_alpha_fl", "tan_alpha_fr", "tan_alpha_rl", "tan_alpha_rr",
      "load_transfer_ax_mps2", "load_transfer_ay_mps2"};
  static_assert(kAyLt == 19, "kNames follows the Index order");
  return index >= 0 && index < kSize ? kNames[index] : "?";
}

std::array<double, 4> StaticWheelLoads(const VehicleParams& p) {
  const double w = p.mass_kg * p.gravity_mps2, l = p.wheelbase_m();
  const double front = w * p.cg_to_rear_axle_m / (2 * l);
  const double rear = w * p.cg_to_front_axle_m / (2 * l);
  return {front, front, rear, rear};
}

VehicleState VehicleAtSpeed(const VehicleParams& p, double speed_mps) {
  VehicleState s;
  s.vx_mps = speed_mps;
  const auto fz = StaticWheelLoads(p);
  for (int i = 0; i < 4; ++i) {
    const Tyre& t = i < 2 ? *p.tyre_front : *p.tyre_rear;
    s.wheel_speed_radps[i] = speed_mps / t.EffectiveRollingRadius(fz[i]);
  }
  return s;
}

VehicleState::Vec VehicleDerivative(const VehicleParams& p, const VehicleState& s,
                                    const VehicleInputs& u, VehicleOutputs* out, VehicleStiffJacobian* jac) {
  const double m = p.mass_kg, h = p.cg_height_m, l = p.wheelbase_m();
  const double a = p.cg_to_front_axle_m, b = p.cg_to_rear_axle_m;
  const double r = s.yaw_rate_radps;

  // Quasi-static loads from the lagged accelerations (docs/model.md, "Loads").
  const auto fz_static = StaticWheelLoads(p);
  const double dlong = m * s.ax_lt_mps2 * h / (2 * l);
  const double dlat_f = m * s.ay_lt_mps2 * h * b / (l * p.track_front_m);
  const double dlat_r = m * s.ay_lt_mps2 * h * a / (l * p.track_rear_m);
  const std::array<double, 4> fz = {
      fz_static[0] - dlong - dlat_f, fz_static[1] - dlong + dlat_f,
      fz_static[2] + dlong - dlat_r, fz_static[3] + dlong + dlat_r};

  const std::array<double, 4> px = WheelX(p), py = WheelY(p);
  const double cd = std::cos(u.road_wheel_angle_rad), sd = std::sin(u.road_wheel_angle_rad);

  VehicleState::Vec d = VehicleState::Vec::Zero();
  double sum_fx = 0, sum_fy = 0, sum_mz = 0;
  for (int i = 0; i < 4; ++i) {
    const bool front = i < 2;
    const Tyre& tp = front ? *p.tyre_front : *p.tyre_rear;
    const double c = front ? cd : 1.0, sn = front ? sd : 0.0;
    double vxw, vyw;
    WheelFrameVelocity(s, px[i], py[i], c, sn, &vxw, &vyw);
    const double fzi = std::max(fz[i], 0.0);
    const double re = tp.EffectiveRollingRadius(fzi);
    const double omega = s.wheel_speed_radps[i];

    TyreInput in;
    in.fz_n = fzi;
    in.kappa = s.kappa_t[i];
    in.alpha_rad = std::atan(s.tan_alpha_t[i]);
    in.vx_mps = vxw;
    in.friction = u.friction;
    // Only the front tyres' Mz acts (on the steering); the rear's is shown.
    in.aligning_moment = front || (out != nullptr && out->rear_aligning_moments);
    in.slip_slope = jac != nullptr;
    // A tyre on the other side of the car from the one measured is its mirror
    // image (TYRESIDE): slip angle in and lateral force and moment out flip
    // sign, so ply-steer and conicity offsets cancel across an axle.
    const bool left_wheel = i == kFL || i == kRL;
    const double mirror = left_wheel == tp.IsLeft() ? 1.0 : -1.0;
    in.alpha_rad *= mirror;
    TyreOutput f = tp.Forces(in);
    f.fy_n *= mirror;
    f.mz_nm *= mirror;
    in.alpha_rad *= mirror;
    double fx = f.fx_n, fy = f.fy_n;

    // Transient slip: sigma * d(slip)/dt + |vx| * slip = slip velocity.
    const TyreRelaxation relax = fzi > 0 ? tp.Relaxation(fzi, f.slip_stiffness_n, f.cornering_stiffness_nprad)
                                         : tp.Relaxation(fzi);
    const double vsx = vxw - re * omega;
    const double avx = std::fabs(vxw);
    d[VehicleState::kKappa + i] = (-vsx - avx * s.kappa_t[i]) / relax.sigma_kappa_m;
    d[VehicleState::kTanAlpha + i] = (vyw - avx * s.tan_alpha_t[i]) / relax.sigma_alpha_m;
    double k_low = 0;
    if (avx < tp.LowSpeed()) {
      k_low = 0.5 * kLowSpeedDampingNspm * (1 + std::cos(kPi * avx / tp.LowSpeed()));
      fx -= k_low * vsx;
      fy -= k_low * vyw;
    }

    // Wheel spin: J * domega/dt = T_drive - T_brake * sgn(omega) - Fx * R_loaded + My.
    const double inertia = front ? p.wheel_inertia_front_kgm2 : p.wheel_inertia_rear_kgm2;
    const double brake_sign = u.brake_torque_nm[i] == 0 ? 0.0 : SmoothSign(omega, 0.05);
    const double brake = u.brake_torque_nm[i] * brake_sign;
    const double loaded_radius = tp.LoadedRadius(fzi);
    d[VehicleState::kWheelSpeed + i] = (u.drive_torque_nm[i] - brake - fx * loaded_radius + f.my_nm) / inertia;
    if (jac) {
      WheelSlipJacobian& w = jac->wheel[i];
      w.dkappa_dkappa = -avx / relax.sigma_kappa_m;
      w.dkappa_domega = re / relax.sigma_kappa_m;
      // A slope past the force peak (< 0) makes the spin grow: a real,
      // slow instability that the explicit part follows; only the
      // stabilising slope goes into the implicit block.
      w.domega_dkappa = -loaded_radius * std::max(f.dfx_dkappa_n, 0.0) / inertia;
      const double brake_slope = u.brake_torque_nm[i] * (1 - brake_sign * brake_sign) / 0.05;
      w.domega_domega = -(loaded_radius * k_low * re + brake_slope) / inertia;
      w.dalpha_dalpha = -avx / relax.sigma_alpha_m;
    }

    // Tyre forces into the body frame.
    const double fbx = c * fx - sn * fy;
    const double fby = sn * fx + c * fy;
    sum_fx += fbx;
    sum_fy += fby;
    sum_mz += px[i] * fby - py[i] * fbx;

    if (out) {
      WheelOutputs& w = out->wheel[i];
      w.fz_n = fzi;
      w.kappa = s.kappa_t[i];
      w.alpha_rad = in.alpha_rad;
      w.fx_n = fx;
      w.fy_n = fy;
      w.mz_nm = f.mz_nm;
      w.radius_eff_m = re;
    }
  }

  // Body: m(dvx/dt - vy*r) = sum Fx, m(dvy/dt + vx*r) = sum Fy, Jz*dr/dt = sum Mz.
  const double ax = sum_fx / m, ay = sum_fy / m;
  d[VehicleState::kVx] = ax + s.vy_mps * r;
  d[VehicleState::kVy] = ay - s.vx_mps * r;
  d[VehicleState::kYawRate] = sum_mz / p.yaw_inertia_kgm2;
  const double cpsi = std::cos(s.yaw_rad), spsi = std::sin(s.yaw_rad);
  d[VehicleState::kX] = s.vx_mps * cpsi - s.vy_mps * spsi;
  d[VehicleState::kY] = s.vx_mps * spsi + s.vy_mps * cpsi;
  d[VehicleState::kYaw] = r;
  d[VehicleState::kAxLt] = (ax - s.ax_lt_mps2) / kLoadTransferLagS;
  d[VehicleState::kAyLt] = (ay - s.ay_lt_mps2) / kLoadTransferLagS;
  if (out) {
    out->ax_mps2 = ax;
    out->ay_mps2 = ay;
  }
  return d;
}

void SolveVehicleStiff(const VehicleStiffJacobian& j, double gh, VehicleState::Vec& v) {
  for (int i = 0; i < 4; ++i) {
    const WheelSlipJacobian& w = j.wheel[i];
    // The 2x2 block of (kappa', omega), by Cramer's rule; tan(alpha') alone.
    const double a11 = 1 - gh * w.dkappa_dkappa, a12 = -gh * w.dkappa_domega;
    const double a21 = -gh * w.domega_dkappa, a22 = 1 - gh * w.domega_domega;
    const int kappa = VehicleState::kKappa + i, omega = VehicleState::kWheelSpeed + i;
    const double rk = v[kappa], rw = v[omega];
    const double det = a11 * a22 - a12 * a21;
    v[kappa] = (rk * a22 - a12 * rw) / det;
    v[omega] = (a11 * rw - a21 * rk) / det;
    v[VehicleState::kTanAlpha + i] /= 1 - gh * w.dalpha_dalpha;
  }
  v[VehicleState::kAxLt] /= 1 + gh / kLoadTransferLagS;
  v[VehicleState::kAyLt] /= 1 + gh / kLoadTransferLagS;
}

bool Rk4StableFor(const VehicleStiffJacobian& j, double h) {
  for (const WheelSlipJacobian& w : j.wheel) {
    // The blocks' eigenvalues lie in the left half plane (the Jacobian keeps
    // only stabilising slopes), where RK4 is stable within |h lambda| < 2.6:
    // a bound on |lambda| spares the exact check in ordinary driving.
    const double half_trace = 0.5 * std::fabs(w.dkappa_dkappa + w.domega_domega);
    const double det = std::fabs(w.dkappa_dkappa * w.domega_domega - w.dkappa_domega * w.domega_dkappa);
    const double bound = half_trace + std::sqrt(half_trace * half_trace + det);
    if (h * std::max(bound, std::fabs(w.dalpha_dalpha)) < 2.6) continue;
    std::complex<double> l1, l2;
    Eigenvalues2x2(w.dkappa_dkappa, w.dkappa_domega, w.domega_dkappa, w.domega_domega, &l1, &l2);
    if (Rk4Amplification(h * l1) > 1 || Rk4Amplification(h * l2) > 1) return false;
    if (Rk4Amplification(h * w.dalpha_dalpha) > 1) return false;
  }
  return Rk4Amplification(-h / kLoadTransferLagS) <= 1;
}

void StepVehicle(const VehicleParams& p, VehicleState& s, const VehicleInputs& u, double dt_s) {
  VehicleState tmp = s;
  VehicleStiffJacobian jac;
  const VehicleState::Vec f0 = VehicleDerivative(p, s, u, nullptr, &jac);
  auto f = [&](const VehicleState::Vec& y) {
    tmp.Unpack(y);
    return VehicleDerivative(p, tmp, u);
  };
  if (Rk4StableFor(jac, dt_s)) {
    s.Unpack(Rk4Step(s.Pack(), f0, dt_s, f));
    return;
  }
  s.Unpack(RosenbrockWStep(kRos34Pw2, s.Pack(), f0, dt_s, f, [&](VehicleState::Vec v) {
    SolveVehicleStiff(jac, kRos34Pw2.gamma * dt_s, v);
    return v;
  }));
}

}  // namespace lksim
