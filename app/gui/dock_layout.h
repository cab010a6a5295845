#pragma once
// Where the window's parts go, like MuJoCo's `simulate`: a column of panels
// on each side and the 3D view (with its HUD) in the space between, so no
// panel ever covers the car. Pure arithmetic in window pixels (ImGui's
// coordinates, origin top left, y down); no ImGui, no GL.
namespace lksim {

struct PixelRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool Overlaps(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool Inside(const PixelRect& o) const { return x0 >= o.x0 && y0 >= o.y0 && x1 <= o.x1 && y1 <= o.y1; }
};

struct DockLayout {
  PixelRect left, right;  // empty (zero width) when hidden
  PixelRect view;         // the 3D view: whatever the columns leave
};

// The narrowest a column gets from a 1024 px wide window up (px): its widest line fits in it at
// ImGui's default 13 px font (the layout test checks that no label is cut).
constexpr float kMinColumnWidthPx = 280;

// Each column is 22 % of the window's width, at least kMinColumnWidthPx and
// at most 400 px, and never so wide that the view gets less than a third of
// the window (below 1024 px wide with both columns, that rule wins over the
// minimum: the columns narrow, and labels may then be cut).
DockLayout ComputeDockLayout(float width_px, float height_px, bool show_left, bool show_right);

}  // namespace lksim
