#include "session.h"

#include <algorithm>
#include <cmath>

#include "csv_writer.h"

namespace lksim {

Session::Session(Scenario sc) { Load(std::move(sc)); }

void Session::Load(Scenario sc) {
  sc_ = std::move(sc);
  Reset();
}

void Session::Reset() {
  params_ = sc_.params;
  state_ = sc_.Start(params_);
  debt_s_ = 0;
  input.key_torque_nm = 0;
  history_.assign(1, Observe(params_, state_));
  rewind_.assign(1, state_);
}

double Session::DriverTorque() const {
  if (input.hands_off) return 0;
  double th = input.key_torque_nm + input.slider_nm + input.wheel_drag_nm + input.joystick_nm;
  if (input.use_script) th += params_.driver_torque_nm.At(state_.time_s + 0.5 * params_.dt_s);
  return std::clamp(th, -50.0, 50.0);
}

void Session::StepPhysics() {
  // The arrow keys ramp the keyboard torque towards +-level.
  const double target = input.key_direction * input.key_level_nm;
  const double rate = input.key_level_nm / std::max(input.key_ramp_s, 1e-3);
  input.key_torque_nm += std::clamp(target - input.key_torque_nm, -rate * params_.dt_s, rate * params_.dt_s);
  Inputs in;
  in.override_driver_torque = true;
  in.driver_torque_nm = DriverTorque();
  Step(params_, state_, in);
  if (!FirstNonFinite(state_).empty()) {  // never show or log a broken state
    Reset();
    return;
  }
  if (state_.step_index % sc_.OutputEverySteps() == 0) Record();
  const int per_rewind = std::max(1, static_cast<int>(std::lround(0.1 / params_.dt_s)));
  if (state_.step_index % per_rewind == 0) {
    rewind_.push_back(state_);
    while (rewind_.size() > 101) rewind_.pop_front();
  }
}

void Session::Record() {
  Inputs in;
  in.override_driver_torque = true;
  in.driver_torque_nm = DriverTorque();
  history_.push_back(Observe(params_, state_, in));
  const double keep_from = state_.time_s - 60;
  if (history_.front().time_s < keep_from - 5) {
    const auto it = std::lower_bound(history_.begin(), history_.end(), keep_from,
                                     [](const Telemetry& t, double v) { return t.time_s < v; });
    history_.erase(history_.begin(), it);
  }
  if (log_) {
    WriteCsvRow(*log_, history_.back());
    log_->flush();
  }
}

int Session::Advance(double wall_dt_s) {
  if (paused) return 0;
  debt_s_ = std::min(debt_s_ + wall_dt_s * std::clamp(speed_factor, 0.1, 10.0), max_frame_sim_s);
  int steps = 0;
  while (debt_s_ >= params_.dt_s) {
    StepPhysics();
    debt_s_ -= params_.dt_s;
    ++steps;
  }
  return steps;
}

void Session::StepOnce() { StepPhysics(); }

void Session::Rewind(double seconds) {
  const double target = state_.time_s - seconds;
  while (rewind_.size() > 1 && rewind_.back().time_s > target + 1e-9) rewind_.pop_back();
  state_ = rewind_.back();
  while (history_.size() > 1 && history_.back().time_s > state_.time_s + 1e-9) history_.pop_back();
  debt_s_ = 0;
}

void Session::OpenLog(const std::string& path) {
  log_ = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*log_) throw std::runtime_error(path + ": cannot open the log for writing");
  WriteCsvHeader(*log_);
  WriteCsvRow(*log_, history_.back());
  log_->flush();
}

void Session::CloseLog() {
  if (log_) log_->flush();
  log_.reset();
}

}  // namespace lksim
