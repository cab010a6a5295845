#!/usr/bin/env python3
"""docs/python.md's example: your own lateral controller in the loop, beside
the built-in lane keeping, on paper_case2_curve. Writes
docs/images/python_own_controller.png. Run with PYTHONPATH=build/python."""
import os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import lksim

# --- the example, as docs/python.md shows it ---
sim = lksim.Simulation("paper_case2_curve")
integral, rows = 0.0, [sim.telemetry()]
while sim.time_s < sim.duration_s - 1e-9:
    t = sim.telemetry()
    e, psi = t["lateral_offset_m"], t["heading_error_rad"]        # m and rad, left positive
    integral += e * 0.01
    target = -16.5 * (0.08 * e + 0.6 * psi + 0.02 * integral)     # steering-wheel angle, rad
    volts = 20.0 * (target - t["steering_wheel_angle_rad"])        # a P loop on the column
    sim.step(1, motor_voltage_v=volts)                             # mode "external" unless the driver steers
    rows.append(sim.telemetry())
# ---
built_in = lksim.run("paper_case2_curve")
fig, ax = plt.subplots(1, 2, figsize=(12, 4))
ax[0].plot([r["station_m"] for r in rows], [r["lateral_offset_m"] for r in rows], label="your controller")
ax[0].plot(built_in.columns["station_m"], built_in.columns["lateral_offset_m"], label="built-in lane keeping")
for y in (1.75, -1.75):
    ax[0].axhline(y, color="k", lw=1)
ax[0].set(xlabel="station [m]", ylabel="lateral offset [m]", title="paper_case2_curve: the centroid in the lane")
ax[1].plot([r["time_s"] for r in rows], [r["motor_voltage_v"] for r in rows], label="your controller")
ax[1].plot(built_in.columns["time_s"], built_in.columns["motor_voltage_v"], label="built-in lane keeping")
ax[1].set(xlabel="t [s]", ylabel="motor voltage [V]", title="what the EPS motor is given")
for a in ax:
    a.grid(True)
    a.legend()
plt.tight_layout()
out = os.path.join(os.path.dirname(__file__), "..", "docs", "images", "python_own_controller.png")
plt.savefig(out, dpi=90)
print("max |offset|: yours %.3f m, built-in %.3f m; min edge margin: yours %.3f m" % (
    max(abs(r["lateral_offset_m"]) for r in rows), built_in.summary["max_abs_lateral_offset_m"],
    min(r["edge_margin_m"] for r in rows)))
