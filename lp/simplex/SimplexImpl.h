// Internal: lp::Simplex::Impl — the solver behind the public class: the model copy the setters
// keep current, the shared SimplexCore, the algorithms that work on it and the driver that
// chooses between them. Not part of the public API.
//
// Parts (lp/simplex/, one file pair each):
//   ScaledLp        the scaled problem: A' by columns and rows, bounds, costs, tolerances
//   BasisState      basis, statuses, x and d, the non-basic bound rule, basis change, bound flip
//   DualPricing     DSE weights and the infeasibility list; the leaving row (CHUZR)
//   PivotRow        the priced row α_r (PRICE)
//   DualRatioTest   the bound-flipping Harris ratio test; the entering column (CHUZC)
//   SimplexCore     the shared state and the operations all algorithms use (rebuild, values)
//   DualSimplex     dual phase 2, the auxiliary-bounds phase 1, the clean-up pivots
//   PrimalSimplex   composite phase 1 + 2, Devex, bound perturbation
//   SplitTwins      the split-variable exchange
//   Scaling         the scale factors
// Simplex.cpp holds load, options and the setters, SimplexBatchUpdate.cpp the batched setters,
// SimplexDriver.cpp the driver (run) and the result.
#pragma once

#include <string>

#include "lp/model/Model.h"
#include "lp/simplex/DualSimplex.h"
#include "lp/simplex/PrimalSimplex.h"
#include "lp/simplex/Simplex.h"
#include "lp/simplex/SimplexCore.h"
#include "lp/simplex/SplitTwins.h"

namespace lp {

namespace detail {
// A bound pair the setters reject: NaN, lo > hi, lo = +inf or hi = −inf. Written as one
// subtraction and compare: lo − hi is NaN for a NaN operand and for lo = hi = ±inf, and > 0
// (possibly +inf) exactly when lo > hi, lo = +inf > hi or hi = −inf < lo; for lo ≤ hi the
// correctly rounded difference is ≤ 0 (−inf when one bound is infinite). Branch-free, so the
// batched setters' all-good check vectorises. Applied to bounds as solvers read them
// (lp::solverBound: magnitudes from 1e20 on are infinite), it is lp::badSolverBoundPair.
inline bool badBoundPair(double lo, double hi) { return !(lo - hi <= 0.0); }
// Throws the setters' std::invalid_argument for a bad pair of `what` ("row"/"column") `label`.
[[noreturn]] void throwBoundPair(const char* what, const std::string& label, double lo, double hi);
}  // namespace detail

struct Simplex::Impl {
  Model model;  // unscaled copy, kept current by the setters (names, results, row activities)
  bool loaded = false;
  detail::SimplexCore core;
  detail::DualSimplex dual{core};
  detail::PrimalSimplex primal{core};
  detail::SplitTwins twins{core};
  double lastSolveSeconds = 0.0;
  Status lastStatus = Status::kNotSolved;

  // ---- Simplex.cpp: coefficient lists (Solver::addCoefficientList) ----
  struct CoefficientList {
    std::vector<int> rows, cols, hints;  // as registered (hints −1 when none were given)
    std::vector<int> positions;          // each entry's index in model.A's storage
    // Each entry resolved against the loaded model (filled with positions when resolved): the
    // storage index p, its index in ScaledLp's row-wise copy, the row's logical, the column and
    // the row's and column's scales.
    // setCoefficientList reads one record per entry instead of three lists
    // and cscToCsr (fewer live pointers in its loop).
    struct Resolved {
      int p, csr, logical, col;  // logical: n + the row (the row's own index is not needed)
      double rowScale, colScale;  // ScaledLp's, which only load() (then the resolve) sets
    };
    std::vector<Resolved> resolvedEntries;
    bool resolved = false;               // false: the loaded model lacks an entry
  };
  std::vector<CoefficientList> coefficientLists;
  // positions from the hints or A.find; false (positions partial) when an entry is missing or
  // out of range.
  bool resolveCoefficientList(CoefficientList& list) const;

  // ---- SimplexDriver.cpp ----
  Status run();
  // Optimal exit: after a pivot burst, refactorise the (same) basis now, so that a later cheap
  // sample does not pay for reaching the update limit. x and d stay as they are.
  Status finishOptimal();
  Status finalStatus(detail::PhaseResult result);  // non-optimal phase outcome → Status + message
  void fillResult(Result& r) const;
  double userValue(int j) const;    // unscaled, clipped column value
  double objectiveValue() const;
  double basicObjectiveReference() const;  // objectiveValue's basic sum, the reference loop
};

}  // namespace lp
