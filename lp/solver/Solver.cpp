#include "lp/solver/Solver.h"

#include <stdexcept>
#include <string>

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
    case Status::kInterrupted: return "interrupted";
  }
  return "unknown";
}

namespace detail {
void checkBoundsRangeArguments(const char* where, int first, int count, const double* lower,
                               const double* upper) {
  if (count < 0)
    throw std::invalid_argument(std::string(where) + ": count " + std::to_string(count) +
                                " (first " + std::to_string(first) + ") must be >= 0");
  if (count > 0 && (lower == nullptr || upper == nullptr))
    throw std::invalid_argument(std::string(where) + ": lower and upper must point to " +
                                std::to_string(count) + " entries each (got a null pointer)");
}

void checkCoefficientsArguments(const char* where, int count, const int* rows, const int* cols,
                                const double* values) {
  if (count < 0)
    throw std::invalid_argument(std::string(where) + ": count " + std::to_string(count) +
                                " is negative");
  if (count > 0 && (rows == nullptr || cols == nullptr || values == nullptr))
    throw std::invalid_argument(std::string(where) + ": rows, cols and values must point to " +
                                std::to_string(count) + " entries each (got a null pointer)");
}
}  // namespace detail

void Solver::setCoefficients(int count, const int* rows, const int* cols, const int* /*positions*/,
                             const double* values) {
  detail::checkCoefficientsArguments("lp::Solver::setCoefficients", count, rows, cols, values);
  for (int k = 0; k < count; ++k) setCoefficient(rows[k], cols[k], values[k]);
}

void Solver::setRowBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("lp::Solver::setRowBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) setRowBounds(first + k, lower[k], upper[k]);
}

void Solver::setColBoundsRange(int first, int count, const double* lower, const double* upper) {
  detail::checkBoundsRangeArguments("lp::Solver::setColBoundsRange", first, count, lower, upper);
  for (int k = 0; k < count; ++k) setColBounds(first + k, lower[k], upper[k]);
}

}  // namespace lp
