#include "panels.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "lks/assist.h"
#include "render/plot.h"
#include "tyre/magic_formula.h"

namespace lksim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void ControlPanel(Session& s, UiState& ui) {
  ImGui::SetNextWindowPos(ImVec2(10, 130), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Simulation");
  if (!ui.scenarios.empty()) {
    const char* current = ui.scenario_index >= 0 ? ui.scenarios[ui.scenario_index].c_str() : s.scenario().name.c_str();
    if (ImGui::BeginCombo("scenario", current)) {
      for (int i = 0; i < static_cast<int>(ui.scenarios.size()); ++i)
        if (ImGui::Selectable(ui.scenarios[i].c_str(), i == ui.scenario_index)) {
          ui.scenario_index = i;
          ui.load_request = ui.scenarios[i];
        }
      ImGui::EndCombo();
    }
  }
  if (ImGui::Button(s.paused ? "Resume (Space)" : "Pause (Space)")) s.paused = !s.paused;
  ImGui::SameLine();
  if (ImGui::Button("Step (.)")) s.StepOnce();
  ImGui::SameLine();
  if (ImGui::Button("Reset (R)")) s.Reset();
  ImGui::SameLine();
  if (ImGui::Button("Back 2 s")) s.Rewind(2.0);
  float speed = static_cast<float>(s.speed_factor);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 10.0f, "%.1fx", ImGuiSliderFlags_Logarithmic)) s.speed_factor = speed;
  // What the setting achieves on this machine (it may not keep up at 10x).
  ImGui::TextColored(!s.paused && ui.achieved_speed < 0.9f * speed ? ImVec4(1, 0.7f, 0.3f, 1) : ImVec4(0.7f, 0.8f, 0.7f, 1),
                     "achieves %.2fx real time", s.paused ? 0.0f : ui.achieved_speed);
  int cam = static_cast<int>(ui.camera.kind);
  ImGui::RadioButton("chase (1)", &cam, 0);
  ImGui::SameLine();
  ImGui::RadioButton("top (2)", &cam, 1);
  ImGui::SameLine();
  ImGui::RadioButton("orbit (3)", &cam, 2);
  ui.camera.kind = static_cast<CameraKind>(cam);
  if (ImGui::Button("Screenshot (F12)")) ui.want_screenshot = true;
  ImGui::SameLine();
  if (ImGui::Button(ui.recording ? "Stop recording" : "Record MP4")) ui.want_record_toggle = true;
  ImGui::Checkbox("tyre explorer", &ui.show_tyres);
  ImGui::Text("%.0f frames/s   t = %.2f s   %.2fx real time", ui.fps, s.state().time_s, s.paused ? 0.0f : ui.achieved_speed);
  if (!ui.message.empty()) ImGui::TextWrapped("%s", ui.message.c_str());
  ImGui::End();
}

// A steering wheel to drag with the mouse: torque proportional to the drag.
void SteeringWheelWidget(Session& s, UiState& ui) {
  const float r = 45;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("wheel", ImVec2(2 * r + 10, 2 * r + 10));
  const ImVec2 c(p.x + r + 5, p.y + r + 5);
  s.input.wheel_drag_nm = 0;
  if (ImGui::IsItemActive()) {
    const float dx = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left).x;
    s.input.wheel_drag_nm = -dx * ui.wheel_drag_gain_nmppx;  // drag right: clockwise: steer right
  }
  const float angle = static_cast<float>(-s.Now().eps.steering_wheel_angle_rad);  // screen y points down
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCircle(c, r, IM_COL32(220, 220, 220, 255), 40, 6);
  for (float a : {0.0f, 2.094f, 4.189f})
    dl->AddLine(c, ImVec2(c.x + r * std::sin(angle + a), c.y - r * std::cos(angle + a)), IM_COL32(200, 200, 200, 255), 4);
  ImGui::SameLine();
  ImGui::Text("drag to steer\n%.2f N m", s.input.wheel_drag_nm);
}

