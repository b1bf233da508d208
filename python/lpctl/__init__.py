"""lpctl in Python: run any simulation scenario in-process into NumPy arrays, and use lpctl's
warm-started simplex and tracking LPs in a control loop of your own.

    import lpctl
    r = lpctl.run("mass-offset", umax=4.5, duration=2.0)   # options as on the command line, - -> _
    r.t, r.x, r.xd, r.u                                    # NumPy arrays (samples first)
    r["lp_status"], r.summary["lp"]["solve_time_median_us"], r.exit_code
    r.write("output", "my-run")                            # the command line's CSV and JSON
    lpctl.read_run("output/my-run.csv")                    # the same kind of result, from files
    lpctl.scenarios(); lpctl.options("mass")               # what exists: defaults, units, help

    lpctl.lp.Model(c, A, row_lower, row_upper, col_lower, col_upper); lpctl.lp.read_mps(path)
    lpctl.lp.Solver("simplex" | "glpk" | "clp")            # load, solve, set_*_bounds, warm re-solve
    lpctl.HorizonLp(phi, delta, weights, u_lower, u_upper, horizon)   # your own MPC loop
    lpctl.TrackingLp(delta, weights, u_lower, u_upper)                # the one-step LP

The C++ does the work (lpctl._lpctl); this layer converts keyword options to the command line's
text and wraps the result. The GIL is released while a run or a solve works. Ctrl-C during a run
(main thread) ends it as SIGINT ends `lpctl NAME`: the run stops after the sample in progress and
lpctl.Interrupted (a KeyboardInterrupt) is raised with the result, marked interrupted, attached.
"""

import collections
import json
import numbers
import os
import signal
import threading

import numpy as np

from . import _lpctl
from ._lpctl import HorizonLp, TrackingLp, __version__
from . import lp

__all__ = ["run", "read_run", "scenarios", "options", "help", "Run", "Interrupted", "RunFailed",
           "HorizonLp", "TrackingLp", "record_horizon_trace", "lp"]

Scenario = collections.namedtuple("Scenario", "name summary states input_unit")
Scenario.__doc__ = "A registered scenario: name (the command), summary, states (what x and u are), input_unit."

Option = collections.namedtuple("Option", "name keyword kind default unit help section")
Option.__doc__ = ("One option of a scenario: name as on the command line (--name), keyword as lpctl.run takes it "
                  "(- -> _), kind (number, integer, number list, integer list, text, text list, flag), default "
                  "(the text the help shows, or None), unit, help (the --help text), section (its group).")


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) ended a run: `result` is the run up to the sample in progress, marked interrupted
    (result.interrupted, result.exit_code 130), as the command line's files would hold it."""

    def __init__(self, result):
        """The exception for the interrupted Run `result`."""
        super().__init__("lpctl %s: interrupted by SIGINT after sample %d (t = %g s)"
                         % (result.scenario, result.end_sample, result.end_time))
        self.result = result


class RunFailed(RuntimeError):
    """A run failed (exit code 4) after its loop started: `result` holds the samples up to the failure."""

    def __init__(self, message, result):
        """The exception with the run's message and its partial Run `result`."""
        super().__init__(message)
        self.result = result


def scenarios():
    """The registered simulation scenarios, in `lpctl --help` order, as Scenario tuples."""
    return [Scenario(**s) for s in _lpctl._scenarios()]


def options(name):
    """The options of scenario `name` as `lpctl NAME --help` lists them (Option tuples: name, keyword,
    kind, default, unit, help, section). Raises ValueError for an unknown scenario, TypeError when
    `name` is not a str."""
    if not isinstance(name, str):
        # pybind11's own message named the private _scenario_options() and its signature.
        raise TypeError("lpctl: the scenario must be a str (e.g. 'mass'; lpctl.scenarios() lists them), got %r"
                        % (name,))
    return [Option(name=o["name"], keyword=o["name"].replace("-", "_"), kind=o["kind"], default=o["default"],
                   unit=o["unit"], help=o["help"], section=o["section"])
            for o in _lpctl._scenario_options(name)]


