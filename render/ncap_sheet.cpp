#include "render/ncap_sheet.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace lksim {
namespace {

const ImU32 kText = IM_COL32(235, 235, 235, 255), kDim = IM_COL32(160, 165, 175, 255);
const ImU32 kPass = IM_COL32(46, 150, 70, 255), kFail = IM_COL32(200, 50, 45, 255);
const ImU32 kEmpty = IM_COL32(45, 48, 56, 255), kGridLine = IM_COL32(20, 22, 26, 255);

struct Table {
  std::string title;
  std::vector<std::string> columns;  // headers
  std::vector<double> rows;          // lateral velocities
  // (column, row) -> result
  std::map<std::pair<int, int>, const NcapResult*> cells;
};

void DrawTable(ImDrawList* dl, const Table& t, ImVec2 at, float cell_w, float cell_h, float fh) {
  dl->AddText(nullptr, fh * 1.1f, at, kText, t.title.c_str());
  const float top = at.y + 1.6f * fh, left = at.x + 4.5f * fh;
  dl->AddText(nullptr, fh * 0.85f, ImVec2(at.x, top), kDim, "v_lat m/s");
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const ImVec2 size = ImGui::CalcTextSize(t.columns[c].c_str());
    dl->AddText(nullptr, fh, ImVec2(left + (c + 0.5f) * cell_w - 0.5f * size.x * fh / ImGui::GetFontSize(), top),
                kText, t.columns[c].c_str());
  }
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const float y = top + 1.4f * fh + static_cast<float>(r) * cell_h;
    char label[16];
    std::snprintf(label, sizeof label, "%.1f", t.rows[r]);
    dl->AddText(nullptr, fh, ImVec2(at.x + fh, y + 0.5f * (cell_h - fh)), kText, label);
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const ImVec2 a(left + static_cast<float>(c) * cell_w, y), b(a.x + cell_w, y + cell_h);
      const auto it = t.cells.find({static_cast<int>(c), static_cast<int>(r)});
      const NcapResult* res = it == t.cells.end() ? nullptr : it->second;
      dl->AddRectFilled(a, b, res ? (res->pass ? kPass : kFail) : kEmpty);
      dl->AddRect(a, b, kGridLine, 0, 0, 2);
      if (!res) continue;
      char dtle[24];
      std::snprintf(dtle, sizeof dtle, "%+.2f m", res->dtle_m);
      const float w = ImGui::CalcTextSize(dtle).x * fh / ImGui::GetFontSize();
      dl->AddText(nullptr, fh, ImVec2(a.x + 0.5f * (cell_w - w), a.y + 0.5f * (cell_h - fh)), kText, dtle);
    }
  }
}

}  // namespace

void DrawNcapSheet(const std::vector<NcapResult>& results, int width, int height, const std::string& title) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  dl->AddRectFilled(ImVec2(0, 0), ImVec2(w, h), IM_COL32(14, 16, 20, 255));
  const float fh = ImGui::GetFontSize() * std::max(1.0f, h / 800.0f), gap = 1.2f * fh;
  int passed = 0;
  for (const auto& r : results) passed += r.pass;
  char head[160];
  std::snprintf(head, sizeof head, "%s   %d / %zu tests pass", title.c_str(), passed, results.size());
  dl->AddText(nullptr, fh * 1.3f, ImVec2(gap, gap), passed == static_cast<int>(results.size()) ? kText : kFail, head);
  dl->AddText(nullptr, fh * 0.9f, ImVec2(gap, gap + 1.8f * fh), kDim,
              "DTLE: outer edge of the front tyre to the inner edge of the marking (or the road edge); "
              "LKA passes at >= -0.30 m, ELK road edge at >= -0.10 m");

  // LKA tables: solid and dashed, columns left / right.
  Table lka[2];
  for (int k = 0; k < 2; ++k) {
    lka[k].title = k == 0 ? "LKA, solid line, 72 km/h" : "LKA, dashed line, 72 km/h";
    lka[k].columns = {"left", "right"};
  }
  Table elk;
  elk.title = "ELK, road edge (no marking, edge 0.25 m beyond the line), right";
  std::vector<double> elk_speeds;
  for (const auto& r : results) {
    auto row_of = [](Table& t, double v) {
      auto it = std::find_if(t.rows.begin(), t.rows.end(), [&](double x) { return std::fabs(x - v) < 1e-6; });
      if (it == t.rows.end()) {
        t.rows.push_back(v);
        return static_cast<int>(t.rows.size()) - 1;
      }
      return static_cast<int>(it - t.rows.begin());
    };
    if (r.spec.test == "elk_road_edge") {
      auto it = std::find(elk_speeds.begin(), elk_speeds.end(), r.spec.speed_kmh);
      if (it == elk_speeds.end()) {
        elk_speeds.push_back(r.spec.speed_kmh);
        char col[16];
        std::snprintf(col, sizeof col, "%.0f km/h", r.spec.speed_kmh);
        elk.columns.push_back(col);
        it = elk_speeds.end() - 1;
      }
      elk.cells[{static_cast<int>(it - elk_speeds.begin()), row_of(elk, r.spec.lateral_velocity_mps)}] = &r;
    } else {
      Table& t = lka[r.spec.test == "lka_dashed" ? 1 : 0];
      t.cells[{r.spec.side == "left" ? 0 : 1, row_of(t, r.spec.lateral_velocity_mps)}] = &r;
    }
  }
  const float top = gap + 4 * fh;
  const float cell_h = std::min(2.2f * fh, (h - top - 6 * fh) / 7.5f);
  const float lka_cell_w = std::min(9.0f * fh, (0.42f * w - 6 * fh) / 2);
  DrawTable(dl, lka[0], ImVec2(gap, top), lka_cell_w, cell_h, fh);
  DrawTable(dl, lka[1], ImVec2(gap, top + (lka[0].rows.size() + 3.5f) * cell_h), lka_cell_w, cell_h, fh);
  const float elk_x = 0.45f * w;
  const float elk_cell_w = elk.columns.empty() ? 1 : (w - elk_x - 5.5f * fh - gap) / static_cast<float>(elk.columns.size());
  DrawTable(dl, elk, ImVec2(elk_x, top), elk_cell_w, cell_h, fh);
}

}  // namespace lksim
