#pragma once
// The window's ImGui panels, docked in two side columns (dock_layout.h).
// They read and write the Session and this UiState only; ImGui itself keeps
// no model state. No GL here: the panel logic runs headless in the tests on
// ImGui's null pattern.
#include <deque>
#include <string>
#include <vector>

#include "dock_layout.h"
#include "render/scene.h"
#include "session.h"

namespace lksim {

// A short on-screen confirmation (screenshot written, recording started or
// finished, scenario loaded), shown over the view's bottom left for
// kNoticeSeconds of wall time and then gone.
struct Notice {
  std::string text;
  bool error = false;
  double shown_at_s = -1;  // ImGui time when first drawn (-1: not yet)
};
constexpr double kNoticeSeconds = 3.0;

// One section of a column as drawn this frame, in window pixels: the part of
// it that is visible (a column scrolls), and the y where its body starts.
struct PanelRect {
  std::string name;
  bool left_column = true;
  bool open = false;
  PixelRect rect;
  float body_y0 = 0;
};

// The panels' scale: their text and spacing grow with the window as the
// HUD's do, 1x up to 1280x800, then with the smaller of the two ratios, at
// most 1.6x.
float PanelScale(float width_px, float height_px);

struct UiState {
  // The window's camera; its top view starts 36 m across (the car ~100 px
  // long in a 1280 px window), the wheel zooms it.
  CameraSpec camera = [] {
    CameraSpec c;
    c.top_view_width_m = 36;
    return c;
  }();
  float panel_scale = 1.0f;  // the scale the style was last set to
  std::vector<std::string> scenarios;  // the picker's entries
  int scenario_index = -1;
  std::string load_request;            // set by the picker or a dropped file: the main loop loads it
  bool panels_start_open = false;      // Tuning and the tyre explorer start collapsed
  bool show_left = true;               // Tab: the left column (simulation, driver)
  bool show_right = true;              // Shift+Tab: the right column (state, tuning, tyres)
  bool want_screenshot = false;
  bool recording = false;
  bool want_record_toggle = false;
  bool joystick_present = false;
  float joystick_dead_zone = 0.05f;
  float joystick_gain_nm = 5.0f;       // N m at full deflection
  float wheel_drag_gain_nmppx = 0.03f; // on-screen wheel: N m per pixel of drag
  std::string message;                 // the last notice, kept in the Simulation panel
  std::deque<Notice> notices;          // on screen now (oldest first)
  float fps = 0;
  float achieved_speed = 0;            // simulated seconds per wall second, smoothed (the real-time factor)
  bool show_help = false;              // F1: the key-help overlay
  // Written by DrawPanels each frame, for the main loop and the layout checks.
  DockLayout layout;
  std::vector<PanelRect> panels;
  PixelRect speed_slider;  // where the speed slider was drawn (the key test Ctrl+clicks it)
};

// Sets the status message and queues a notice for it.
void Notify(UiState& ui, std::string text, bool error = false);

void DrawPanels(Session& s, UiState& ui);

// The frame's ImGui windows and sections as JSON (window pixels): what the
// layout test checks for overlap, bounds and cut labels.
// With them, the session's speed setting (what the key test types in).
std::string LayoutReportJson(const UiState& ui, const Session& s);

}  // namespace lksim
