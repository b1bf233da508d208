"""Two Python threads run two scenarios at once, with the results of one after the other, and the
GIL is released meanwhile."""

import threading
import time

import numpy as np

import lpctl


def same_run(a, b):
    assert a.columns == b.columns
    for c in a.columns:
        if c == "lp_time_us":
            continue
        if c == "lp_status":
            assert list(a[c]) == list(b[c])
        else:
            np.testing.assert_array_equal(a[c], b[c], err_msg=c)


def test_two_threads_run_two_scenarios_at_once():
    jobs = [("arm-circle", dict(duration=2.0)), ("chain", dict(duration=2.0)), ("mass-offset", dict(horizon=20))]
    sequential = [lpctl.run(name, **opts) for name, opts in jobs]
    for _ in range(2):
        results = [None] * len(jobs)
        errors = []

        def work(i):
            try:
                results[i] = lpctl.run(jobs[i][0], **jobs[i][1])
            except Exception as e:  # reported below: a thread's exception would vanish
                errors.append(e)

        threads = [threading.Thread(target=work, args=(i,)) for i in range(len(jobs))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        assert not errors
        for a, b in zip(sequential, results):
            same_run(a, b)


def test_the_gil_is_released_during_a_run():
    """While a ~1 s run works in a thread, the main thread keeps running Python. (The mass: its
    few columns take the GIL only microseconds before and after the loop.)"""
    done = threading.Event()
    t = threading.Thread(target=lambda: (lpctl.run("mass", duration=20.0), done.set()))
    t.start()
    gaps, last = [], time.perf_counter()
    while not done.is_set():
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
        time.sleep(0.001)
    t.join()
    assert len(gaps) > 20
    # Held GIL: one gap of the whole run (> 1 s). Released: the sleeps' (plus the switch interval).
    assert max(gaps[1:]) < 0.3, max(gaps)


def test_two_threads_solve_two_lps_at_once(data_dir):
    from lpctl import lp
    model = lp.read_mps(str(data_dir / "25fv47.mps"))
    ref = lp.Solver()
    ref.load(model)
    ref.solve()
    out = []

    def work():
        s = lp.Solver()
        s.load(model)
        s.solve()
        out.append((s.status, s.objective, s.iterations))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == [(ref.status, ref.objective, ref.iterations)] * 2
