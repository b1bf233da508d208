"""Ctrl-C (SIGINT to the process) during lpctl.run: the run ends after the sample in progress, the
result is marked interrupted (exit code 130) and lpctl.Interrupted (a KeyboardInterrupt) carries it;
Python's own SIGINT handling is back afterwards. SIGTERM ends the process as it would without lpctl."""

import json
import os
import signal
import subprocess
import sys
import time

CHILD = r"""
import json, os, signal, sys
import lpctl
print("started", flush=True)
try:
    lpctl.run("mass", duration=600.0, name="interrupted")
    print(json.dumps({"completed": True}), flush=True)
    sys.exit(0)
except lpctl.Interrupted as e:
    r = e.result
    csv, js = r.write(sys.argv[1])
    out = {"exit_code": r.exit_code, "interrupted": r.interrupted, "samples": len(r),
           "end_sample": r.end_sample, "signal": r.summary["end"]["signal"], "keyboard": isinstance(e, KeyboardInterrupt),
           "json": js}
try:
    os.kill(os.getpid(), signal.SIGINT)
    signal.sigtimedwait([], 0) if hasattr(signal, "sigtimedwait") else None
    for _ in range(1000000):
        pass
    out["restored"] = False
except KeyboardInterrupt:
    out["restored"] = True
print(json.dumps(out), flush=True)
"""


def start_child(tmp_path):
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD, str(tmp_path)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.0)  # well into the run (its setup takes milliseconds; the run about 30 s)
    return p


def test_sigint_ends_the_run_with_an_interrupted_result(tmp_path):
    p = start_child(tmp_path)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 0, err
    r = json.loads(out.strip().splitlines()[-1])
    assert r.get("completed") is not True, "the run was not interrupted"
    assert r["exit_code"] == 130 and r["interrupted"] and r["keyboard"]
    assert r["signal"] == "SIGINT"
    assert 0 < r["end_sample"] < 600000 and r["samples"] == r["end_sample"] + 1
    assert r["restored"], "Python's SIGINT handler did not come back"
    with open(r["json"]) as f:
        written = json.load(f)
    assert written["interrupted"] is True and written["samples_recorded"] == r["samples"]
    assert written["exit_code"] == 130


def test_sigterm_ends_the_process(tmp_path):
    p = start_child(tmp_path)
    p.send_signal(signal.SIGTERM)
    out, _ = p.communicate(timeout=60)
    assert p.returncode == -signal.SIGTERM
    assert "completed" not in out


CHILD_OWN_HANDLER = r"""
import json, signal, sys
import lpctl
calls = []
signal.signal(signal.SIGINT, lambda sig, frame: calls.append(sig))
print("started", flush=True)
r = lpctl.run("mass", duration=600.0)
print(json.dumps({"exit_code": r.exit_code, "interrupted": r.interrupted, "calls": calls}), flush=True)
"""


def test_sigint_with_a_handler_of_ones_own(tmp_path):
    """The run stops, the user's handler runs, and the interrupted result is returned."""
    p = subprocess.Popen([sys.executable, "-c", CHILD_OWN_HANDLER], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "started"
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 0, err
    r = json.loads(out.strip().splitlines()[-1])
    assert r == {"exit_code": 130, "interrupted": True, "calls": [signal.SIGINT]}
