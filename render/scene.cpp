#include "render/scene.h"

#include <Eigen/Geometry>
#include <cmath>

#include "lks/lane_keeping.h"

namespace lksim {
namespace {

constexpr float kAsphalt[3] = {0.30f, 0.30f, 0.32f};
constexpr float kGrass[3] = {0.32f, 0.52f, 0.28f};
constexpr float kGrassWarn[3] = {0.62f, 0.58f, 0.22f};      // LDW warning: amber-tinted
constexpr float kGrassDeparted[3] = {0.62f, 0.28f, 0.22f};  // departed: red-tinted
constexpr float kWhite[3] = {0.95f, 0.95f, 0.95f};
constexpr float kTrail[3] = {0.15f, 0.45f, 0.95f};
constexpr float kPreview[3] = {1.0f, 0.85f, 0.1f};
constexpr float kPathSafe[3] = {0.2f, 0.85f, 0.3f};
constexpr float kPathWarn[3] = {1.0f, 0.2f, 0.15f};

// A quad strip along a polyline in the ground plane, `half_width` to each side.
void Ribbon(std::vector<ColoredVertex>& out, const std::vector<Eigen::Vector2f>& pts, float half_width, float z,
            const float rgb[3]) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2f d = pts[i + 1] - pts[i];
    if (d.norm() < 1e-6f) continue;
    const Eigen::Vector2f n = Eigen::Vector2f(-d.y(), d.x()).normalized() * half_width;
    const Eigen::Vector2f a = pts[i] + n, b = pts[i] - n, c = pts[i + 1] + n, e = pts[i + 1] - n;
    for (const Eigen::Vector2f& q : {a, b, c, c, b, e}) out.push_back({q.x(), q.y(), z, rgb[0], rgb[1], rgb[2]});
  }
}

// A band of the road between two lateral offsets, from station s0 to s1.
void RoadBand(std::vector<ColoredVertex>& out, const Road& road, double s0, double s1, double step, double e0,
              double e1, float z, const float rgb[3]) {
  for (double s = s0; s < s1; s += step) {
    const double sn = std::min(s + step, s1);
    const RoadPose p = road.PoseAt(s), q = road.PoseAt(sn);
    auto at = [](const RoadPose& r, double e) {
      return Eigen::Vector2f(static_cast<float>(r.x_m - e * std::sin(r.heading_rad)),
                             static_cast<float>(r.y_m + e * std::cos(r.heading_rad)));
    };
    const Eigen::Vector2f a = at(p, e0), b = at(p, e1), c = at(q, e0), d = at(q, e1);
    for (const Eigen::Vector2f& v : {a, b, c, c, b, d}) out.push_back({v.x(), v.y(), z, rgb[0], rgb[1], rgb[2]});
  }
}

// A solid or dashed line of width 0.12 m at lateral offset e (3 m dashes, 9 m period).
void Marking(std::vector<ColoredVertex>& out, const Road& road, double s0, double s1, double e, bool dashed) {
  if (!dashed) {
    RoadBand(out, road, s0, s1, 1.0, e - 0.06, e + 0.06, 0.012f, kWhite);
    return;
  }
  for (double s = std::floor(s0 / 9.0) * 9.0; s < s1; s += 9.0)
    RoadBand(out, road, std::max(s, s0), std::min(s + 3.0, s1), 1.0, e - 0.06, e + 0.06, 0.012f, kWhite);
}

Mat4f Pose(double x, double y, double z, double yaw) {
  Mat4f m = Mat4f::Identity();
  const float c = static_cast<float>(std::cos(yaw)), s = static_cast<float>(std::sin(yaw));
  m(0, 0) = c, m(0, 1) = -s, m(1, 0) = s, m(1, 1) = c;
  m(0, 3) = static_cast<float>(x), m(1, 3) = static_cast<float>(y), m(2, 3) = static_cast<float>(z);
  return m;
}

Mat4f RotY(double a) {
  Mat4f m = Mat4f::Identity();
  const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
  m(0, 0) = c, m(0, 2) = s, m(2, 0) = -s, m(2, 2) = c;
  return m;
}

}  // namespace

