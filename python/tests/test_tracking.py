"""lpctl.HorizonLp and lpctl.TrackingLp from NumPy: a recorded scenario's LPs replayed give the
run's inputs, H = 1 equals the one-step LP, warm equals cold, and input checks."""

import math

import numpy as np
import pytest

import lpctl
from lpctl import lp

OPTIONS = dict(horizon=10, duration=0.3)


@pytest.fixture(scope="module")
def trace():
    return lpctl.record_horizon_trace("mass-offset", **OPTIONS)


@pytest.mark.parametrize("warm", [True, False])
def test_replay_of_a_recorded_run_gives_its_inputs(trace, warm):
    run = lpctl.run("mass-offset", **OPTIONS)
    hl = lpctl.HorizonLp(**trace["spec"], warm=warm)
    assert hl.horizon == 10 and hl.num_states == 2 and hl.num_inputs == 1 and hl.warm == warm
    u = np.array([hl.solve(x, t, c) for x, t, c in zip(trace["x"], trace["targets"], trace["c"])])
    assert len(u) == len(run)
    assert hl.status == "optimal"
    # The same LPs as the run's controller solved, so the same inputs (to rounding of a
    # different pivot path when cold).
    np.testing.assert_allclose(u[:, 0], run["u1"], rtol=0, atol=1e-12 if warm else 1e-9)
    states, inputs = hl.plan()
    assert states.shape == (2, 10) and inputs.shape == (1, 10)
    assert inputs[0, 0] == pytest.approx(u[-1, 0], abs=1e-12)


@pytest.mark.parametrize("solver", lp.available_solvers())
def test_the_model_is_the_lp_solved(trace, solver):
    hl = lpctl.HorizonLp(**trace["spec"])
    hl.solve(trace["x"][5], trace["targets"][5], trace["c"][5])
    m = hl.model()
    assert (m.num_cols, m.num_rows) == (hl.num_cols, hl.num_rows)
    s = lp.Solver(solver)
    s.load(m)
    assert s.solve() == "optimal"
    # The model carries the tie-break cost ε|u(0)| (relative 1e-6) that objective leaves out.
    assert s.objective == pytest.approx(hl.objective, rel=1e-5, abs=1e-9)


def test_horizon_one_equals_the_one_step_lp():
    rng = np.random.default_rng(7)
    n, r = 3, 2
    phi = np.eye(n) + 0.01 * rng.standard_normal((n, n))
    delta = 0.01 * rng.standard_normal((n, r))
    weights = np.array([1.0, 2.0, 0.5])
    hl = lpctl.HorizonLp(phi, delta, weights, [-1.0, -2.0], [1.0, 2.0], horizon=1)
    tl = lpctl.TrackingLp(delta, weights, [-1.0, -2.0], [1.0, 2.0])
    for _ in range(50):
        x = rng.standard_normal(n)
        c = 0.001 * rng.standard_normal(n)
        target = x + 0.01 * rng.standard_normal(n)
        u_h = hl.solve(x, target.reshape(n, 1), c)
        u_t = tl.solve(phi @ x + c, target)
        assert hl.status == tl.status == "optimal"
        np.testing.assert_allclose(u_h, u_t, atol=1e-9)
        assert hl.objective == pytest.approx(tl.objective, rel=1e-9, abs=1e-12)
        assert np.all(np.abs(u_t) <= [1.0, 2.0])
    # A new Δ on the pattern reaches both.
    delta2 = 1.5 * delta
    hl.set_delta(delta2)
    tl.set_delta(delta2)
    x = rng.standard_normal(n)
    np.testing.assert_allclose(hl.solve(x, x.reshape(n, 1) + 0.01), tl.solve(phi @ x, x + 0.01), atol=1e-9)


