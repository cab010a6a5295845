#pragma once
// The window's ImGui panels. They read and write the Session and this
// UiState only; ImGui itself keeps no model state. No GL here: the panel
// logic runs headless in the tests on ImGui's null pattern.
#include <string>
#include <vector>

#include "render/scene.h"
#include "session.h"

namespace lksim {

struct UiState {
  CameraSpec camera;
  std::vector<std::string> scenarios;  // the picker's entries
  int scenario_index = -1;
  std::string load_request;            // set by the picker or a dropped file: the main loop loads it
  bool show_tyres = true;
  bool panels_start_open = false;      // Tuning and the tyre explorer start collapsed, so the road shows
  bool want_screenshot = false;
  bool recording = false;
  bool want_record_toggle = false;
  bool joystick_present = false;
  float joystick_dead_zone = 0.05f;
  float joystick_gain_nm = 5.0f;       // N m at full deflection
  float wheel_drag_gain_nmppx = 0.03f; // on-screen wheel: N m per pixel of drag
  std::string message;                 // last status line (screenshot written, errors)
  float fps = 0;
  float achieved_speed = 0;
  bool show_help = false;    // F1: the key-help overlay  // simulated seconds per wall second, smoothed (the real-time factor)
};

void DrawPanels(Session& s, UiState& ui);

}  // namespace lksim
