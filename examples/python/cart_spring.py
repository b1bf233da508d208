#!/usr/bin/env python3
"""A plant of your own, controlled by lpctl's horizon LP in a plain Python loop.

The plant is a cart on a spring with a damper, written here in NumPy (no Simbody): mass m = 2 kg,
spring k = 8 N/m, damper b = 0.5 N s/m, force u (N) with |u| <= 3 N,

    p' = v,   v' = (-k p - b v + u) / m,        x = [p (m), v (m/s)],

integrated with RK4 over each 10 ms sample (u held). The controller predicts with the exact
zero-order-hold model x(j+1) = phi x(j) + delta u(j) over H = 20 samples (0.2 s look-ahead) and
solves lpctl.HorizonLp every sample, warm from the previous basis: the L1 tracking LP of
lp/tracking/HorizonLp.h with weights [1, 0.1] on the errors to the reference p_ref = 0.5 sin 2t
(v_ref = cos 2t), starting 0.3 m off it. It writes OUT/cart-spring.png (matplotlib, Agg) and exits
1 if the cart does not settle on the reference within 2 s (max |p − p_ref| over t >= 2 s < 1 mm).

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/cart_spring.py [--out DIR] [--quick]
"""

import argparse
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lpctl  # noqa: E402

M, K_SPRING, B_DAMP, UMAX = 2.0, 8.0, 0.5, 3.0
A = np.array([[0.0, 1.0], [-K_SPRING / M, -B_DAMP / M]])
B = np.array([[0.0], [1.0 / M]])


def zero_order_hold(A, B, dt, terms=30):
    """phi = e^{A dt}, delta = ∫_0^dt e^{A s} ds B: the Taylor series of the block matrix
    [[A, B], [0, 0]] dt (its norm is small at dt = 10 ms, so 30 terms are exact to rounding)."""
    n, r = B.shape
    Z = np.zeros((n + r, n + r))
    Z[:n, :n], Z[:n, n:] = A * dt, B * dt
    E, term = np.eye(n + r), np.eye(n + r)
    for i in range(1, terms):
        term = term @ Z / i
        E = E + term
    return E[:n, :n], E[:n, n:]


def plant_step(x, u, dt):
    """One sample of the true plant: RK4 with u held."""
    f = lambda x: A @ x + B[:, 0] * u  # noqa: E731
    k1 = f(x)
    k2 = f(x + 0.5 * dt * k1)
    k3 = f(x + 0.5 * dt * k2)
    k4 = f(x + dt * k3)
    return x + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)


def reference(t):
    return np.array([0.5 * np.sin(2 * t), np.cos(2 * t)])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="output", help="folder for cart-spring.png (created if missing)")
    ap.add_argument("--quick", action="store_true", help="3 s instead of 10 s (the CTest run)")
    a = ap.parse_args()

    dt, H = 0.01, 20
    samples = 300 if a.quick else 1000
    phi, delta = zero_order_hold(A, B, dt)
    hl = lpctl.HorizonLp(phi, delta, weights=[1.0, 0.1], u_lower=[-UMAX], u_upper=[UMAX], horizon=H)

    t = np.arange(samples + 1) * dt
    x = reference(0.0) + np.array([0.3, 0.0])
    xs, us, solve_us = [x], [], []
    steps = np.arange(1, H + 1) * dt
    for k in range(samples):
        targets = np.column_stack([reference(t[k] + s) for s in steps])  # 2 × H, column j-1 = t(j)
        start = time.perf_counter_ns()
        u = hl.solve(x, targets)
        solve_us.append((time.perf_counter_ns() - start) / 1000.0)
        if hl.status != "optimal":
            print("sample %d: LP %s (input held)" % (k, hl.status), file=sys.stderr)
        x = plant_step(x, u[0], dt)
        xs.append(x)
        us.append(u[0])
    xs, us = np.array(xs), np.array(us)
    ref = np.array([reference(tk) for tk in t])
    err = np.abs(xs[:, 0] - ref[:, 0])
    settled = err[t >= 2.0].max()
    print("cart-spring: %d samples of %g s, H = %d (%d LP columns, %d rows); max |p - p_ref| after 2 s: %.2e m; "
          "max |u| %.3f N; hl.solve in Python: median %.1f us, max %.1f us"
          % (samples, dt, H, hl.num_cols, hl.num_rows, settled, np.abs(us).max(), np.median(solve_us), max(solve_us)))

    os.makedirs(a.out, exist_ok=True)
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax1.plot(t, ref[:, 0], "k--", label="p_ref")
    ax1.plot(t, xs[:, 0], label="p")
    ax1.set_ylabel("position (m)")
    ax1.legend(loc="upper right")
    ax2.step(t[:-1], us, where="post")
    ax2.axhline(UMAX, color="r", lw=0.8)
    ax2.axhline(-UMAX, color="r", lw=0.8)
    ax2.set_ylabel("force u (N)")
    ax3.semilogy(t[:-1], solve_us)
    ax3.set_ylabel("hl.solve (us)")
    ax3.set_xlabel("t (s)")
    fig.suptitle("A user-defined plant (cart on a spring) under lpctl.HorizonLp, H = %d" % H)
    fig.tight_layout()
    png = os.path.join(a.out, "cart-spring.png")
    fig.savefig(png, dpi=100)
    print("wrote", png)
    return 0 if settled < 1e-3 else 1


if __name__ == "__main__":
    sys.exit(main())
