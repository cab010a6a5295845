#include "tyre_explorer.h"

#include <imgui.h>

#include <algorithm>

#include "render/plot.h"
#include "tyre/tyre.h"

namespace lksim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

// Fy-alpha, Fx-kappa and Mz-alpha at each wheel's present load, with a marker
// at the wheel's operating point.
void TyreExplorerBody(Session& s) {
  const Telemetry& t = s.Now();
  const VehicleParams& v = s.params().vehicle;
  const ImU32 colors[4] = {IM_COL32(90, 170, 255, 255), IM_COL32(255, 170, 60, 255), IM_COL32(110, 220, 120, 255),
                           IM_COL32(230, 90, 200, 255)};
  const char* names[4] = {"FL", "FR", "RL", "RR"};
  PlotSpec fy{"Fy - alpha", "alpha [deg]", "kN", -15, 15, 0, 0, {}, {}, {}};
  PlotSpec fx{"Fx - kappa", "kappa", "kN", -0.3f, 0.3f, 0, 0, {}, {}, {}};
  PlotSpec mz{"Mz - alpha", "alpha [deg]", "N m", -15, 15, 0, 0, {}, {}, {}};
  for (int i = 0; i < 4; ++i) {
    const Tyre& tp = i < 2 ? *v.tyre_front : *v.tyre_rear;
    PlotSeries a{{}, {}, colors[i], names[i], {}, 2.0f}, b = a, c = a;
    TyreInput in;
    in.fz_n = t.forces.wheel[i].fz_n;
    in.vx_mps = std::max(1.0, t.vehicle.vx_mps);
    in.friction = s.params().friction;
    for (int k = 0; k <= 40; ++k) {
      const float deg = -15 + 30.0f * k / 40;
      in.alpha_rad = deg * kDeg;
      in.kappa = 0;
      const TyreOutput o = tp.Forces(in);
      a.x.push_back(deg);
      a.y.push_back(static_cast<float>(o.fy_n / 1000));
      c.x.push_back(deg);
      c.y.push_back(static_cast<float>(o.mz_nm));
      in.alpha_rad = 0;
      in.kappa = -0.3 + 0.6 * k / 40;
      b.x.push_back(static_cast<float>(in.kappa));
      b.y.push_back(static_cast<float>(tp.Forces(in).fx_n / 1000));
    }
    fy.series.push_back(a);
    fx.series.push_back(b);
    mz.series.push_back(c);
  }
  AutoRange(fy.series, 1, &fy.y_min, &fy.y_max);
  AutoRange(fx.series, 1, &fx.y_min, &fx.y_max);
  AutoRange(mz.series, 10, &mz.y_min, &mz.y_max);
  // Three plots, each 0.45 as tall as the column is wide (all three fit at 1920x1080).
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  const float scale = ImGui::GetIO().FontGlobalScale;  // the panels' (PanelScale)
  const float h = std::clamp(0.45f * width, 130.0f * scale, 180.0f * scale);
  const ImVec2 avail(width, 3 * h + 8);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const PlotSpec* specs[3] = {&fy, &fx, &mz};
  PlotLayout layouts[3];
  for (int k = 0; k < 3; ++k) {
    const ImVec2 a(origin.x, origin.y + k * (h + 4)), b(origin.x + avail.x, a.y + h);
    DrawPlot(dl, a, b, *specs[k]);
    layouts[k] = LayOutPlot(a, b, *specs[k]);
  }
  // Operating points: a dot per wheel on the curves (Fy and Mz at alpha, Fx at kappa).
  for (int i = 0; i < 4; ++i) {
    const WheelOutputs& w = t.forces.wheel[i];
    const float mirror = (i == kFL || i == kRL) ? 1.0f : -1.0f;  // right wheels are mirrored tyres
    const float vals[3][2] = {{static_cast<float>(w.alpha_rad / kDeg) * mirror, static_cast<float>(w.fy_n / 1000) * mirror},
                              {static_cast<float>(w.kappa), static_cast<float>(w.fx_n / 1000)},
                              {static_cast<float>(w.alpha_rad / kDeg) * mirror, static_cast<float>(w.mz_nm) * mirror}};
    for (int k = 0; k < 3; ++k) {
      const PlotSpec& sp = *specs[k];
      dl->AddCircleFilled(ImVec2(layouts[k].XPx(sp, vals[k][0]), layouts[k].YPx(sp, vals[k][1])), 5, colors[i]);
    }
  }
  ImGui::Dummy(avail);
}


}  // namespace lksim