def help(command):  # noqa: A001 - the command line's word
    """The text `lpctl COMMAND --help` prints (any command: a scenario, lp, plot, ...)."""
    return _lpctl._help(command)


def _is_real(v):
    return isinstance(v, (numbers.Real, np.floating, np.integer)) and not isinstance(v, (bool, np.bool_))


def _is_integer(v):
    return isinstance(v, (numbers.Integral, np.integer)) and not isinstance(v, (bool, np.bool_))


def _number_text(v):
    return repr(float(v))  # shortest round-trip text, "inf", "-inf", "nan" (the parser names NaN)


def _sequence(v):
    if isinstance(v, np.ndarray):
        if v.ndim > 1:
            return None
        return list(v.reshape(-1))
    if isinstance(v, (list, tuple)):
        return list(v)
    return None


def _option_text(scenario, option, value):
    """The command-line text of one keyword option, or ValueError naming it."""
    name, kind = option.name, option.kind
    where = "lpctl.run(%r): option %s (--%s)" % (scenario, option.keyword, name)
    if isinstance(value, str):
        return value  # as typed on the command line: the C++ parser checks it
    if kind == "flag":
        if isinstance(value, (bool, np.bool_)):
            return "true" if value else "false"
        raise ValueError("%s: expected True or False, got %r" % (where, value))
    if kind == "number":
        if _is_real(value):
            return _number_text(value)
        raise ValueError("%s: expected a number, got %r" % (where, value))
    if kind == "integer":
        if _is_integer(value):
            return str(int(value))
        raise ValueError("%s: expected an integer, got %r" % (where, value))
    if kind in ("number list", "integer list"):
        items = _sequence(value)
        if items is None:
            if _is_real(value):
                items = [value]
            else:
                raise ValueError("%s: expected a list of numbers (list, tuple or 1-D array), got %r" % (where, value))
        check, convert, what = ((_is_real, _number_text, "number") if kind == "number list"
                                else (_is_integer, lambda v: str(int(v)), "integer"))
        for i, item in enumerate(items):
            if not check(item):
                raise ValueError("%s: entry %d: expected a %s, got %r" % (where, i, what, item))
        return ",".join(convert(item) for item in items)
    if kind == "text":
        if isinstance(value, os.PathLike):
            return os.fspath(value)
        raise ValueError("%s: expected a string or path, got %r" % (where, value))
    if kind == "text list":
        items = _sequence(value)
        if items is not None and all(isinstance(i, str) for i in items):
            return ",".join(items)
        raise ValueError("%s: expected a string or a list of strings, got %r" % (where, value))
    raise ValueError("%s: an option of kind %s cannot be given from Python" % (where, kind))


def _option_map(scenario, kwargs):
    known = {o.keyword: o for o in options(scenario)}  # ValueError for an unknown scenario
    given = {}
    for keyword, value in kwargs.items():
        if value is None:
            continue  # None = not given: the default applies
        option = known.get(keyword)
        if option is None:
            # The command line's message ("unknown option --x (see lpctl NAME --help)").
            given[keyword.replace("_", "-")] = value if isinstance(value, str) else str(value)
            continue
        given[option.name] = _option_text(scenario, option, value)
    return given


def _stops_on_signals():
    """Whether a run in this thread ends on SIGINT/SIGTERM (app/run/Interruption.h): in the main
    thread, where Python handles signals, unless SIGINT is ignored there."""
    return (threading.current_thread() is threading.main_thread()
            and signal.getsignal(signal.SIGINT) not in (signal.SIG_IGN, None))


