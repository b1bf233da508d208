// lp::registerReferenceSolvers — makes the GLPK and CLP adapters (lp/reference/GlpkSolver.h,
// ClpSolver.h) reachable through lp::makeSolver("glpk") and lp::makeSolver("clp"), after
// "simplex" in lp::availableSolvers(). Part of lpctl's internal reference library
// (lpctl_lp_reference: the lpctl executable, the tests and the benchmarks; not installed), whose
// programs call it once at start-up (lpctl: app::runCli; tests: tests/TestMain.cpp; benchmarks:
// their main). Idempotent. Built without LPCTL_WITH_REFERENCE_SOLVERS, it registers both names as
// unavailable, so that makeSolver says why ("was not compiled in ...") instead of "unknown".
// Why an explicit call and no static initialiser: see lp::makeSolver in lp/solver/Solver.h.
#pragma once

namespace lp {

void registerReferenceSolvers();

}  // namespace lp
