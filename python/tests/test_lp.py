"""lpctl.lp against the C++ (`lpctl lp FILE --solver S`) on the Netlib files, warm re-solves
against cold solves, and the Model's input checks."""

import math

import numpy as np
import pytest
import scipy.sparse

import lpctl
from lpctl import lp

NETLIB = ["afiro", "adlittle", "israel", "scrs8", "stair", "etamacro", "25fv47", "smalllp"]
SOLVERS = lp.available_solvers()


def cli_solve(run_cli, path, solver):
    out = run_cli("lp", path, "--solver", solver, check=False).stdout
    fields = dict(line.split(":", 1) for line in out.splitlines() if ":" in line)
    return fields["status"].strip(), float(fields["objective"]), int(fields["iterations"])


def check_kkt(model, s, tol=1e-6):
    """Primal feasibility, A x = row activity and c − Aᵀy = d of an optimal result."""
    A = scipy.sparse.csc_matrix(model.A[:3], shape=model.A[3])
    x, act = s.x, s.row_activity
    scale = 1 + np.abs(act).max(initial=0)
    np.testing.assert_allclose(A @ x, act, atol=1e-9 * scale)
    assert np.all(act >= model.row_lower - tol * scale) and np.all(act <= model.row_upper + tol * scale)
    assert np.all(x >= model.col_lower - tol * (1 + np.abs(x))) and np.all(x <= model.col_upper + tol * (1 + np.abs(x)))
    np.testing.assert_allclose(model.c - A.T @ s.duals, s.reduced_costs, atol=1e-7 * (1 + np.abs(model.c).max()))
    assert math.isclose(model.c @ x + model.objective_offset, s.objective, rel_tol=1e-9, abs_tol=1e-9)


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", NETLIB)
def test_agrees_with_the_command_line_on_netlib(name, solver, data_dir, run_cli):
    path = data_dir / (name + ".mps")
    model = lp.read_mps(str(path))
    s = lp.Solver(solver)
    s.load(model)
    status = s.solve()
    cli_status, cli_objective, cli_iterations = cli_solve(run_cli, path, solver)
    assert status == cli_status == "optimal"
    assert s.status == status
    # The CLI prints 16 significant digits of the same solve.
    assert math.isclose(s.objective, cli_objective, rel_tol=1e-15, abs_tol=1e-12)
    assert s.iterations == cli_iterations
    check_kkt(model, s)
    assert len(s.col_status) == model.num_cols and len(s.row_status) == model.num_rows
    assert (s.col_status + s.row_status).count("basic") == model.num_rows
    assert s.solve_time > 0


def model_arrays(model):
    return dict(c=model.c, A=model.A, row_lower=model.row_lower, row_upper=model.row_upper,
                col_lower=model.col_lower, col_upper=model.col_upper, objective_offset=model.objective_offset)


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", ["afiro", "adlittle", "israel"])
def test_warm_resolve_after_changes_equals_a_cold_solve(name, solver, data_dir):
    model = lp.read_mps(str(data_dir / (name + ".mps")))
    s = lp.Solver(solver)
    s.load(model)
    assert s.solve() == "optimal"
    arrays = model_arrays(model)
    x = s.x
    # Tighten the bound of the largest basic column, move a row bound and change costs.
    j = int(np.argmax(np.where(np.array(s.col_status) == "basic", np.abs(x), -1)))
    col_upper = arrays["col_upper"].copy()
    col_upper[j] = 0.5 * x[j] if x[j] > 0 else col_upper[j]
    col_lower = arrays["col_lower"].copy()
    if x[j] <= 0:
        col_lower[j] = 0.5 * x[j]
    act = s.row_activity
    i = int(np.argmax(np.isfinite(arrays["row_upper"]) & (arrays["row_lower"] != arrays["row_upper"])))
    row_upper = arrays["row_upper"].copy()
    row_upper[i] = row_upper[i] + 0.1 * (1 + abs(row_upper[i]))
    c = arrays["c"] * (1 + 0.01 * np.cos(np.arange(model.num_cols)))
    s.set_col_bounds(j, col_lower[j], col_upper[j])
    s.set_row_bounds(i, arrays["row_lower"][i], row_upper[i])
    s.set_objective(c)
    warm = s.solve()
    assert act is not None
    cold = lp.Solver(solver)
    cold.load(lp.Model(**dict(arrays, c=c, col_lower=col_lower, col_upper=col_upper, row_upper=row_upper)))
    assert cold.solve() == warm
    if warm == "optimal":
        assert math.isclose(s.objective, cold.objective, rel_tol=1e-9, abs_tol=1e-9)
        check_kkt(lp.Model(**dict(arrays, c=c, col_lower=col_lower, col_upper=col_upper, row_upper=row_upper)), s)
    # A re-solve of an unchanged LP is warm: no pivot.
    s.solve()
    assert s.iterations == 0


def small():
    # minimise -x - 2y  s.t.  x + y <= 4, x - y >= -2, 0 <= x <= 3, 0 <= y
    return dict(c=[-1.0, -2.0], row_lower=[-math.inf, -2.0], row_upper=[4.0, math.inf],
                col_lower=[0.0, 0.0], col_upper=[3.0, math.inf])