def run(scenario, **options):
    """Runs simulation scenario `scenario` in-process, as `lpctl SCENARIO --option value ...` does
    (app::runScenario), and returns a Run. No file is written (Run.write writes them).

    Options are named as on the command line with - -> _ (x0_offset=[1, 0], umax=4.5, quiet=True):
    numbers as int/float, lists as lists, tuples or 1-D NumPy arrays, flags as True/False, text as
    str; a str is always passed as typed on the command line; None leaves the default. The
    scenarios and their options: lpctl.scenarios(), lpctl.options(name), lpctl.help(name).

    Raises ValueError with the command line's message for a bad option (exit code 2: an unknown
    option, a wrong type or value) and RunFailed (a RuntimeError) for a run that fails (exit code
    4). LP failures are not raised: as on the command line they are the per-sample lp_status and
    exit code 3 (Run.exit_code, Run.log). Ctrl-C (SIGINT) in the main thread ends the run after the
    sample in progress and raises Interrupted (a KeyboardInterrupt) carrying the Run (with a SIGINT
    handler of your own installed, that handler runs instead and the Run is returned); SIGTERM ends
    it too and is then delivered to Python. Runs in other threads are not stopped by signals (Python
    handles them in the main thread only), nor runs while SIGINT is ignored.
    """
    handle = _lpctl._run(scenario, _option_map(scenario, options), _stops_on_signals())
    if handle.exit_code == 2:
        raise ValueError("lpctl %s: %s" % (scenario, handle.message))
    if not handle.has_record:
        raise RuntimeError("lpctl %s: %s" % (scenario, handle.message))
    result = Run._from_handle(handle)
    if handle.end == "interrupted":
        if handle.signal == signal.SIGINT and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
            raise Interrupted(result)
        # SIGTERM, or a SIGINT handler of the user's: the signal is delivered again now that
        # Python's own handling is back (SIGTERM's default ends the process); the result returns.
        signal.raise_signal(handle.signal)
    if handle.end == "failed":
        raise RunFailed("lpctl %s: %s (the result holds samples 0..%d)" % (scenario, handle.message, handle.end_sample),
                        result)
    return result


