#pragma once
// A rectangle of a frame in pixels, origin top left, y down (ImGui's and the
// images' convention; the renderer flips it for GL).
namespace lksim {

struct ScreenBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// The HUD's and the plots' panel background (sRGB 0..255): ImGui draws it
// in the figure, the renderer clears the HUD's boxes to it.
constexpr int kPanelRgb[3] = {20, 22, 28};

}  // namespace lksim
