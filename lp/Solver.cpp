#include "lp/Solver.h"

namespace lp {

const char* toString(Status s) {
  switch (s) {
    case Status::kNotSolved: return "not_solved";
    case Status::kOptimal: return "optimal";
    case Status::kInfeasible: return "infeasible";
    case Status::kUnbounded: return "unbounded";
    case Status::kIterationLimit: return "iteration_limit";
    case Status::kTimeLimit: return "time_limit";
    case Status::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

}  // namespace lp