class Run:
    """One run's record and JSON summary: from lpctl.run (in memory) or lpctl.read_run (files).

    t, x, xd, u: NumPy arrays, samples first (x[k, i] = x_{i+1}(t_k)); r["x1"], r["lp_status"], ...:
    every CSV column by name (r.columns lists them in CSV order; lp_status as an array of words);
    summary: the JSON summary as a dict; exit_code; interrupted; log: the per-sample LP failures
    the command line prints (in-memory runs); end_sample, end_time: the last sample kept and its
    time (s). write(out, name) writes the command line's files.
    """

    def __init__(self, columns, summary, exit_code, scenario, log="", handle=None, source=None, matrices=None):
        """Made by lpctl.run and lpctl.read_run (columns: name -> array in CSV order; matrices: x, xd,
        u as samples-first arrays whose columns the x_i, xd_i, u_i columns view)."""
        self._columns = columns
        self.summary = summary
        self.exit_code = exit_code
        self.scenario = scenario
        self.log = log
        self._handle = handle
        self._source = source
        names = list(columns)
        n = sum(1 for c in names if c[:1] == "x" and c[1:].isdigit())
        r = sum(1 for c in names if c[:1] == "u" and c[1:].isdigit())
        self.t = columns["t"]
        if matrices is not None:
            self.x, self.xd, self.u = matrices["x"], matrices["xd"], matrices["u"]
            return
        self.x = np.column_stack([columns["x%d" % (i + 1)] for i in range(n)]) if n else np.empty((len(self.t), 0))
        self.xd = np.column_stack([columns["xd%d" % (i + 1)] for i in range(n)]) if n else np.empty((len(self.t), 0))
        self.u = np.column_stack([columns["u%d" % (i + 1)] for i in range(r)]) if r else np.empty((len(self.t), 0))

    @classmethod
    def _from_handle(cls, handle):
        columns, matrices = handle.arrays()
        if "lp_status" in columns:
            columns["lp_status"] = np.array(columns["lp_status"], dtype=str)
        summary = json.loads(handle.report_json) if handle.report_json else {}
        run = cls(columns, summary, handle.exit_code, handle.scenario, handle.log, handle=handle, matrices=matrices)
        run.end_sample, run.end_time = handle.end_sample, handle.end_time
        return run

    @property
    def columns(self):
        """The CSV's column names, in order."""
        return list(self._columns)

    @property
    def name(self):
        """The output base name (--name), from the summary."""
        return self.summary.get("name", self.scenario)

    @property
    def interrupted(self):
        """True when a signal ended the run early (the JSON's interrupted)."""
        return bool(self.summary.get("interrupted", False))

    def __getitem__(self, column):
        """The CSV column `column` (KeyError naming the columns there are)."""
        try:
            return self._columns[column]
        except KeyError:
            raise KeyError("%r: no such column (columns: %s)" % (column, ", ".join(self._columns))) from None

    def __contains__(self, column):
        return column in self._columns

    def __len__(self):
        return len(self.t)

    def __repr__(self):
        # A read_run without the JSON beside its CSV has no scenario and exit code (None): "%d"
        # of None raised TypeError, so print(lpctl.read_run("x.csv")) failed.
        return "<lpctl.Run %s: %d samples, %d states, %d inputs, exit code %s>" % (
            self.scenario or "(no JSON)", len(self.t), self.x.shape[1], self.u.shape[1],
            "unknown" if self.exit_code is None else self.exit_code)

    def write(self, out=None, name=None):
        """Writes OUT/NAME.csv and OUT/NAME.json as `lpctl SCENARIO --out OUT --name NAME` would have
        (defaults: the run's --out and --name), through temporaries renamed as one pair
        (app/output/OutputFiles.h). The JSON's name, parameters.out and run_time_s.csv_write are this
        write's. Returns (csv_path, json_path). Raises ValueError naming --out or --name as the command
        line does, RuntimeError when a write fails (nothing of it remains)."""
        if out is None:
            out = self.summary.get("parameters", {}).get("out", "output")
        if name is None:
            name = self.name
        out, name = os.fspath(out), os.fspath(name)
        if self._handle is not None:
            csv_path, json_path = self._handle.write(out, name)
            self.summary = json.loads(self._handle.report_json)
            return csv_path, json_path
        return _copy_run_files(self._source, self.summary, out, name)


def _copy_run_files(source_csv, summary, out, name):
    """A read_run result's files under another folder/name: the CSV as read, the JSON with the new
    name and parameters.out (the same content the command line writes for that --out/--name)."""
    if not name or "/" in name or name in (".", ".."):
        raise ValueError("--name %r must be a plain file name (no '/'), used as NAME.csv and NAME.json" % name)
    os.makedirs(out, exist_ok=True)
    csv_path, json_path = os.path.join(out, name + ".csv"), os.path.join(out, name + ".json")
    with open(source_csv, "rb") as f:
        data = f.read()
    report = dict(summary)
    if report:
        report["name"] = name
        if "out" in report.get("parameters", {}):
            report["parameters"] = dict(report["parameters"], out=out)
    for path, content in ((csv_path, data), (json_path, (json.dumps(report, indent=2, ensure_ascii=False) + "\n").encode())):
        tmp = "%s.%s.tmp" % (path, os.urandom(4).hex())
        with open(tmp, "wb") as f:
            f.write(content)
        os.replace(tmp, path)
    return csv_path, json_path


