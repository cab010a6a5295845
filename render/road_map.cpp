#include "render/road_map.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "render/road_drawing.h"

namespace lksim {
namespace {

const ImU32 kBackground = IM_COL32(232, 234, 228, 255), kText = IM_COL32(25, 28, 34, 255);
const ImU32 kMarkWhite = IM_COL32(255, 255, 255, 255), kMarkYellow = IM_COL32(240, 185, 20, 255);
const ImU32 kReference = IM_COL32(200, 40, 40, 255), kLabelBox = IM_COL32(255, 255, 255, 220);

ImU32 LaneColour(LaneType t) {
  switch (t) {
    case LaneType::kDriving: case LaneType::kBidirectional: return IM_COL32(78, 80, 88, 255);
    case LaneType::kRamp: return IM_COL32(70, 92, 120, 255);
    case LaneType::kShoulder: case LaneType::kBorder: case LaneType::kRestricted: return IM_COL32(128, 128, 132, 255);
    case LaneType::kStop: case LaneType::kParking: return IM_COL32(96, 104, 130, 255);
    case LaneType::kSidewalk: case LaneType::kCurb: return IM_COL32(190, 176, 150, 255);
    case LaneType::kBiking: return IM_COL32(170, 90, 80, 255);
    case LaneType::kMedian: return IM_COL32(110, 150, 95, 255);
    default: return IM_COL32(160, 170, 150, 255);
  }
}

// World metres to pixels: a uniform scale, y up, the roads' bounds centred.
struct View {
  double cx = 0, cy = 0, scale = 1;
  float ox = 0, oy = 0;
  ImVec2 operator()(double x, double y) const {
    return ImVec2(ox + static_cast<float>((x - cx) * scale), oy - static_cast<float>((y - cy) * scale));
  }
};

}  // namespace

void DrawRoadMap(const RoadNetwork& net, int width, int height, const std::string& title) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  dl->AddRectFilled(ImVec2(0, 0), ImVec2(w, h), kBackground);
  const float fh = ImGui::GetFontSize() * std::max(1.0f, h / 900.0f);

