#include "lp/solver/Solver.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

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

int Solver::addCoefficientList(int count, const int* rows, const int* cols, const int* positions) {
  if (count < 0 || (count > 0 && (rows == nullptr || cols == nullptr)))
    throw std::invalid_argument("lp::Solver::addCoefficientList: count " + std::to_string(count) +
                                " must be >= 0 with rows and cols of count entries");
  CoefficientList list;
  list.rows.assign(rows, rows + count);
  list.cols.assign(cols, cols + count);
  list.positions.assign(count, -1);
  if (positions) list.positions.assign(positions, positions + count);
  defaultLists_.push_back(std::move(list));
  return static_cast<int>(defaultLists_.size()) - 1;
}

namespace detail {
void checkCoefficientListArguments(const char* where, int id, int lists, int count,
                                   const int* entries, const double* values) {
  if (id < 0 || id >= lists)
    throw std::invalid_argument(std::string(where) + ": unknown list " + std::to_string(id));
  if (count < 0)
    throw std::invalid_argument(std::string(where) + ": count " + std::to_string(count) +
                                " is negative");
  if (count > 0 && (entries == nullptr || values == nullptr))
    throw std::invalid_argument(std::string(where) + ": entries and values must point to " +
                                std::to_string(count) + " entries each (got a null pointer)");
}
[[noreturn]] void throwListEntry(const char* where, int id, int entry, int size) {
  throw std::invalid_argument(std::string(where) + ": entry " + std::to_string(entry) +
                              " of list " + std::to_string(id) + " outside 0.." +
                              std::to_string(size - 1));
}
}  // namespace detail

void Solver::setCoefficientList(int id, int count, const int* entries, const double* values) {
  detail::checkCoefficientListArguments("lp::Solver::setCoefficientList", id,
                                        static_cast<int>(defaultLists_.size()), count, entries, values);
  CoefficientList& list = defaultLists_[static_cast<std::size_t>(id)];
  const int size = static_cast<int>(list.rows.size());
  const std::size_t need = static_cast<std::size_t>(std::max(count, size));  // repeats allowed
  if (list.sentRows.size() < need) {  // the first call (or more entries than the list): sized once
    list.sentRows.resize(need);
    list.sentCols.resize(need);
    list.sentPositions.resize(need);
  }
  for (int k = 0; k < count; ++k) {
    const int e = entries[k];
    if (e < 0 || e >= size) {  // the entries before it are still set (setCoefficients' order)
      setCoefficients(k, list.sentRows.data(), list.sentCols.data(), list.sentPositions.data(), values);
      detail::throwListEntry("lp::Solver::setCoefficientList", id, e, size);
    }
    list.sentRows[k] = list.rows[e];
    list.sentCols[k] = list.cols[e];
    list.sentPositions[k] = list.positions[e];
  }
  setCoefficients(count, list.sentRows.data(), list.sentCols.data(), list.sentPositions.data(), values);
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