void DriverPanel(Session& s, UiState& ui) {
  ImGui::SetNextWindowPos(ImVec2(10, 380), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("Driver");
  ImGui::Checkbox("hands off (H)", &s.input.hands_off);
  ImGui::Checkbox("scenario torque table", &s.input.use_script);
  float level = static_cast<float>(s.input.key_level_nm);
  if (ImGui::SliderFloat("arrow-key level", &level, 0.5f, 10.0f, "%.1f N m")) s.input.key_level_nm = level;
  float slider = static_cast<float>(s.input.slider_nm);
  if (ImGui::SliderFloat("torque slider", &slider, -5.0f, 5.0f, "%.2f N m")) s.input.slider_nm = slider;
  ImGui::SameLine();
  if (ImGui::SmallButton("0")) s.input.slider_nm = 0;
  SteeringWheelWidget(s, ui);
  if (ui.joystick_present) {
    ImGui::SliderFloat("joystick dead zone", &ui.joystick_dead_zone, 0.0f, 0.5f);
    ImGui::SliderFloat("joystick gain", &ui.joystick_gain_nm, 0.0f, 15.0f, "%.1f N m");
    ImGui::Text("joystick %.2f N m", s.input.joystick_nm);
  } else {
    ImGui::TextDisabled("no joystick connected");
  }
  ImGui::Text("driver torque into the EPS: %.2f N m", s.DriverTorque());
  ImGui::End();
}

void StatePanel(Session& s) {
  const Telemetry& t = s.Now();
  const Params& p = s.params();
  ImGui::SetNextWindowPos(ImVec2(350, 10), ImGuiCond_FirstUseEver);
  ImGui::Begin("Lane keeping state", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::Text("mode              %s", ModeName(t.mode));
  ImGui::Text("driver operating  %s", t.driver_operating ? "yes" : "no");
  const double remaining = p.lks.hands_off_hold_s - s.state().detector.below_for_s;
  if (t.driver_operating && remaining >= 0 && std::fabs(t.estimated_driver_torque_nm) <= p.lks.torque_threshold_nm)
    ImGui::Text("hands-off in      %.2f s", remaining);
  else
    ImGui::Text("hands-off in      -");
  ImGui::Text("LDW               %s", t.ldw_warning ? "WARNING" : "off");
  ImGui::Text("TLC               %.2f s", t.tlc_s);
  ImGui::Text("torsion bar       %+.2f N m", t.torsion_bar_torque_nm);
  ImGui::Text("driver estimate   %+.2f N m", t.estimated_driver_torque_nm);
  ImGui::Text("motor current     %+.1f A", t.eps.motor_current_a);
  ImGui::Text("motor voltage     %+.2f V", t.motor_voltage_v);
  ImGui::Text("lateral offset    %+.2f m", t.lateral_offset_m);
  ImGui::End();
}

// Live tuning: each change takes effect at the next step; Reset restores the file.
void TuningPanel(Session& s, const UiState& ui) {
  Params& p = s.params();
  ImGui::SetNextWindowCollapsed(!ui.panels_start_open, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(10, 660), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Tuning")) {
    ImGui::End();
    return;
  }
  ImGui::Checkbox("lane keeping on", &p.lks.enabled);
  auto slider = [](const char* label, double* v, float lo, float hi, const char* fmt) {
    float f = static_cast<float>(*v);
    if (ImGui::SliderFloat(label, &f, lo, hi, fmt)) *v = f;
  };
  slider("TLC threshold", &p.lks.tlc_threshold_s, 0.5f, 8.0f, "%.2f s");
  slider("torque threshold", &p.lks.torque_threshold_nm, 0.2f, 5.0f, "%.2f N m");
  slider("hold time", &p.lks.hands_off_hold_s, 0.0f, 3.0f, "%.2f s");
  slider("preview time", &p.lks.preview_time_s, 0.3f, 4.0f, "%.2f s");
  slider("angle loop kp", &p.lks.pid.kp, 0.0f, 60.0f, "%.1f V/rad");
  slider("angle loop ki", &p.lks.pid.ki, 0.0f, 200.0f, "%.1f V/(rad s)");
  slider("angle loop kd", &p.lks.pid.kd, 0.0f, 2.0f, "%.2f V s/rad");
  double kmh = p.speed.target_speed_mps * 3.6;
  slider("speed", &kmh, 0.0f, 130.0f, "%.0f km/h");
  p.speed.target_speed_mps = kmh / 3.6;
  slider("road friction", &p.friction, 0.1f, 1.2f, "%.2f");
  slider("assist gain", &p.eps.assist.gain_standstill, 0.0f, 15.0f, "%.1f");
  if (ImGui::Button("restore the file's values (R)")) s.Reset();
  ImGui::End();
}

// Fy-alpha, Fx-kappa and Mz-alpha at each wheel's present load, with a marker
// at the wheel's operating point.
void TyreExplorer(Session& s, const UiState& ui) {
  const Telemetry& t = s.Now();
  const VehicleParams& v = s.params().vehicle;
  ImGui::SetNextWindowCollapsed(!ui.panels_start_open, ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowPos(ImVec2(350, 300), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 480), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Tyre explorer")) {  // collapsed: nothing to compute
    ImGui::End();
    return;
  }
  const ImU32 colors[4] = {IM_COL32(90, 170, 255, 255), IM_COL32(255, 170, 60, 255), IM_COL32(110, 220, 120, 255),
                           IM_COL32(230, 90, 200, 255)};
  const char* names[4] = {"FL", "FR", "RL", "RR"};
  PlotSpec fy{"Fy - alpha", "alpha [deg]", "kN", -15, 15, 0, 0, {}, {}, {}};
  PlotSpec fx{"Fx - kappa", "kappa", "kN", -0.3f, 0.3f, 0, 0, {}, {}, {}};
  PlotSpec mz{"Mz - alpha", "alpha [deg]", "N m", -15, 15, 0, 0, {}, {}, {}};
  for (int i = 0; i < 4; ++i) {
    const MfParams& tp = i < 2 ? v.tyre_front : v.tyre_rear;
    PlotSeries a{{}, {}, colors[i], names[i]}, b = a, c = a;
    MfInput in;
    in.fz_n = t.forces.wheel[i].fz_n;
    in.vx_mps = std::max(1.0, t.vehicle.vx_mps);
    in.friction = s.params().friction;
    for (int k = 0; k <= 40; ++k) {
      const float deg = -15 + 30.0f * k / 40;
      in.alpha_rad = deg * kDeg;
      in.kappa = 0;
      const MfOutput o = MfSteadyState(tp, in);
      a.x.push_back(deg);
      a.y.push_back(static_cast<float>(o.fy_n / 1000));
      c.x.push_back(deg);
      c.y.push_back(static_cast<float>(o.mz_nm));
      in.alpha_rad = 0;
      in.kappa = -0.3 + 0.6 * k / 40;
      b.x.push_back(static_cast<float>(in.kappa));
      b.y.push_back(static_cast<float>(MfSteadyState(tp, in).fx_n / 1000));
    }
    fy.series.push_back(a);
    fx.series.push_back(b);
    mz.series.push_back(c);
  }
  AutoRange(fy.series, 1, &fy.y_min, &fy.y_max);
  AutoRange(fx.series, 1, &fx.y_min, &fx.y_max);
  AutoRange(mz.series, 10, &mz.y_min, &mz.y_max);
  const ImVec2 origin = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const float h = (avail.y - 8) / 3;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const PlotSpec* specs[3] = {&fy, &fx, &mz};
  for (int k = 0; k < 3; ++k) {
    const ImVec2 a(origin.x, origin.y + k * (h + 4)), b(origin.x + avail.x, a.y + h);
    DrawPlot(dl, a, b, *specs[k]);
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
      const float fh = ImGui::GetFontSize();
      const ImVec2 p0(origin.x + 5.2f * fh, origin.y + k * (h + 4) + 1.4f * fh);
      const ImVec2 p1(origin.x + avail.x - 0.6f * fh, origin.y + k * (h + 4) + h - 1.6f * fh);
      const float x = p0.x + (vals[k][0] - sp.x_min) / (sp.x_max - sp.x_min) * (p1.x - p0.x);
      const float y = p1.y - (vals[k][1] - sp.y_min) / (sp.y_max - sp.y_min) * (p1.y - p0.y);
      dl->AddCircleFilled(ImVec2(x, y), 5, colors[i]);
    }
  }
  ImGui::Dummy(avail);
  ImGui::End();
}

}  // namespace

// F1: every key, over the view, until F1 again.
void KeyHelp(UiState& ui) {
  static const char* kKeys[][2] = {
      {"<- / ->", "driver torque: -> steers right (negative), <- left; held, it ramps to the level"},
      {"H", "hands off / on"},
      {"Space", "pause / resume"},
      {".", "one integration step"},
      {"R", "reset: the start state and the file's values"},
      {"1 2 3", "chase, top, orbit camera (orbit: right-drag, wheel zooms)"},
      {"F12", "screenshot of the window (never overwrites)"},
      {"F1", "this help"},
      {"Esc, Ctrl+Q", "quit"}};
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin("Keys", &ui.show_help, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("keys", 2)) {
      for (const auto& k : kKeys) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(k[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(k[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void DrawPanels(Session& s, UiState& ui) {
  ControlPanel(s, ui);
  DriverPanel(s, ui);
  StatePanel(s);
  TuningPanel(s, ui);
  if (ui.show_tyres) TyreExplorer(s, ui);
  if (ui.show_help) KeyHelp(ui);
}

}  // namespace lksim
