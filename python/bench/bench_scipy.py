#!/usr/bin/env python3
"""A Python MPC loop over mass-offset's recorded horizon LPs (H = 50) with lpctl.HorizonLp against
the same loop with scipy.optimize.linprog(method="highs") (issue 21: per-sample median and p99 at
least 50x faster).

The closed loop of `lpctl mass-offset --horizon 50` is run once with its LPs recorded
(lpctl.record_horizon_trace); then two Python loops over its samples:
  - lpctl: hl.solve(x, targets, c) timed with perf_counter_ns around the call (data update, warm
    solve from the held basis, the binding, u back as a NumPy array);
  - SciPy: the same sample's LP (hl.model() of a second HorizonLp, converted to linprog's form
    outside the timing: a SciPy user would also have to build it) timed around linprog alone, a
    fresh HiGHS solve per sample (linprog keeps no basis between calls).
The objectives are checked to agree (the same LP), sample 0 (the cold first solve) is left out
of the statistics, as in the runtime study.

Usage: PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_scipy.py [--samples K] [--horizon H]
"""

import argparse
import math
import time

import numpy as np
import scipy
import scipy.optimize
import scipy.sparse

import lpctl


def linprog_form(m):
    """A lpctl.lp.Model as linprog's (c, A_ub, b_ub, A_eq, b_eq, bounds)."""
    A = scipy.sparse.csr_matrix(scipy.sparse.csc_matrix(m.A[:3], shape=m.A[3]))
    lo, hi = m.row_lower, m.row_upper
    eq = lo == hi
    up = ~eq & np.isfinite(hi)
    dn = ~eq & np.isfinite(lo)
    A_ub = scipy.sparse.vstack([A[up], -A[dn]]).tocsr()
    b_ub = np.concatenate([hi[up], -lo[dn]])
    bounds = np.column_stack([m.col_lower, m.col_upper])
    return dict(c=m.c, A_ub=A_ub if A_ub.shape[0] else None, b_ub=b_ub if A_ub.shape[0] else None,
                A_eq=A[eq] if eq.any() else None, b_eq=lo[eq] if eq.any() else None, bounds=bounds)


def quantile(v, q):
    """Nearest-rank order statistic (app::quantile's rule)."""
    s = np.sort(v)
    return float(s[max(0, math.ceil(q * len(s)) - 1)])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=0, help="samples replayed (default: the whole run)")
    ap.add_argument("--horizon", type=int, default=50)
    a = ap.parse_args()

    trace = lpctl.record_horizon_trace("mass-offset", horizon=a.horizon)
    K = len(trace["x"]) if a.samples <= 0 else min(a.samples, len(trace["x"]))
    clock = time.perf_counter_ns
    # Loop 1: the lpctl user's MPC loop, nothing else in it.
    hl = lpctl.HorizonLp(**trace["spec"])
    ours, solve_us, update_us = np.empty(K), np.empty(K), np.empty(K)
    for k in range(K):
        x, t, c = trace["x"][k], trace["targets"][k], trace["c"][k]
        t0 = clock()
        hl.solve(x, t, c)
        ours[k] = (clock() - t0) / 1000.0
        assert hl.status == "optimal", (k, hl.status)
        solve_us[k], update_us[k] = hl.solve_us, hl.update_us
    # Loop 2: the same LPs (a second HorizonLp poses them; its model is the sample's LP) through
    # SciPy, only linprog timed.
    hl = lpctl.HorizonLp(**trace["spec"])
    theirs, worst_gap = np.empty(K), 0.0
    for k in range(K):
        hl.solve(trace["x"][k], trace["targets"][k], trace["c"][k])
        model = hl.model()
        lp_form = linprog_form(model)
        t0 = clock()
        res = scipy.optimize.linprog(method="highs", **lp_form)
        theirs[k] = (clock() - t0) / 1000.0
        assert res.status == 0, (k, res.message)
        objective = float(res.fun) + model.objective_offset
        worst_gap = max(worst_gap, abs(objective - hl.objective) / (1.0 + abs(hl.objective)))
    ours, theirs = ours[1:], theirs[1:]
    print("mass-offset, H = %d: %d columns, %d rows; %d samples timed (sample 0 left out); SciPy %s"
          % (a.horizon, hl.num_cols, hl.num_rows, len(ours), scipy.__version__))
    for label, v in (("lpctl.HorizonLp.solve", ours), ("scipy linprog(highs)", theirs)):
        print("  %-24s median %9.2f us, p99 %9.2f us, max %9.2f us, mean %9.2f us"
              % (label, np.median(v), quantile(v, 0.99), v.max(), v.mean()))
    print("  %-24s median %9.2f us (its C++ solve call), %.2f us (its C++ data update); the rest is the binding"
          % ("  of which", np.median(solve_us[1:]), np.median(update_us[1:])))
    med, p99 = np.median(theirs) / np.median(ours), quantile(theirs, 0.99) / quantile(ours, 0.99)
    print("  ratio SciPy / lpctl: median %.0fx, p99 %.0fx (target >= 50x: %s)"
          % (med, p99, "met" if min(med, p99) >= 50 else "NOT met"))
    print("  objectives: largest relative difference %.2e (lpctl's excludes its 1e-6 tie-break term)" % worst_gap)


if __name__ == "__main__":
    main()
