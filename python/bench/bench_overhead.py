#!/usr/bin/env python3
"""The binding's own cost per warm lpctl.lp.Solver.solve() call (issue 21: <= 3 µs over the C++
call), measured in one process: the same solver object re-solves its LP (warm, from the held
optimal basis) `calls` times from Python and `calls` times in a C++ loop (Solver._cpp_solve_loop_ns,
the bench-only hook), alternating rounds. Reported: mean ns per call of each loop (one clock pair
per loop) and their difference, the binding's cost; and per-call medians (a clock pair per call on
both sides). Also for lpctl.HorizonLp.solve against the C++ replay of the same LPs, for reference.

Usage: PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_overhead.py [--calls N] [--rounds R]
"""

import argparse
import os
import pathlib
import statistics
import time

import numpy as np

import lpctl
from lpctl import lp

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_loop_mean_ns(solve, calls):
    start = time.perf_counter_ns()
    for _ in range(calls):
        solve()
    return (time.perf_counter_ns() - start) / calls


def python_per_call_ns(solve, calls):
    out = np.empty(calls)
    clock = time.perf_counter_ns
    for i in range(calls):
        t0 = clock()
        solve()
        out[i] = clock() - t0
    return out


def measure(label, solver, calls, rounds):
    assert solver.solve() == "optimal"
    solver.solve()
    assert solver.iterations == 0, "not a warm re-solve"
    py_mean, cpp_mean, py_med, cpp_med = [], [], [], []
    for _ in range(rounds):
        py_mean.append(python_loop_mean_ns(solver.solve, calls))
        cpp_mean.append(float(solver._cpp_solve_loop_ns(calls)[0]))
        py_med.append(float(np.median(python_per_call_ns(solver.solve, calls))))
        cpp_med.append(float(np.median(solver._cpp_solve_loop_ns(calls, per_call=True))))
    # The best round of each (least disturbed by the other processes on the machine).
    pm, cm = min(py_mean), min(cpp_mean)
    pmed, cmed = min(py_med), min(cpp_med)
    print("%-28s mean per call: Python %7.0f ns, C++ %7.0f ns, binding %5.0f ns | median per call: "
          "Python %7.0f ns, C++ %7.0f ns, binding %5.0f ns" % (label, pm, cm, pm - cm, pmed, cmed, pmed - cmed))
    return pm - cm, pmed - cmed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--calls", type=int, default=20000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--data", default=os.environ.get("LPCTL_TEST_DATA_DIR", str(ROOT / "tests" / "data")))
    a = ap.parse_args()
    results = []
    for name in ["afiro", "adlittle"]:
        s = lp.Solver("simplex")
        s.load(lp.read_mps(os.path.join(a.data, name + ".mps")))
        results.append(measure("%s (simplex)" % name, s, a.calls, a.rounds))
    # The mass-offset horizon LP (H = 50) as a plain Model.
    trace = lpctl.record_horizon_trace("mass-offset", horizon=50, duration=0.05)
    hl = lpctl.HorizonLp(**trace["spec"])
    hl.solve(trace["x"][-1], trace["targets"][-1], trace["c"][-1])
    s = lp.Solver("simplex")
    s.load(hl.model())
    results.append(measure("mass-offset H=50 (simplex)", s, a.calls, a.rounds))
    worst = max(max(r) for r in results)
    print("binding cost per warm Solver.solve(): at most %.0f ns = %.2f us (target <= 3 us): %s"
          % (worst, worst / 1000, "met" if worst <= 3000 else "NOT met"))


if __name__ == "__main__":
    main()