def read_run(path):
    """Loads a run written earlier (`lpctl NAME` or Run.write): PATH (NAME.csv) and, when it is there,
    NAME.json beside it. Returns a Run (summary {} and exit_code None without the JSON). Raises
    ValueError naming the file when the CSV cannot be read as lpctl writes it."""
    path = os.fspath(path)
    with open(path, newline="") as f:
        header = f.readline().rstrip("\r\n").split(",")
    if not header or header[0] != "t":
        raise ValueError("%s: line 1: expected lpctl's CSV header starting with t" % path)
    # x1..xn, xd1..xdn and u1..ur as lpctl writes them (Run builds its matrices from them: a
    # missing one was a bare KeyError 'x1' that named neither the file nor the column's role).
    n = sum(1 for c in header if c[:1] == "x" and c[1:].isdigit())
    r = sum(1 for c in header if c[:1] == "u" and c[1:].isdigit())
    for name in ["x%d" % (i + 1) for i in range(n)] + ["xd%d" % (i + 1) for i in range(n)] + \
            ["u%d" % (i + 1) for i in range(r)]:
        if name not in header:
            raise ValueError("%s: line 1: no column %s (expected lpctl's header t, x1..xn, xd1..xdn, u1..ur)"
                             % (path, name))
    if n == 0 or r == 0:
        raise ValueError("%s: line 1: no column %s (expected lpctl's header t, x1..xn, xd1..xdn, u1..ur)"
                         % (path, "x1" if n == 0 else "u1"))
    text_columns = [i for i, c in enumerate(header) if c == "lp_status"]
    numeric = [i for i in range(len(header)) if i not in text_columns]
    try:
        values = np.loadtxt(path, delimiter=",", skiprows=1, usecols=numeric, ndmin=2)
        texts = {i: np.loadtxt(path, delimiter=",", skiprows=1, usecols=[i], dtype=str, ndmin=1) for i in text_columns}
    except ValueError as e:
        raise ValueError("%s: %s" % (path, e)) from None
    columns = {}
    for i, name in enumerate(header):
        if i in texts:
            columns[name] = texts[i]
        else:
            column = values[:, numeric.index(i)]
            columns[name] = column.astype(np.int64) if name == "lp_iterations" else column
    json_path = path[:-4] + ".json" if path.endswith(".csv") else path + ".json"
    summary = {}
    if os.path.isfile(json_path):
        with open(json_path) as f:
            summary = json.load(f)
    run = Run(columns, summary, summary.get("exit_code"), summary.get("scenario", ""), source=path)
    end = summary.get("end") or {}
    run.end_sample = end.get("last_sample") if end.get("last_sample") is not None else len(run.t) - 1
    run.end_time = end.get("t_s") if end.get("t_s") is not None else (float(run.t[-1]) if len(run.t) else 0.0)
    return run


def record_horizon_trace(scenario, **options):
    """Runs `scenario` under the receding-horizon controller (give horizon=H) and returns its
    per-sample LP data (app::recordHorizonTrace): {"spec": keyword arguments of lpctl.HorizonLp,
    "x", "targets", "c", "h": per-sample lists of arrays, "phi", "model", "G": per-sample matrices
    (None when unchanged / unused), "factored", "constrained"}. HorizonLp(**trace["spec"]) then
    solves the same LPs (python/bench/bench_scipy.py replays them against SciPy)."""
    trace = _lpctl._record_horizon_trace(scenario, _option_map(scenario, options))
    spec = dict(trace["spec"])
    for key in [k for k, v in spec.items() if v is None]:
        del spec[key]  # the HorizonLp defaults
    trace["spec"] = spec
    return trace


def _run_doc():
    lines = [run.__doc__, "    Scenarios and their options (keyword=default [unit]):", ""]
    try:
        for s in scenarios():
            lines.append("    %s: %s" % (s.name, s.summary))
            opts = ["%s=%s%s" % (o.keyword, o.default if o.default is not None else ("False" if o.kind == "flag" else "None"),
                                 " [%s]" % o.unit if o.unit else "") for o in options(s.name)]
            line = "       "
            for o in opts:
                if len(line) + len(o) > 100:
                    lines.append(line)
                    line = "       "
                line += " " + o
            lines.append(line)
    except Exception:  # the docstring must never break the import
        pass
    return "\n".join(lines)


run.__doc__ = _run_doc()
