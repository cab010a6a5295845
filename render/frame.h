#pragma once
// One frame as users see it: the 3D scene, then the HUD over it, in the
// renderer's FBO. The headless commands read it back; the window blits it.
#include <Eigen/Core>
#include <vector>

#include "render/imgui_layer.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace lksim {

struct FrameInput {
  const Params* params = nullptr;
  const std::vector<Telemetry>* history = nullptr;  // oldest first; the last is "now"
  std::vector<Eigen::Vector2f> trail;               // the CG path so far
  CameraSpec camera;
  bool hud = true;
};

void ComposeFrame(Renderer& r, ImGuiLayer& ui, const FrameInput& in);

// The CG path of a history, thinned to one point per 0.25 m.
std::vector<Eigen::Vector2f> TrailOf(const std::vector<Telemetry>& history);

}  // namespace lksim
