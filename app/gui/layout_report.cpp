// The layout as ImGui laid it out this frame, for the layout tests: every
// visible top-level window's rectangle, how wide its contents are against the
// width it gives them (wider means a cut label), and the columns' sections.
#include <imgui.h>
#include <imgui_internal.h>

#include <nlohmann/json.hpp>

#include "panels.h"

namespace lksim {
namespace {

nlohmann::json Rect(float x0, float y0, float x1, float y1) { return {x0, y0, x1, y1}; }
nlohmann::json Rect(const PixelRect& r) { return Rect(r.x0, r.y0, r.x1, r.y1); }

}  // namespace

std::string LayoutReportJson(const UiState& ui, const Session& s) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  nlohmann::json windows = nlohmann::json::array();
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->WasActive || w->Hidden || (w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip)))
      continue;
    const ImRect& content = w->ContentRegionRect;
    windows.push_back({{"name", w->Name},
                       {"rect", Rect(w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x, w->Pos.y + w->Size.y)},
                       {"content_width", w->ContentSize.x},
                       {"available_width", content.GetWidth()},
                       {"scroll_max_y", w->ScrollMax.y},
                       {"overlay", w->Name == std::string("Keys") || w->Name == std::string("Notices")}});
  }
  nlohmann::json panels = nlohmann::json::array();
  for (const PanelRect& p : ui.panels)
    panels.push_back({{"name", p.name}, {"column", p.left_column ? "left" : "right"}, {"open", p.open}, {"rect", Rect(p.rect)}});
  const ImVec2 d = g.IO.DisplaySize;
  return nlohmann::json{{"display", {d.x, d.y}},
                        {"view", Rect(ui.layout.view)},
                        {"windows", windows},
                        {"panels", panels},
                        {"speed_slider", Rect(ui.speed_slider)},
                        {"speed_factor", s.speed_factor},
                        {"camera", ui.camera.kind == CameraKind::kChase ? "chase"
                                   : ui.camera.kind == CameraKind::kTop ? "top"
                                                                        : "orbit"}}
      .dump(1);
}

}  // namespace lksim
