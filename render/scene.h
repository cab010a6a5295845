#pragma once
// Stage one of rendering (MuJoCo's mjv_updateScene): a pure function from the
// simulation's parameters and telemetry to what is to be drawn, with no GL.
// Units are metres in the ground frame (x, y on the road plane, z up), the
// same frame as the simulation's.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "simulation.h"

namespace lksim {

using Vec3f = Eigen::Vector3f;
using Mat4f = Eigen::Matrix4f;

struct ColoredVertex {
  float x, y, z;
  float r, g, b;
};

enum class CameraKind { kChase, kTop, kOrbit };

struct CameraSpec {
  CameraKind kind = CameraKind::kChase;
  int width_px = 1280, height_px = 720;
  float top_view_width_m = 60;  // top view: metres across the image width
  // Top view: the view's centre leads the car along its heading by this
  // share of half the view's smaller side, so the path ahead shows.
  float top_view_lead = 0.4f;
  float orbit_yaw_rad = 2.4f, orbit_pitch_rad = 0.35f, orbit_distance_m = 12;  // orbit: about the car
  // Where the car (the point looked at) lands across the image, as a share
  // of its width: 0.5 the middle; the HUD moves it to the middle of the
  // space its charts leave (HudFreeCentreX).
  float view_centre_x = 0.5f;
  // The ground's detail (mottled asphalt and grass, patches) and the trees
  // and bushes; off: flat colours, for analytic pixel checks and diagrams.
  bool ground_detail = true;
};

// Another road user to draw: its outline's place and size (the renderer fits
// its mesh to it), and what the car made of it.
struct TargetDraw {
  bool motorcycle = false;
  float x_m = 0, y_m = 0, heading_rad = 0, length_m = 0, width_m = 0;
  float wheel_angle_rad = 0;  // its wheels' roll, distance / radius
};

struct Scene {
  Mat4f view = Mat4f::Identity(), projection = Mat4f::Identity();
  Vec3f eye = Vec3f::Zero();
  std::vector<ColoredVertex> ground;  // flat geometry, triangles: road, markings, path, markers, trees
  std::vector<ColoredVertex> overlay;  // the same, drawn translucent over the ground: the trail
  Mat4f body_pose = Mat4f::Identity();        // model -> ground frame
  std::array<Mat4f, 4> wheel_pose{};          // wheel model (centred on its hub) -> ground frame
  std::vector<TargetDraw> targets;            // other road users (their footprints are in `ground`)
  bool ldw_warning = false;
  bool lane_departure = false;
  // Distance fog toward the horizon, m from the eye (the top view has none).
  float fog_start_m = 80, fog_end_m = 400;
};

// Wheel hub positions in the model frame (x forward, y left, z up, origin on
// the ground under the CG): the renderer centres each wheel mesh on these.
std::array<Vec3f, 4> WheelHubs(const VehicleParams& v);

// `trail` is the path driven so far (CG x, y), oldest first.
Scene BuildScene(const Params& p, const Telemetry& now, const std::vector<Eigen::Vector2f>& trail,
                 const CameraSpec& cam);

// Camera matrices (column-major, OpenGL conventions).
Mat4f LookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& up);
Mat4f Perspective(float fovy_rad, float aspect, float near_m, float far_m);
Mat4f Orthographic(float left, float right, float bottom, float top, float near_m, float far_m);

// The predicted path used for TLC: the present motion on a circle of the
// present curvature, sampled every 0.1 s up to `horizon_s`.
std::vector<Eigen::Vector2f> PredictedPath(const VehicleState& v, double horizon_s);

}  // namespace lksim