  // Bounds of every lane's outer border, sampled every 2 m.
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const NetworkRoad& r : net.roads) {
    RoadDrawing d;
    DrawRoad(r, 0, r.length_m, std::max(2.0, r.length_m / 400), false, &d);
    for (const LaneQuad& q : d.lanes)
      for (int i = 0; i < 4; ++i)
        x0 = std::min(x0, q.quad.x[i]), x1 = std::max(x1, q.quad.x[i]), y0 = std::min(y0, q.quad.y[i]),
        y1 = std::max(y1, q.quad.y[i]);
  }
  if (!(x1 > x0)) x0 = -1, x1 = 1;
  if (!(y1 > y0)) y0 = -1, y1 = 1;
  const float top = 3.2f * fh, bottom = 4.2f * fh, side = 1.5f * fh;  // two legend rows at the bottom
  View view;
  view.cx = 0.5 * (x0 + x1), view.cy = 0.5 * (y0 + y1);
  view.scale = std::min((w - 2 * side) / (x1 - x0), (h - top - bottom) / (y1 - y0)) * 0.96;
  view.ox = 0.5f * w, view.oy = top + 0.5f * (h - top - bottom);
  // Fine enough for the picture: about two pixels per sample.
  const double step = std::clamp(2.0 / view.scale, 0.5, 20.0);

  for (const NetworkRoad& r : net.roads) {
    RoadDrawing d;
    DrawRoad(r, 0, r.length_m, step, false, &d);
    for (const LaneQuad& q : d.lanes)
      dl->AddQuadFilled(view(q.quad.x[0], q.quad.y[0]), view(q.quad.x[1], q.quad.y[1]),
                        view(q.quad.x[3], q.quad.y[3]), view(q.quad.x[2], q.quad.y[2]), LaneColour(q.type));
    // Marks as lines at least a pixel wide.
    for (const MarkQuad& q : d.marks) {
      const double ax = 0.5 * (q.quad.x[0] + q.quad.x[1]), ay = 0.5 * (q.quad.y[0] + q.quad.y[1]);
      const double bx = 0.5 * (q.quad.x[2] + q.quad.x[3]), by = 0.5 * (q.quad.y[2] + q.quad.y[3]);
      const double wm = std::hypot(q.quad.x[0] - q.quad.x[1], q.quad.y[0] - q.quad.y[1]);
      dl->AddLine(view(ax, ay), view(bx, by), q.yellow ? kMarkYellow : kMarkWhite,
                  std::max(1.0f, static_cast<float>(wm * view.scale)));
    }
  }
  // Reference lines with arrows along s, and the road ids at mid-length.
  const double arrow_every_px = 160;
  for (const NetworkRoad& r : net.roads) {
    const double ds = std::max(1.0, r.length_m / 200);
    for (double s = 0; s < r.length_m; s += ds) {
      const RoadPose a = r.ReferencePose(s), b = r.ReferencePose(std::min(s + ds, r.length_m));
      dl->AddLine(view(a.x_m, a.y_m), view(b.x_m, b.y_m), kReference, 1.0f);
    }
    const double spacing = arrow_every_px / view.scale;
    const int arrows = std::max(1, static_cast<int>(r.length_m / spacing));
    for (int k = 0; k < arrows; ++k) {
      const double s = r.length_m * (k + 0.5) / arrows;
      const RoadPose p = r.ReferencePose(s);
      const ImVec2 c = view(p.x_m, p.y_m);
      const float len = 0.8f * fh, cs = std::cos(static_cast<float>(p.heading_rad)), sn = std::sin(static_cast<float>(p.heading_rad));
      // In pixels, y points down.
      const ImVec2 tip(c.x + len * cs, c.y - len * sn);
      const ImVec2 l(c.x - 0.6f * len * cs - 0.5f * len * sn, c.y + 0.6f * len * sn - 0.5f * len * cs);
      const ImVec2 rr(c.x - 0.6f * len * cs + 0.5f * len * sn, c.y + 0.6f * len * sn + 0.5f * len * cs);
      dl->AddTriangleFilled(tip, l, rr, kReference);
    }
  }
  // Labels: a road's id at mid-length, a junction's once at the middle of
  // its connecting roads (their own ids would pile up there); a label that
  // would overlap one already placed is left out.
  struct Label {
    std::string text;
    double x, y;
  };
  std::vector<Label> labels;
  for (const NetworkRoad& r : net.roads) {
    if (r.junction != "-1" && !r.junction.empty()) continue;
    const RoadPose mid = r.ReferencePose(0.5 * r.length_m);
    labels.push_back({"road " + r.id, mid.x_m, mid.y_m});
  }
  for (const Junction& j : net.junctions) {
    double sx = 0, sy = 0;
    int n = 0;
    for (const NetworkRoad& r : net.roads)
      if (r.junction == j.id) {
        const RoadPose mid = r.ReferencePose(0.5 * r.length_m);
        sx += mid.x_m, sy += mid.y_m, ++n;
      }
    if (n == 0) continue;
    labels.push_back({"junction " + j.id + " (" + std::to_string(j.connections.size()) + " connections)", sx / n, sy / n});
  }
  std::vector<std::array<float, 4>> placed;  // x0, y0, x1, y1
  for (const Label& lb : labels) {
    const ImVec2 at = view(lb.x, lb.y);
    const ImVec2 size(ImGui::CalcTextSize(lb.text.c_str()).x * fh / ImGui::GetFontSize(), fh);
    const ImVec2 box(at.x + 0.8f * fh, at.y - 1.8f * fh);
    const std::array<float, 4> r = {box.x, box.y, box.x + size.x + 0.6f * fh, box.y + size.y + 0.4f * fh};
    const bool overlaps = std::any_of(placed.begin(), placed.end(), [&](const std::array<float, 4>& o) {
      return r[0] < o[2] && o[0] < r[2] && r[1] < o[3] && o[1] < r[3];
    });
    if (overlaps) continue;
    placed.push_back(r);
    dl->AddRectFilled(ImVec2(r[0], r[1]), ImVec2(r[2], r[3]), kLabelBox, 3.0f);
    dl->AddText(nullptr, fh, ImVec2(box.x + 0.3f * fh, box.y + 0.2f * fh), kText, lb.text.c_str());
  }

  // Title, legend, scale bar.
  double total = 0;
  for (const NetworkRoad& r : net.roads) total += r.length_m;
  char head[256];
  std::snprintf(head, sizeof head, "%s   %zu road%s, %.0f m", title.c_str(), net.roads.size(),
                net.roads.size() == 1 ? "" : "s", total);
  dl->AddText(nullptr, fh * 1.25f, ImVec2(side, 0.8f * fh), kText, head);
  float lx = side;
  float ly = h - 1.8f * fh;
  // The legend's entries wrap onto a row above when the width runs out.
  auto fit = [&](float width_px) {
    if (lx + width_px > w - side && lx > side) lx = side, ly -= 1.5f * fh;
  };
  for (const auto& [name, t] : {std::pair<const char*, LaneType>{"driving / bidirectional", LaneType::kDriving},
                                {"shoulder / border", LaneType::kShoulder}, {"parking / stop", LaneType::kParking},
                                {"sidewalk", LaneType::kSidewalk}, {"biking", LaneType::kBiking},
                                {"median", LaneType::kMedian}, {"ramp / entry / exit", LaneType::kRamp},
                                {"other", LaneType::kOther}}) {
    fit((1.3f + 0.55f * static_cast<float>(std::strlen(name))) * fh);
    dl->AddRectFilled(ImVec2(lx, ly), ImVec2(lx + fh, ly + fh), LaneColour(t));
    dl->AddText(nullptr, fh, ImVec2(lx + 1.3f * fh, ly), kText, name);
    lx += (1.3f + 0.55f * static_cast<float>(std::strlen(name)) + 1.5f) * fh;
  }
  fit((1.9f + 0.55f * 30) * fh);
  dl->AddLine(ImVec2(lx, ly + 0.5f * fh), ImVec2(lx + 1.5f * fh, ly + 0.5f * fh), kReference, 2.0f);
  dl->AddText(nullptr, fh, ImVec2(lx + 1.9f * fh, ly), kText, "reference line, arrows along s");
  // A scale bar of a round length near 1/6 of the width.
  const double want_m = (w / 6) / view.scale;
  const double pow10 = std::pow(10.0, std::floor(std::log10(want_m)));
  const double bar_m = want_m / pow10 >= 5 ? 5 * pow10 : want_m / pow10 >= 2 ? 2 * pow10 : pow10;
  // On the title line, right-aligned: clear of the legend along the bottom.
  const float bar_px = static_cast<float>(bar_m * view.scale), bx = w - side - bar_px, by = 2.2f * fh;
  dl->AddLine(ImVec2(bx, by), ImVec2(bx + bar_px, by), kText, 3.0f);
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g m", bar_m);
  dl->AddText(nullptr, fh, ImVec2(bx, by - 1.2f * fh), kText, scale);
}

}  // namespace lksim
