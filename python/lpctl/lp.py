"""lpctl.lp: linear programs for lpctl's solvers (the C++ lp library).

    m = lpctl.lp.Model(c, A, row_lower, row_upper, col_lower, col_upper)   # or read_mps(path)
    s = lpctl.lp.Solver("simplex")      # "glpk", "clp": lpctl.lp.available_solvers()
    s.load(m); s.solve()                # -> "optimal"; s.objective, s.x, s.duals, s.col_status, ...
    s.set_col_bounds(0, 0.0, 2.0); s.solve()   # in place, warm re-solve from the held basis

Minimise c·x subject to row and column bounds; ±inf (or magnitudes from 1e20 on) for no bound.
"""

from ._lpctl import lp as _lp

Model = _lp.Model
Solver = _lp.Solver
read_mps = _lp.read_mps
available_solvers = _lp.available_solvers
INFINITE_BOUND = _lp.INFINITE_BOUND

__all__ = ["Model", "Solver", "read_mps", "available_solvers", "INFINITE_BOUND"]
