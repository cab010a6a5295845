#include "render/frame.h"

#include "render/hud.h"

namespace lksim {

std::vector<Eigen::Vector2f> TrailOf(const std::vector<Telemetry>& h) {
  std::vector<Eigen::Vector2f> pts;
  for (const Telemetry& t : h) {
    const Eigen::Vector2f p(static_cast<float>(t.vehicle.x_m), static_cast<float>(t.vehicle.y_m));
    if (pts.empty() || (p - pts.back()).norm() > 0.25f) pts.push_back(p);
  }
  return pts;
}

void ComposeFrame(Renderer& r, ImGuiLayer& ui, const FrameInput& in) {
  r.Resize(in.camera.width_px, in.camera.height_px);
  CameraSpec camera = in.camera;
  if (in.hud) camera.view_centre_x = HudFreeCentreX(r.width(), r.height());
  // Under the HUD's opaque boxes the scene would be shaded for nothing.
  r.Draw(BuildScene(*in.params, in.history->back(), in.trail, camera),
         in.hud ? HudBoxes(r.width(), r.height()) : std::vector<ScreenBox>{});
  if (!in.hud) return;
  r.BindFramebuffer();
  ui.BeginFrame(r.width(), r.height());
  DrawHud(*in.params, *in.history, r.width(), r.height());
  ui.EndFrame();
}

}  // namespace lksim
