// Internal: lp::detail::DualRatioTest — the dual simplex's choice of the entering variable
// (CHUZC): the bound-flipping ratio test with Harris tolerances over the pivotal row, HiGHS's
// HEkkDualRow. Owns the candidate list and the bound flips it chooses. Not part of the public API.
//
// Dual step convention (lp/simplex/DualSimplex.cpp): with sign s = +1 when the leaving x_p goes to
// its lower bound and −1 to its upper, and t = |θ_d| ≥ 0, the reduced costs move as
// d_j(t) = d_j + s t α_j. A candidate is a non-basic j whose d_j moves towards the wrong sign.
#pragma once

#include <vector>

#include "lp/simplex/BasisState.h"
#include "lp/simplex/PivotRow.h"
#include "lp/simplex/ScaledLp.h"

namespace lp::detail {

// Dual ratio test eligibility of non-basic j with status st, reduced cost dj and sa = s·α_j:
// true when increasing t drives d_j towards the wrong sign, with *dfeas its current slack (≥ 0
// when dual feasible). Fixed variables never enter.
inline bool enteringSlack(VarStatus st, double dj, double sa, double* dfeas) {
  switch (st) {
    case VarStatus::kAtLower:
      *dfeas = dj;
      return sa < 0.0;
    case VarStatus::kAtUpper:
      *dfeas = -dj;
      return sa > 0.0;
    case VarStatus::kAtZero:
      *dfeas = sa < 0.0 ? dj : -dj;
      return true;
    default:
      return false;
  }
}

class DualRatioTest {
 public:
  void setup(int N);

  // CHUZC for leaving x_p with sign s, slope = |x_p − its target bound| (the dual objective's
  // initial slope) and slopeTol = tolP of x_p. Candidates with |α_j| ≥ kPivotTolerance, ratio
  // max(dfeas, 0)/|α_j| and Harris ratio (dfeas + kHarrisFraction·tolD_j)/|α_j|. Repeatedly: the
  // group of candidates with ratio ≤ the smallest Harris ratio is passed (their bounds flipped,
  // slope reduced by Σ|α_j|·range_j) while all are boxed and the slope stays above slopeTol;
  // otherwise the group's largest |α_j| enters. Returns the entering j, or −1 when no candidate
  // is left; flips() then lists the boxed variables to flip (only meaningful when j ≥ 0).
  int chooseColumn(const PivotRow& row, const BasisState& basis, const ScaledLp& lp, double sign,
                   double slope, double slopeTol);
  int numFlips() const { return numFlips_; }
  const int* flips() const { return flips_.data(); }

  // Largest change of x_p (in the direction sign) that the non-basic bounds allow along the
  // pivotal row (+inf when a free or one-sided variable can move it without limit): the
  // infeasibility certificate's test when chooseColumn finds nothing.
  static double rowChangeBound(const PivotRow& row, const BasisState& basis, const ScaledLp& lp,
                               double sign);

 private:
  std::vector<int> candidate_;  // size N
  std::vector<double> ratio_, harris_, absAlpha_;
  std::vector<int> flips_;      // size N
  int numFlips_ = 0;
};

}  // namespace lp::detail
