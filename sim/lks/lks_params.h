#pragma once
// Parameters of the lane keeping logic (paper section 3, Figs. 2-3) and its
// controllers. Scenario keys under "lks" (docs/scenario-format.md); how each
// default is derived is in docs/model.md, "Lane keeping across the envelope".

namespace lksim {

struct PidGains {
  double kp = 0;                  // V per rad of column-angle error
  double ki = 0;                  // V per rad s
  double kd = 0;                  // V s per rad
  double derivative_filter_s = 0; // time constant of the derivative's low-pass
};

// When lane keeping lets go.
enum class ReleaseRule {
  kSettled,  // TLC back above the threshold AND the car settled: near the centre,
             // moving parallel to the lane, and able to stay in it for the whole TLC
             // horizon with the wheel straight (no let-go and catch again on a curve)
  kPaper,    // the paper's Fig. 2: as soon as TLC is back above the threshold
};

struct LksParams {
  bool enabled = true;
  double tlc_threshold_s = 3.5;        // lane keeping when TLC is below this (paper: 3.5 s)
  double tlc_horizon_s = 10.0;         // TLC is capped here ("no crossing")
  double torque_threshold_nm = 1.0;    // |estimated driver torque| above: driver operating
  double hands_off_hold_s = 0.5;       // below the threshold this long: hands off
  double preview_time_s = 1.5;         // Guo preview time T at low speed (the schedule raises it with speed)
  double min_preview_distance_m = 2.0; // d = max(v T, this), so d^2 never vanishes
  ReleaseRule release_rule = ReleaseRule::kSettled;
  double release_offset_m = 0.15;      // settled: |offset from the lane centre| below this...
  double release_heading_rad = 0.01;   // ...|heading error| below this...
  double release_lateral_speed_mps = 0.005;  // ...moving across the lane slower than this...
  double release_steering_rad = 0.05;  // ...and the target steering-wheel angle smaller than this
  double release_ramp_s = 0.3;         // letting go, the motor voltage ramps to 0 over this time
  double max_lateral_accel_mps2 = 3.0; // the correction's lateral acceleration (UN R79, ISO 11270)
  double max_target_rate_radps = 10.0; // the steering target's rate (2/3 of the motor's no-load speed)...
  double max_target_accel_radps2 = 40.0;  // ...and acceleration (1/4 of what the current limit gives)
  double max_voltage_v = 12.0;         // lane keeping's voltage limit (|U| <= supply anyway)
  // The column-angle loop: derived from the EPS parameters at load
  // (DeriveAngleLoopGains); these values are the shipped column EPS's.
  PidGains pid{18.2, 54.6, 0.0, 0.02};
};

}  // namespace lksim