@pytest.mark.parametrize("solver", SOLVERS)
def test_model_from_dense_triple_and_scipy(solver):
    dense = np.array([[1.0, 1.0], [1.0, -1.0]])
    forms = [dense, dense.tolist(), (dense.T.reshape(-1), [0, 1, 0, 1], [0, 2, 4]), scipy.sparse.csr_matrix(dense),
             (np.array([1.0, 1, 1, -1]), np.array([0, 1, 0, 1]), np.array([0, 2, 4]), (2, 2))]
    for A in forms:
        m = lp.Model(A=A, **small())
        np.testing.assert_array_equal(m.dense_A(), dense)
        s = lp.Solver(solver)
        s.load(m)
        assert s.solve() == "optimal"
        np.testing.assert_allclose(s.x, [1.0, 3.0], atol=1e-12)
        assert math.isclose(s.objective, -7.0)
        np.testing.assert_allclose(s.duals, [-1.5, 0.5], atol=1e-12)
    s.set_col_bounds(0, 2.0, 3.0)
    assert s.solve() == "infeasible" or s.objective >= -7.0
    s.set_row_bounds(1, -math.inf, math.inf)
    s.set_col_bounds(1, 0.0, math.inf)
    s.set_cost(0, 0.0)
    s.set_col_bounds(0, 0.0, 3.0)
    s.set_cost(1, -1.0)
    s.set_row_bounds(0, -math.inf, math.inf)
    assert s.solve() == "unbounded"


def test_model_and_solver_input_errors(tmp_path):
    args = small()
    with pytest.raises(ValueError, match="row R1"):
        lp.Model(A=np.eye(2), **dict(args, row_lower=[0.0, 5.0], row_upper=[1.0, 1.0]))
    with pytest.raises(ValueError):
        lp.Model(A=np.array([[1.0, math.nan], [0, 1]]), **args)
    with pytest.raises(ValueError, match="A"):
        lp.Model(A=np.eye(3), **args)
    with pytest.raises(ValueError, match="col_upper"):
        lp.Model(A=np.eye(2), **dict(args, col_upper=[1.0]))
    with pytest.raises(ValueError, match="unknown solver 'nope'"):
        lp.Solver("nope")
    s = lp.Solver()
    with pytest.raises(ValueError, match="no model loaded"):
        s.solve()
    s.load(lp.Model(A=np.eye(2), **args))
    with pytest.raises(ValueError):
        s.set_col_bounds(5, 0.0, 1.0)
    with pytest.raises(ValueError):
        s.set_col_bounds(0, 2.0, 1.0)
    bad = tmp_path / "bad.mps"
    bad.write_text("NAME x\nROWS\n N obj\nCOLUMNS\n    x obj 1.0 nope 2\nENDATA\n")
    with pytest.raises(ValueError, match="bad.mps:5"):
        lp.read_mps(str(bad))
    with pytest.raises(ValueError):
        lp.read_mps(str(tmp_path / "missing.mps"))
    s = lp.Solver()
    s.load(lp.Model(A=np.eye(2), **args))
    s.set_options(iteration_limit=0)
    assert s.solve() == "iteration_limit"
    with pytest.raises(RuntimeError, match="only after an optimal solve"):
        s.x


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("name", ["afiro", "adlittle"])
def test_warm_replay_of_many_changes_checks_every_answer(name, solver, data_dir):
    """30 rounds of in-place bound and cost changes, each warm re-solve against a cold solve of the
    same model built from arrays (the HiGHS-style replay test)."""
    model = lp.read_mps(str(data_dir / (name + ".mps")))
    arrays = model_arrays(model)
    rng = np.random.default_rng(21)
    s = lp.Solver(solver)
    s.load(model)
    assert s.solve() == "optimal"
    col_lower, col_upper, c = arrays["col_lower"].copy(), arrays["col_upper"].copy(), arrays["c"].copy()
    statuses = set()
    for _ in range(30):
        x = s.x if s.status == "optimal" else np.zeros(model.num_cols)
        j = int(rng.integers(model.num_cols))
        # Move column j's upper bound around its current value (never below its lower bound).
        hi = max(col_lower[j], x[j] * rng.uniform(0.3, 1.5) if x[j] > 0 else arrays["col_upper"][j])
        col_upper[j] = hi
        s.set_col_bounds(j, col_lower[j], hi)
        k = int(rng.integers(model.num_cols))
        c[k] = arrays["c"][k] * rng.uniform(0.5, 1.5)
        s.set_cost(k, c[k])
        warm = s.solve()
        statuses.add(warm)
        cold = lp.Solver(solver)
        cold.load(lp.Model(**dict(arrays, c=c, col_lower=col_lower, col_upper=col_upper)))
        assert cold.solve() == warm
        if warm == "optimal":
            assert math.isclose(s.objective, cold.objective, rel_tol=1e-9, abs_tol=1e-8)
    assert "optimal" in statuses


def test_nan_is_rejected_not_solved():
    s = lp.Solver()
    s.load(lp.Model(A=np.eye(2), **small()))
    with pytest.raises(ValueError):
        s.set_col_bounds(0, math.nan, 1.0)
    with pytest.raises(ValueError):
        s.set_row_bounds(0, -1.0, math.nan)
    with pytest.raises(ValueError):
        s.set_objective([math.nan, 1.0])
