#include "lp/simplex/DualPricing.h"

namespace lp::detail {

void DualPricing::setup(int m) {
  weight_.assign(m, 1.0);
  infeasSq_.assign(m, 0.0);
  list_.assign(m, 0);  // capacity m, pages touched now
  list_.clear();
  inList_.assign(m, 0);
}

void DualPricing::updateWeights(const SparseVector& colAq, const SparseVector& colDse, int r,
                                double alphaR, double rhoNorm2) {
  // Through local pointers (a weight store may alias the vectors' data pointers as far as the
  // compiler knows; issue 20: 1.46 k -> 1.33 k instructions a pivot, bench/profile_horizon
  // pivot1, mass-offset H = 50). The same operations.
  const int* index = colAq.index.data();
  const double* alpha = colAq.value.data();
  const double* tau = colDse.value.data();
  double* weight = weight_.data();
  const int count = colAq.count;
  for (int t = 0; t < count; ++t) {
    const int k = index[t];
    if (k == r) continue;
    const double a = alpha[k];
    const double ratio = a / alphaR;
    const double w = weight[k] + ratio * (ratio * rhoNorm2 - 2.0 * tau[k]);
    weight[k] = std::max(w, kDseWeightFloor);
  }
  weight_[r] = std::max(rhoNorm2 / (alphaR * alphaR), kDseWeightFloor);
}

void DualPricing::recomputeInfeasibilities(const BasisState& basis, const ScaledLp& lp,
                                           int knownInfeasible) {
  // updateInfeasibility for every position on raw pointers (as updateInfeasibilities): the list
  // is empty and every flag 0 after the clear, so it lists the infeasible positions in order.
  // Issue 20 (callgrind, mass-offset H = 50, the one-pivot samples, m = 100): 2.65 k -> 2.15 k a
  // call.
  char* inList = inList_.data();
  for (int k : list_) inList[k] = 0;
  list_.clear();
  const int m = static_cast<int>(weight_.size());
  // (a count of m or more, or none: the whole scan)
  const int stopAt = knownInfeasible >= 0 && knownInfeasible < m ? knownInfeasible : m + 1;
  int found = 0;
  const int* basicVar = basis.basicVar.data();
  const double* x = basis.x.data();
  const double* lower = lp.lower.data();
  const double* upper = lp.upper.data();
  const double* tolP = lp.tolP.data();
  double* infeasSq = infeasSq_.data();
  for (int k = 0; k < m; ++k) {
    const int v = basicVar[k];
    const double xv = x[v];
    double inf = 0.0;
    if (xv < lower[v] - tolP[v]) inf = lower[v] - xv;
    else if (xv > upper[v] + tolP[v]) inf = xv - upper[v];
    infeasSq[k] = inf * inf;
    if (inf > 0.0) {
      inList[k] = 1;
      list_.push_back(k);
      if (++found == stopAt) return;
    }
  }
}

int DualPricing::chooseRow() {
  int best = -1, kept = 0;
  double bestScore = 0.0;
  const int count = static_cast<int>(list_.size());
  for (int t = 0; t < count; ++t) {
    const int k = list_[t];
    const double inf2 = infeasSq_[k];
    if (inf2 == 0.0) {
      inList_[k] = 0;
      continue;
    }
    list_[kept++] = k;
    const double score = inf2 / weight_[k];
    if (score > bestScore || (score == bestScore && k < best)) {
      bestScore = score;
      best = k;
    }
  }
  list_.resize(kept);
  return best;
}

}  // namespace lp::detail
