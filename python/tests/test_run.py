"""lpctl.run against the command line: the same CSV (every column but lp_time_us), the same JSON
(but the timings), result.write, read_run, and errors as the command line reports them."""

import csv
import json
import math
import os

import numpy as np
import pytest

import lpctl

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENARIOS = ["mass", "chain", "arm-circle", "mass-offset"]

# JSON fields that measure time (they differ between any two runs).
TIMED_LP_KEYS = {"solve_time_median_us", "solve_time_p99_us", "solve_time_max_us", "solve_time_mean_us",
                 "warm_max_us", "warm_max_sample", "warm_max_iterations", "warm_max_over_median"}


def read_csv_text(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def untimed(report):
    r = json.loads(json.dumps(report))
    r.pop("run_time_s")
    r.pop("run_time_per_sample_us", None)
    for key in TIMED_LP_KEYS:
        r.get("lp", {}).pop(key, None)
    return r


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_run_equals_the_command_line_csv(scenario, run_cli, tmp_path):
    run_cli(scenario, "--out", tmp_path / "cli")
    header, rows = read_csv_text(tmp_path / "cli" / (scenario + ".csv"))
    r = lpctl.run(scenario)
    assert r.exit_code == 0
    assert r.columns == header
    assert len(r) == len(rows)
    for j, name in enumerate(header):
        if name == "lp_time_us":
            continue
        cli = [row[j] for row in rows]
        if name == "lp_status":
            assert list(r[name]) == cli
        else:
            # %.17g text reads back to the same double: the in-memory value must be it exactly.
            np.testing.assert_array_equal(r[name], np.array([float(v) for v in cli]), err_msg=name)
    n = sum(1 for c in header if c[:1] == "x" and c[1:].isdigit())
    assert r.x.shape == (len(rows), n) and r.xd.shape == (len(rows), n)
    np.testing.assert_array_equal(r.x[:, 0], r["x1"])
    np.testing.assert_array_equal(r.u[:, -1], r["u%d" % r.u.shape[1]])
    np.testing.assert_array_equal(r.t, r["t"])

    # The JSON summary equals the command line's but for the timings.
    with open(tmp_path / "cli" / (scenario + ".json")) as f:
        cli_json = json.load(f)
    cli_json["parameters"]["out"] = r.summary["parameters"]["out"]
    assert untimed(r.summary) == untimed(cli_json)

    # result.write: the command line's files (text equal but for lp_time_us and the timings).
    csv_path, json_path = r.write(tmp_path / "py", "again")
    assert csv_path == str(tmp_path / "py" / "again.csv")
    py_header, py_rows = read_csv_text(csv_path)
    assert py_header == header
    keep = [j for j, c in enumerate(header) if c != "lp_time_us"]
    assert [[row[j] for j in keep] for row in py_rows] == [[row[j] for j in keep] for row in rows]
    with open(json_path) as f:
        written = json.load(f)
    assert written["name"] == "again"
    assert written["parameters"]["out"] == str(tmp_path / "py")
    cli_json["name"] = "again"
    cli_json["parameters"]["out"] = str(tmp_path / "py")
    assert untimed(written) == untimed(cli_json)
    assert written["run_time_s"]["csv_write"] > 0

    # read_run loads it back: the same columns and summary.
    back = lpctl.read_run(csv_path)
    assert back.columns == header
    for name in header:
        if name == "lp_status":
            assert list(back[name]) == list(r[name])
        else:
            np.testing.assert_array_equal(back[name], r[name], err_msg=name)
    assert back.summary == written
    assert back.exit_code == 0 and back.scenario == scenario


def test_no_file_is_written_unless_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    lpctl.run("mass", duration=0.01, out=str(tmp_path / "never"))
    assert list(tmp_path.iterdir()) == []


def test_options_named_as_on_the_command_line(run_cli, tmp_path):
    """x0_offset (list), umax (number), horizon (integer), quiet (flag) mean what the CLI's do."""
    run_cli("mass-offset", "--duration", 0.2, "--umax", 4.5, "--x0-offset", "0.5,-1", "--horizon", 20,
            "--quiet", "--out", tmp_path)
    _, rows = read_csv_text(tmp_path / "mass-offset.csv")
    for x0 in ([0.5, -1], (0.5, -1), np.array([0.5, -1.0])):
        r = lpctl.run("mass-offset", duration=0.2, umax=4.5, x0_offset=x0, horizon=20, quiet=True)
        np.testing.assert_array_equal(r["u1"], [float(row[5]) for row in rows])
        assert r.summary["parameters"]["umax"] == 4.5
        assert r.summary["parameters"]["horizon"] == 20
    # A str is passed as typed on the command line.
    r = lpctl.run("mass-offset", duration="0.2", umax="4.5", x0_offset="0.5, -1", horizon="20")
    np.testing.assert_array_equal(r["u1"], [float(row[5]) for row in rows])


def test_lp_failures_are_reported_not_raised(run_cli, tmp_path):
    """An LP scenario whose LPs fail: exit code 3 and statuses per sample, as on the command line."""
    args = dict(duration=0.05, xmin="-0.1,-inf", xmax="0.1,inf", x0="1,0")
    p = run_cli("mass", "--duration", 0.05, "--xmin=-0.1,-inf", "--xmax", "0.1,inf", "--x0", "1,0",
                "--out", tmp_path, check=False)
    r = lpctl.run("mass", **args)
    assert p.returncode == 3
    assert r.exit_code == 3
    _, rows = read_csv_text(tmp_path / "mass.csv")
    assert list(r["lp_status"]) == [row[6] for row in rows]
    assert "infeasible" in set(r["lp_status"])
    assert r.summary["lp"]["non_optimal"] == sum(1 for s in r["lp_status"] if s != "optimal") > 0
    assert "did not end optimal" in r.log or "infeasible" in r.log


def test_bad_option_values_raise_value_error_with_the_cli_message(run_cli, tmp_path):
    for args, kwargs in [(["--umax", "-1"], dict(umax=-1)),
                         (["--x0", "1,2,3"], dict(x0=[1, 2, 3])),
                         (["--dt", "nan"], dict(dt=math.nan)),
                         (["--name", "a/b"], dict(name="a/b"))]:
        p = run_cli("mass", *args, "--out", tmp_path, check=False)
        assert p.returncode == 2, args
        with pytest.raises(ValueError) as e:
            lpctl.run("mass", **kwargs)
        assert str(e.value) in p.stderr, (args, str(e.value), p.stderr)
    # The command line's parser (boost) words an unknown option its own way; both name it.
    with pytest.raises(ValueError, match="unknown option --bogus"):
        lpctl.run("mass", bogus=1)
    with pytest.raises(ValueError, match="unknown scenario 'nope'"):
        lpctl.run("nope")


def test_write_checks_out_and_name_as_the_cli(tmp_path):
    r = lpctl.run("mass", duration=0.01)
    with pytest.raises(ValueError, match="--name"):
        r.write(tmp_path, "a/b")
    (tmp_path / "file").write_text("x")
    with pytest.raises(ValueError, match="--out"):
        r.write(tmp_path / "file", "m")
    assert r.write(tmp_path, "m") == (str(tmp_path / "m.csv"), str(tmp_path / "m.json"))


def test_scenarios_and_options_list_the_help(run_cli):
    names = [s.name for s in lpctl.scenarios()]
    assert names[:4] == ["mass", "mass-lqr", "chain", "arm-circle"] and "mass-offset" in names
    top = run_cli("--help").stdout
    for s in lpctl.scenarios():
        assert s.name in top and s.summary in top
        text = run_cli(s.name, "--help").stdout
        assert lpctl.help(s.name) == text
        opts = lpctl.options(s.name)
        assert opts, s.name
        for o in opts:
            assert "--" + o.name in text
            assert o.keyword == o.name.replace("-", "_")
            if o.default is not None:
                assert "(=" + o.default + ")" in text or o.default in text, (s.name, o.name)
    umax = {o.name: o for o in lpctl.options("mass")}["umax"]
    assert umax.kind == "number" and umax.unit == "N" and umax.default == "10"
    assert "umax" in lpctl.run.__doc__ and "arm-circle" in lpctl.run.__doc__


def test_a_failed_run_raises_runtime_error():
    """A plant step that fails (exit code 4) raises RunFailed with the samples up to it."""
    with pytest.raises(lpctl.RunFailed) as e:
        lpctl.run("mass", duration=1.0, umax=1e20, x0="1e300,1e300", weights="1,1")
    assert isinstance(e.value, RuntimeError)
    assert "run failed" in str(e.value)
    assert e.value.result.summary["failed"] is True


@pytest.mark.parametrize("scenario", [s.name for s in lpctl.scenarios()])
def test_every_registered_scenario_briefly(scenario, run_cli, tmp_path):
    """Every scenario of the registry (new ones included, nothing here names them): 20 ms run in
    process equals the command line's CSV but for lp_time_us, and reads back."""
    # A scenario without a default robot (`robot`: --urdf has no default) gets the shipped arm,
    # which has no effort limits, so a bound too.
    extra = {}
    if any(o.name == "urdf" and o.default is None for o in lpctl.options(scenario)):
        extra = {"urdf": os.path.join(SOURCE_DIR, "models", "two-link-arm.urdf"), "umax": 10}
    args = [a for k, v in extra.items() for a in ("--" + k, v)]
    p = run_cli(scenario, "--duration", 0.02, "--out", tmp_path, *args, check=False)
    r = lpctl.run(scenario, duration=0.02, **extra)
    assert r.exit_code == p.returncode
    header, rows = read_csv_text(tmp_path / (scenario + ".csv"))
    assert r.columns == header
    for j, name in enumerate(header):
        if name == "lp_status":
            assert list(r[name]) == [row[j] for row in rows]
        elif name != "lp_time_us":
            np.testing.assert_array_equal(r[name], [float(row[j]) for row in rows], err_msg=name)
    back = lpctl.read_run(r.write(tmp_path / "py", scenario)[0])
    assert back.columns == header and back.summary["scenario"] == scenario


def test_a_read_run_writes_the_same_files_under_a_new_name(run_cli, tmp_path):
    run_cli("mass-lqr", "--duration", 0.05, "--out", tmp_path / "cli")
    r = lpctl.read_run(tmp_path / "cli" / "mass-lqr.csv")
    assert r.exit_code == 0 and r.scenario == "mass-lqr" and "lp_status" not in r
    assert r.x.shape == (51, 2) and r.u.shape == (51, 1)
    csv_path, json_path = r.write(tmp_path / "copy", "renamed")
    assert open(csv_path, "rb").read() == open(tmp_path / "cli" / "mass-lqr.csv", "rb").read()
    with open(json_path) as f:
        j = json.load(f)
    with open(tmp_path / "cli" / "mass-lqr.json") as f:
        original = json.load(f)
    assert j["name"] == "renamed" and j["parameters"]["out"] == str(tmp_path / "copy")
    original["name"], original["parameters"]["out"] = "renamed", str(tmp_path / "copy")
    assert j == original
    with pytest.raises(ValueError, match="line 1"):
        (tmp_path / "bad.csv").write_text("a,b\n1,2\n")
        lpctl.read_run(tmp_path / "bad.csv")


def test_a_read_run_without_its_json_prints_and_names_missing_columns(tmp_path):
    # Session 14's checker: repr() of a CSV read without the JSON beside it raised TypeError
    # ("%d format: a real number is required, not NoneType"), and a CSV without x1 or xd1 raised
    # a bare KeyError naming neither the file nor what was expected.
    (tmp_path / "alone.csv").write_text("t,x1,xd1,u1\n0,1,1,0\n0.001,1,1,0\n")
    r = lpctl.read_run(tmp_path / "alone.csv")
    assert r.exit_code is None and r.summary == {}
    assert repr(r) == "<lpctl.Run (no JSON): 2 samples, 1 states, 1 inputs, exit code unknown>"
    for header, missing in [("t,x3,xd3,u1", "x1"), ("t,x1,u1", "xd1"), ("t,x1,xd1", "u1"), ("t,u1", "x1")]:
        path = tmp_path / "bad.csv"
        path.write_text(header + "\n" + ",".join(["0"] * len(header.split(","))) + "\n")
        with pytest.raises(ValueError, match=r"bad\.csv: line 1: no column %s " % missing):
            lpctl.read_run(path)


def test_a_scenario_that_is_not_a_str_is_a_type_error_naming_the_scenario():
    # Session 14's checker: lpctl.run(None) raised pybind11's "_scenario_options(): incompatible
    # function arguments" (a private function and its signature).
    for bad in (None, 3, ["mass"]):
        for call in (lambda: lpctl.run(bad), lambda: lpctl.options(bad), lambda: lpctl.record_horizon_trace(bad)):
            with pytest.raises(TypeError, match=r"the scenario must be a str \(e\.g\. 'mass'"):
                call()