Mat4f LookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& up) {
  const Vec3f f = (target - eye).normalized();
  const Vec3f s = f.cross(up).normalized();
  const Vec3f u = s.cross(f);
  Mat4f m = Mat4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Mat4f Perspective(float fovy, float aspect, float n, float f) {
  const float t = 1.0f / std::tan(fovy / 2);
  Mat4f m = Mat4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

Mat4f Orthographic(float l, float r, float b, float t, float n, float f) {
  Mat4f m = Mat4f::Identity();
  m(0, 0) = 2 / (r - l);
  m(1, 1) = 2 / (t - b);
  m(2, 2) = -2 / (f - n);
  m(0, 3) = -(r + l) / (r - l);
  m(1, 3) = -(t + b) / (t - b);
  m(2, 3) = -(f + n) / (f - n);
  return m;
}

std::array<Vec3f, 4> WheelHubs(const VehicleParams& v) {
  const float r = static_cast<float>(v.tyre_front.UNLOADED_RADIUS);
  const float a = static_cast<float>(v.cg_to_front_axle_m), b = static_cast<float>(v.cg_to_rear_axle_m);
  const float tf = static_cast<float>(v.track_front_m) / 2, tr = static_cast<float>(v.track_rear_m) / 2;
  return {Vec3f(a, tf, r), Vec3f(a, -tf, r), Vec3f(-b, tr, r), Vec3f(-b, -tr, r)};
}

std::vector<Eigen::Vector2f> PredictedPath(const VehicleState& v, double horizon_s) {
  std::vector<Eigen::Vector2f> pts;
  const double speed = std::hypot(v.vx_mps, v.vy_mps);
  double heading = v.yaw_rad + std::atan2(v.vy_mps, std::max(v.vx_mps, 0.1));
  double x = v.x_m, y = v.y_m;
  const double dt = 0.1;
  pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
  for (double t = 0; t < horizon_s - 1e-9; t += dt) {
    // Exact circular arc over dt at the present yaw rate.
    const double dpsi = v.yaw_rate_radps * dt;
    const double mid = heading + dpsi / 2;
    const double chord = std::fabs(dpsi) < 1e-9 ? speed * dt : 2 * speed / v.yaw_rate_radps * std::sin(dpsi / 2);
    x += chord * std::cos(mid);
    y += chord * std::sin(mid);
    heading += dpsi;
    pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
  }
  return pts;
}

Scene BuildScene(const Params& p, const Telemetry& now, const std::vector<Eigen::Vector2f>& trail,
                 const CameraSpec& cam) {
  Scene sc;
  const VehicleState& v = now.vehicle;
  const Road& road = p.road;
  const double half = road.lane_width_m() / 2;
  sc.ldw_warning = now.ldw_warning;
  sc.lane_departure = now.lane_departure;

  // Cameras.
  const float aspect = static_cast<float>(cam.width_px) / static_cast<float>(cam.height_px);
  double s_lo, s_hi;
  if (cam.kind == CameraKind::kChase) {
    const float c = static_cast<float>(std::cos(v.yaw_rad)), s = static_cast<float>(std::sin(v.yaw_rad));
    const Vec3f car(static_cast<float>(v.x_m), static_cast<float>(v.y_m), 0);
    sc.eye = car + Vec3f(-9 * c, -9 * s, 3.6f);
    sc.view = LookAt(sc.eye, car + Vec3f(8 * c, 8 * s, 0.5f), Vec3f(0, 0, 1));
    sc.projection = Perspective(0.9f, aspect, 0.3f, 400.0f);
    s_lo = now.station_m - 40;
    s_hi = now.station_m + 220;
  } else if (cam.kind == CameraKind::kOrbit) {
    const Vec3f car(static_cast<float>(v.x_m), static_cast<float>(v.y_m), 0.6f);
    const float cp = std::cos(cam.orbit_pitch_rad), sp = std::sin(cam.orbit_pitch_rad);
    const float yaw = cam.orbit_yaw_rad + static_cast<float>(v.yaw_rad);
    sc.eye = car + cam.orbit_distance_m * Vec3f(cp * std::cos(yaw), cp * std::sin(yaw), sp);
    sc.view = LookAt(sc.eye, car, Vec3f(0, 0, 1));
    sc.projection = Perspective(0.9f, aspect, 0.3f, 400.0f);
    s_lo = now.station_m - 120;
    s_hi = now.station_m + 220;
  } else {
    const float w = cam.top_view_width_m, h = w / aspect;
    sc.eye = Vec3f(static_cast<float>(v.x_m), static_cast<float>(v.y_m), 100);
    sc.view = LookAt(sc.eye, Vec3f(sc.eye.x(), sc.eye.y(), 0), Vec3f(0, 1, 0));
    sc.projection = Orthographic(-w / 2, w / 2, -h / 2, h / 2, 1, 200);
    const double reach = std::hypot(w, h);
    s_lo = now.station_m - reach;
    s_hi = now.station_m + reach;
  }
  s_lo = std::max(s_lo, -50.0);

  // Road: asphalt over the lane, 0.5 m shoulders, and a neighbouring lane
  // beyond a dashed edge; the edge lines; the trail, path and markers above.
  // Grass around the car (tinted by the LDW warning and after a departure),
  // under everything else.
  {
    const float* grass = sc.lane_departure ? kGrassDeparted : sc.ldw_warning ? kGrassWarn : kGrass;
    const float cx = static_cast<float>(v.x_m), cy = static_cast<float>(v.y_m), r = 600;
    const Eigen::Vector2f q[4] = {{cx - r, cy - r}, {cx + r, cy - r}, {cx - r, cy + r}, {cx + r, cy + r}};
    for (int i : {0, 1, 2, 2, 1, 3}) sc.ground.push_back({q[i].x(), q[i].y(), -0.02f, grass[0], grass[1], grass[2]});
  }
  // Each side: a line with a 0.5 m shoulder, a dashed line with the
  // neighbouring lane beyond it, or (road edge) no line and the asphalt
  // ending at the road edge.
  const LaneMarkings& mk = road.markings;
  const LaneBoundaries bounds = road.BoundariesAt(now.station_m);
  auto outer = [&](LaneEdge e, double boundary, double sign) {
    if (e == LaneEdge::kRoadEdge) return boundary;
    return sign * (half + (e == LaneEdge::kDashed ? road.lane_width_m() : 0.0) + 0.5);
  };
  RoadBand(sc.ground, road, s_lo, s_hi, 1.0, outer(mk.right, bounds.right_m, -1), outer(mk.left, bounds.left_m, 1),
           0.0f, kAsphalt);
  if (mk.left != LaneEdge::kRoadEdge) Marking(sc.ground, road, s_lo, s_hi, half, mk.left_dashed());
  if (mk.right != LaneEdge::kRoadEdge) Marking(sc.ground, road, s_lo, s_hi, -half, mk.right_dashed());
  if (mk.left_dashed()) Marking(sc.ground, road, s_lo, s_hi, half + road.lane_width_m(), false);
  if (mk.right_dashed()) Marking(sc.ground, road, s_lo, s_hi, -half - road.lane_width_m(), false);
  Ribbon(sc.ground, trail, 0.07f, 0.02f, kTrail);
  // The predicted path, red when TLC is under the threshold (a crossing soon).
  const double horizon = std::min(now.tlc_s, 5.0);
  Ribbon(sc.ground, PredictedPath(v, std::max(horizon, 0.5)), 0.05f, 0.025f,
         now.tlc_s < p.lks.tlc_threshold_s ? kPathWarn : kPathSafe);
  // Preview point: where the car is in T on its present velocity.
  {
    const double c = std::cos(v.yaw_rad), s = std::sin(v.yaw_rad);
    const double t = PreviewTime(p.lks, p.vehicle, p.eps, std::hypot(v.vx_mps, v.vy_mps));
    const double px = v.x_m + t * (c * v.vx_mps - s * v.vy_mps);
    const double py = v.y_m + t * (s * v.vx_mps + c * v.vy_mps);
    std::vector<Eigen::Vector2f> cross1 = {{float(px - 0.5), float(py)}, {float(px + 0.5), float(py)}};
    std::vector<Eigen::Vector2f> cross2 = {{float(px), float(py - 0.5)}, {float(px), float(py + 0.5)}};
    Ribbon(sc.ground, cross1, 0.12f, 0.03f, kPreview);
    Ribbon(sc.ground, cross2, 0.12f, 0.03f, kPreview);
  }

  // Vehicle body and wheels: steered front wheels, all spinning with their omega.
  sc.body_pose = Pose(v.x_m, v.y_m, 0, v.yaw_rad);
  const auto hubs = WheelHubs(p.vehicle);
  for (int i = 0; i < 4; ++i) {
    Mat4f local = Mat4f::Identity();
    local.block<3, 1>(0, 3) = hubs[i];
    const double steer = i < 2 ? now.road_wheel_angle_rad : 0.0;
    // Spin angle omega * t: exact at constant speed (the integral of omega is
    // not a state), and it keeps every frame a function of one sample.
    const double angle = std::fmod(v.wheel_speed_radps[i] * now.time_s, 2 * 3.14159265358979323846);
    sc.wheel_pose[i] = sc.body_pose * local * Pose(0, 0, 0, steer) * RotY(angle);
  }
  return sc;
}

}  // namespace lksim
