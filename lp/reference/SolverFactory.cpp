// lp::makeSolver / lp::availableSolvers (declared in lp/solver/Solver.h). Lives in lpctl_lp_reference so
// that lpctl_lp itself never depends on GLPK or CLP; "simplex" is the in-house lp::Simplex.
#include <stdexcept>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/reference/ClpSolver.h"
#include "lp/reference/GlpkSolver.h"

namespace lp {

std::vector<std::string> availableSolvers() {
#ifdef LPCTL_WITH_REFERENCE_SOLVERS
  return {"simplex", "glpk", "clp"};
#else
  return {"simplex"};
#endif
}

std::unique_ptr<Solver> makeSolver(const std::string& name) {
  if (name == "simplex") return std::make_unique<Simplex>();
#ifdef LPCTL_WITH_REFERENCE_SOLVERS
  if (name == "glpk") return std::make_unique<GlpkSolver>();
  if (name == "clp") return std::make_unique<ClpSolver>();
#else
  if (name == "glpk" || name == "clp")
    throw std::invalid_argument("solver '" + name +
                                "' was not compiled in (rebuild with LPCTL_WITH_REFERENCE_SOLVERS=ON; "
                                "available: simplex)");
#endif
  std::string expected;
  for (const std::string& s : availableSolvers()) expected += (expected.empty() ? "" : ", ") + s;
  throw std::invalid_argument("unknown solver '" + name + "' (expected one of: " + expected + ")");
}

}  // namespace lp
