// Internal: lp::detail::DualPricing — the dual simplex's choice of the leaving row (CHUZR) and the
// state it needs, HiGHS's HEkkDualRHS plus the edge weights:
//   - dual steepest-edge weights w_k ≈ ‖e_kᵀB⁻¹‖² by basis position (exact for the slack basis,
//     where all are 1; kept through pivots by updateWeights, reset to 1 by basis changes that do
//     not maintain them: a new or repaired basis, a primal pivot);
//   - the squared primal infeasibility of every basic variable and a list (a superset) of the
//     infeasible positions, kept current where x_B changes, so that chooseRow is O(#infeasible).
// Not part of the public API.
#pragma once

#include <algorithm>
#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/simplex/BasisState.h"
#include "lp/simplex/ScaledLp.h"
#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

class DualPricing {
 public:
  void setup(int m);

  // ---- dual steepest-edge weights ----
  void resetWeights() { std::fill(weight_.begin(), weight_.end(), 1.0); }
  void resetWeight(int k) { weight_[k] = 1.0; }
  // The exact weight ‖ρ_r‖² of a row just btran'd.
  void setWeight(int k, double w) { weight_[k] = w; }
  // After the dual pivot on row r with column α = colAq (alphaR = α_r), τ = B⁻¹ρ_r in colDse and
  // rhoNorm2 = ‖ρ_r‖² (all with the old basis): w_k += (α_k/α_r)² ‖ρ_r‖² − 2 (α_k/α_r) τ_k for
  // k ≠ r, w_r = ‖ρ_r‖²/α_r², each floored at kDseWeightFloor.
  void updateWeights(const SparseVector& colAq, const SparseVector& colDse, int r, double alphaR,
                     double rhoNorm2);

  // ---- primal infeasibilities of the basics ----
  // Rebuilds the infeasibility of every position and the list. knownInfeasible ≥ 0: the number
  // of infeasible positions is known (computePrimal's count on the same x_B, the same test):
  // the scan stops at the last of them. The positions after it keep their old infeasSq_, which
  // nothing reads while they are not listed (chooseRow reads listed positions only; every other
  // use writes first).
  void recomputeInfeasibilities(const BasisState& basis, const ScaledLp& lp,
                                int knownInfeasible = -1);
  // Position k after x of its basic variable changed.
  void updateInfeasibility(int k, const BasisState& basis, const ScaledLp& lp) {
    const int v = basis.basicVar[k];
    const double xv = basis.x[v];
    double inf = 0.0;
    if (xv < lp.lower[v] - lp.tolP[v]) inf = lp.lower[v] - xv;
    else if (xv > lp.upper[v] + lp.tolP[v]) inf = xv - lp.upper[v];
    infeasSq_[k] = inf * inf;
    if (inf > 0.0 && !inList_[k]) {
      inList_[k] = 1;
      list_.push_back(k);
    }
  }

  // The same for positions[0..count) in that order (the list grows in the same order), through
  // raw pointers: inList_ is a char array, whose stores made the inline form reload every vector.
  void updateInfeasibilities(const int* positions, int count, const BasisState& basis,
                             const ScaledLp& lp) {
    const int* basicVar = basis.basicVar.data();
    const double* x = basis.x.data();
    const double* lower = lp.lower.data();
    const double* upper = lp.upper.data();
    const double* tolP = lp.tolP.data();
    double* infeasSq = infeasSq_.data();
    char* inList = inList_.data();
    for (int t = 0; t < count; ++t) {
      const int k = positions[t];
      const int v = basicVar[k];
      const double xv = x[v];
      double inf = 0.0;
      if (xv < lower[v] - tolP[v]) inf = lower[v] - xv;
      else if (xv > upper[v] + tolP[v]) inf = xv - upper[v];
      infeasSq[k] = inf * inf;
      if (inf > 0.0 && !inList[k]) {
        inList[k] = 1;
        list_.push_back(k);
      }
    }
  }

  // CHUZR: the position with the largest infeasibility² / weight (ties: the lowest position), or
  // −1 when no basic variable is infeasible. Drops positions that became feasible from the list.
  int chooseRow();

 private:
  std::vector<double> weight_;    // size m
  std::vector<double> infeasSq_;  // size m
  std::vector<int> list_;         // infeasible positions (superset), capacity m
  std::vector<char> inList_;      // size m
};

}  // namespace lp::detail
