#!/usr/bin/env python3
"""The two-link arm's end effector on a circle, run in-process with lpctl.run and drawn with
matplotlib (Agg backend): the path against the circle, the end-effector error, the joint torques
with their bounds and the LP solve time per sample. Writes OUT/arm-circle.png; exits 1 unless the
run ends with exit code 0 and the end effector stays within 1 mm of the circle.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/arm_circle.py [--out DIR] [--quick]
       [any arm-circle option as --name=value, e.g. --umax=20]
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lpctl  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="output", help="folder for arm-circle.png (created if missing)")
    ap.add_argument("--quick", action="store_true", help="1 s instead of the default 2 pi s (the CTest run)")
    a, rest = ap.parse_known_args()
    options = {}
    for item in rest:  # --name=value: passed as typed, as on the command line
        name, _, value = item.lstrip("-").partition("=")
        options[name.replace("-", "_")] = value
    if a.quick:
        options.setdefault("duration", 1.0)

    r = lpctl.run("arm-circle", **options)
    ee = r.summary["end_effector_error"]
    print("arm-circle: %d samples; end-effector error max %.3g m, rms %.3g m; LP median %.2f us; exit code %d"
          % (len(r), ee["max"], ee["rms"], r.summary["lp"]["solve_time_median_us"], r.exit_code))

    umax = r.summary["parameters"]["umax"]
    fig, ((ax1, ax2), (ax3, ax4)) = plt.subplots(2, 2, figsize=(11, 8))
    ax1.plot(r["ee_x_ref"], r["ee_y_ref"], "k--", label="circle")
    ax1.plot(r["ee_x"], r["ee_y"], label="end effector")
    ax1.set_aspect("equal")
    ax1.set_xlabel("x (m)")
    ax1.set_ylabel("y (m)")
    ax1.legend(loc="lower left")
    ax2.plot(r.t, np.hypot(r["ee_x"] - r["ee_x_ref"], r["ee_y"] - r["ee_y_ref"]))
    ax2.set_xlabel("t (s)")
    ax2.set_ylabel("end-effector error (m)")
    for i in range(r.u.shape[1]):
        ax3.plot(r.t, r.u[:, i], label="u%d" % (i + 1))
    for s in (1, -1):
        ax3.axhline(s * umax, color="r", lw=0.8)
    ax3.set_xlabel("t (s)")
    ax3.set_ylabel("joint torque (%s)" % r.summary["max_abs_u_unit"])
    ax3.legend(loc="upper right")
    ax4.semilogy(r.t, np.maximum(r["lp_time_us"], 1e-2), lw=0.6)
    ax4.set_xlabel("t (s)")
    ax4.set_ylabel("LP solve (us)")
    fig.suptitle("lpctl.run('arm-circle'): %s" % (", ".join("%s=%s" % kv for kv in options.items()) or "defaults"))
    fig.tight_layout()
    os.makedirs(a.out, exist_ok=True)
    png = os.path.join(a.out, "arm-circle.png")
    fig.savefig(png, dpi=100)
    print("wrote", png)
    return 0 if r.exit_code == 0 and ee["max"] < 1e-3 else 1


if __name__ == "__main__":
    sys.exit(main())