def test_replay_of_the_arm_with_factored_inputs():
    """arm-offset's horizon LPs (inputs factored through the mass matrix K, set per sample)."""
    options = dict(duration=0.1)
    trace = lpctl.record_horizon_trace("arm-offset", **options)
    assert trace["factored"]
    run = lpctl.run("arm-offset", **options)
    hl = lpctl.HorizonLp(**trace["spec"])
    u = []
    for k in range(len(trace["x"])):
        if trace["phi"][k] is not None:
            hl.set_phi(trace["phi"][k])
        hl.set_input_map(trace["model"][k])
        u.append(hl.solve(trace["x"][k], trace["targets"][k], trace["c"][k]))
    np.testing.assert_allclose(np.array(u), run.u, rtol=0, atol=1e-12)


def test_input_checks_name_the_field():
    with pytest.raises(ValueError, match="weights: expected an array of numbers, got None"):
        lpctl.HorizonLp(np.eye(2), np.ones((2, 1)))
    phi, delta, w = np.eye(2), np.array([[0.0], [0.001]]), [1.0, 1.0]
    with pytest.raises(ValueError, match="phi"):
        lpctl.HorizonLp(np.eye(3), delta, w, [-1.0], [1.0], horizon=5)
    with pytest.raises(ValueError, match="delta"):
        lpctl.HorizonLp(phi, np.zeros((2, 2)) + 1, w, [-1.0], [1.0], horizon=5)
    with pytest.raises(ValueError, match="u_upper"):
        lpctl.HorizonLp(phi, delta, w, [-1.0], [1.0, 2.0], horizon=5)
    with pytest.raises(ValueError, match="[Hh]orizon"):
        lpctl.HorizonLp(phi, delta, w, [-1.0], [1.0], horizon=0)
    with pytest.raises(ValueError, match="weight"):
        lpctl.HorizonLp(phi, delta, [-1.0, 1.0], [-1.0], [1.0], horizon=5)
    hl = lpctl.HorizonLp(phi, delta, w, [-1.0], [1.0], horizon=5)
    with pytest.raises(ValueError, match="targets"):
        hl.solve([0.0, 0.0], np.zeros((5, 2)))
    with pytest.raises(ValueError, match="x"):
        hl.solve([0.0], np.zeros((2, 5)))
    with pytest.raises(ValueError, match="pattern"):
        hl.set_delta(np.ones((2, 1)))
    with pytest.raises(ValueError, match="unknown solver"):
        lpctl.HorizonLp(phi, delta, w, [-1.0], [1.0], horizon=5, solver="nope")
    with pytest.raises(ValueError, match="formulation 'dense'"):
        lpctl.TrackingLp(delta, w, [-1.0], [1.0], formulation="dense")
    tl = lpctl.TrackingLp(delta, w, [-1.0], [1.0])
    with pytest.raises(ValueError, match="pattern"):
        tl.set_delta(np.ones((2, 1)))
    # An infeasible sample holds the last input and says why.
    hl = lpctl.HorizonLp(phi, delta, w, [-1.0], [1.0], horizon=5, x_lower=[-1.0, -1.0], x_upper=[1.0, 1.0])
    u = hl.solve([0.0, 0.0], np.full((2, 5), 0.5))
    assert hl.status == "optimal"
    u2 = hl.solve([5.0, 0.0], np.zeros((2, 5)))
    assert hl.status == "infeasible"
    np.testing.assert_array_equal(u2, u)
    assert math.isfinite(hl.solve_us)


def test_nan_data_is_rejected_not_solved():
    hl = lpctl.HorizonLp(np.eye(2), np.array([[0.0], [0.001]]), [1.0, 1.0], [-1.0], [1.0], horizon=3)
    with pytest.raises(ValueError):
        hl.solve([math.nan, 0.0], np.zeros((2, 3)))
    with pytest.raises(ValueError):
        hl.solve([0.0, 0.0], np.full((2, 3), math.nan))
    tl = lpctl.TrackingLp(np.array([[0.0], [0.001]]), [1.0, 1.0], [-1.0], [1.0])
    with pytest.raises(ValueError):
        tl.solve([math.nan, 0.0], [0.0, 0.0])
