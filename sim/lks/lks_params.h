#pragma once
// Parameters of the lane keeping logic (paper section 3, Figs. 2-3) and its
// controllers. Scenario keys under "lks" (docs/scenario-format.md).

namespace lksim {

struct PidGains {
  double kp = 0;                  // V per rad of steering-wheel angle error
  double ki = 0;                  // V per rad s
  double kd = 0;                  // V s per rad
  double derivative_filter_s = 0; // time constant of the derivative's low-pass
};

struct LksParams {
  bool enabled = true;
  double tlc_threshold_s = 3.5;        // lane keeping when TLC is below this (paper: 3.5 s)
  double tlc_horizon_s = 10.0;         // TLC is capped here ("no crossing")
  double torque_threshold_nm = 1.0;    // |torsion-bar torque| above: driver operating
  double hands_off_hold_s = 0.5;       // below the threshold this long: hands off
  double preview_time_s = 1.5;         // Guo preview time T (docs/model.md: tuned at 20 km/h)
  double min_preview_distance_m = 2.0; // d = max(v T, this), so d^2 never vanishes
  double release_offset_m = 0.15;      // hysteresis: lane keeping holds until |offset| is below...
  double release_heading_rad = 0.01;   // ...and |heading error| below this, with TLC >= threshold,
  double release_steering_rad = 0.05;  // ...and the preview asking for less steering-wheel angle than this
  double max_target_rate_radps = 1.5;  // the PID's target follows the preview target within
  double max_target_accel_radps2 = 4.0;  // these rate and acceleration limits (bumpless entry)
  double max_voltage_v = 6.0;          // lane keeping's PID output limit (|U| <= supply anyway)
  PidGains pid{12.0, 2.0, 0.3, 0.02};  // V/rad, V/(rad s), V s/rad, s: docs/model.md
};

}  // namespace lksim
