// lp::checkKkt — an independent check of an LP answer against the optimality (KKT) conditions of
// the model, using only the Model and the Result's x, rowDual and reducedCost (no solver state).
//
// Conventions (those of lp::Result): y = rowDual, d = c − Aᵀy. At an optimum of
//     min cᵀx  s.t.  rl ≤ Ax ≤ ru,  l ≤ x ≤ u
// the conditions are
//   primal feasibility   l ≤ x ≤ u,  rl ≤ Ax ≤ ru
//   dual feasibility     d_j ≥ 0 unless u_j < ∞ (x_j may sit at its upper bound), d_j ≤ 0 unless
//                        l_j > −∞;  likewise y_i ≥ 0 unless ru_i < ∞, y_i ≤ 0 unless rl_i > −∞
//   complementarity      d_j > 0 ⇒ x_j = l_j,  d_j < 0 ⇒ x_j = u_j  (and the same for y_i, Ax)
//
// Bounds are read as the solvers read them (lp::solverBound: magnitudes from 1e20 on infinite).
// Every figure is scaled so that tests can use one tolerance (e.g. 1e-9) for LPs of any magnitude:
//   primal:  violation / (1 + |violated bound|)
//   dual:    wrong-signed part of d_j / (1 + |c_j|) and of y_i / (1 + max|c|)
//   complementarity: min(|d_j| / (1 + |c_j|), distance of x_j to the bound d_j asks for / (1 + |bound|))
//            (rows: min(|y_i| / (1 + max|c|), distance of (Ax)_i to its bound / (1 + |bound|)))
// The "by terms" figures (…ByTerms, maxViolationByTerms) are the backward view for answers with
// huge entries, whose A x and c − Aᵀy carry rounding errors of ~1e-16 · Σ_j |a_ij x_j| and
// ~1e-16 · Σ_i |a_ij y_i| whatever the solver (seen: x ~ 1e11 in a row with bound ~1 gave 1e-5
// "violations" from every solver at the exact optimal vertex): a row's distance to its bound is
// also divided by Σ_j |a_ij x_j|, a column's dual by Σ_i |a_ij y_i|; otherwise as above.
// Cost: O(nnz(A) + m + n).
#pragma once

#include <string>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp {

struct KktReport {
  double maxPrimalInfeasibility = 0.0;   // scaled, over columns and rows (rows use A x from x)
  double maxPrimalInfeasibilityByTerms = 0.0;  // the by-terms figures (see above)
  double maxDualInfeasibilityByTerms = 0.0;
  double maxComplementarityByTerms = 0.0;
  double maxDualInfeasibility = 0.0;     // scaled, over columns (d recomputed) and rows (y)
  double maxComplementarity = 0.0;       // scaled complementarity violation
  double reducedCostMismatch = 0.0;      // max |reported d_j − (c_j − a_jᵀy)| / (1 + |c_j|)
  double rowActivityMismatch = 0.0;      // max |reported rowActivity_i − (Ax)_i| / (1 + |(Ax)_i|)
  double objectiveMismatch = 0.0;        // |reported objective − (cᵀx + offset)| / (1 + |objective|)
  double dualityGap = 0.0;               // |primal objective − dual objective| / (1 + |primal objective|)
  int worstPrimalIndex = -1;             // column j, or numCols + i for row i
  int worstDualIndex = -1;               // same indexing
  int worstComplementarityIndex = -1;    // same indexing

  // Largest of the three KKT figures (primal, dual, complementarity).
  double maxViolation() const;
  // Largest of the three by-terms figures.
  double maxViolationByTerms() const;
  // One-line human readable summary (for test failure messages).
  std::string summary() const;
};

// Throws std::invalid_argument if the Result's vectors do not match the model's sizes (x and
// rowDual are required; reducedCost and rowActivity are checked only when present).
KktReport checkKkt(const Model& model, const Result& result);

}  // namespace lp
