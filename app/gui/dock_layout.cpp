#include "dock_layout.h"

#include <algorithm>
#include <cmath>

namespace lksim {

DockLayout ComputeDockLayout(float width_px, float height_px, bool show_left, bool show_right) {
  const int columns = (show_left ? 1 : 0) + (show_right ? 1 : 0);
  float column = std::clamp(0.22f * width_px, kMinColumnWidthPx, 400.0f);
  // A window too narrow for two full columns and a view: the columns give way.
  if (columns > 0) column = std::min(column, width_px * (2.0f / 3.0f) / static_cast<float>(columns));
  column = std::max(0.0f, std::floor(column));
  DockLayout d;
  const float h = std::max(0.0f, height_px);
  d.left = {0, 0, show_left ? column : 0, h};
  d.right = {show_right ? width_px - column : width_px, 0, width_px, h};
  d.view = {d.left.x1, 0, d.right.x0, h};
  return d;
}

}  // namespace lksim
