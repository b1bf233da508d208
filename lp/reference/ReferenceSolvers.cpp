// lp::registerReferenceSolvers (lp/reference/ReferenceSolvers.h).
#include "lp/reference/ReferenceSolvers.h"

#include <memory>

#include "lp/reference/ClpSolver.h"
#include "lp/reference/GlpkSolver.h"
#include "lp/solver/Solver.h"

namespace lp {

void registerReferenceSolvers() {
#ifdef LPCTL_WITH_REFERENCE_SOLVERS
  registerSolver("glpk",
                 []() -> std::unique_ptr<Solver> { return std::make_unique<GlpkSolver>(); });
  registerSolver("clp", []() -> std::unique_ptr<Solver> { return std::make_unique<ClpSolver>(); });
#else
  const char* reason =
      "was not compiled in (rebuild with LPCTL_WITH_REFERENCE_SOLVERS=ON; available: simplex)";
  registerUnavailableSolver("glpk", reason);
  registerUnavailableSolver("clp", reason);
#endif
}

}  // namespace lp
