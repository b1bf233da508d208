// lp::detail::SplitTwins: finding the twin pairs and exchanging basic split variables for their
// twins in one step (the method and why: lp/simplex/SplitTwins.h).
#include "lp/simplex/SplitTwins.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace lp::detail {

namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  return h;
}
}  // namespace

void SplitTwins::find() {
  const ScaledLp& lp = s_.lp;
  const int m = lp.m, n = lp.n;
  const std::vector<int>& aStart = lp.aStart;
  const std::vector<int>& aIndex = lp.aIndex;
  const std::vector<double>& aValue = lp.aValue;
  twin_.assign(n, -1);
  positions_.assign(m, 0);
  rowMark_.assign(m, 0);
  dualChange_.setup(m);
  hasTwins_ = false;
  // Hash of (pattern, |values|): twins hash alike; candidates are then compared exactly.
  std::vector<std::uint64_t> hash(n, 0);
  std::vector<int> order;
  order.reserve(n);
  for (int j = 0; j < n; ++j) {
    if (aStart[j + 1] == aStart[j]) continue;
    std::uint64_t h = static_cast<std::uint64_t>(aStart[j + 1] - aStart[j]);
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) {
      const double a = std::fabs(aValue[p]);
      std::uint64_t bits;
      std::memcpy(&bits, &a, sizeof bits);
      h = mix(mix(h, static_cast<std::uint64_t>(aIndex[p])), bits);
    }
    hash[j] = h;
    order.push_back(j);
  }
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return hash[a] != hash[b] ? hash[a] < hash[b] : a < b; });
  auto negatives = [&](int j, int k) {
    if (aStart[j + 1] - aStart[j] != aStart[k + 1] - aStart[k]) return false;
    for (int p = aStart[j], q = aStart[k]; p < aStart[j + 1]; ++p, ++q)
      if (aIndex[p] != aIndex[q] || aValue[p] != -aValue[q]) return false;
    return true;
  };
  for (std::size_t g = 0; g < order.size();) {
    std::size_t end = g + 1;
    while (end < order.size() && hash[order[end]] == hash[order[g]]) ++end;
    for (std::size_t a = g; a < end; ++a) {
      const int j = order[a];
      if (twin_[j] >= 0) continue;
      for (std::size_t b = a + 1; b < end; ++b) {
        const int k = order[b];
        if (twin_[k] < 0 && negatives(j, k)) {
          twin_[j] = k;
          twin_[k] = j;
          hasTwins_ = true;
          break;
        }
      }
    }
    g = end;
  }
}

void SplitTwins::breakIfChanged(int j, int p) {
  const int k = twin_[j];
  if (k < 0) return;
  const ScaledLp& lp = s_.lp;
  const int q = lp.aStart[k] + (p - lp.aStart[j]);
  if (lp.aValue[q] == -lp.aValue[p]) return;
  twin_[j] = -1;
  twin_[k] = -1;
}

void SplitTwins::priceDualChange() {
  // Δy is denser than price()'s row-wise limit when many twins are exchanged (492 of m = 1000
  // rows at the chain's t = 3π/2), and the column-wise price then visits all of A' and n; the
  // columns that meet Δy's rows give the same bits for much less when those rows are short.
  const ScaledLp& lp = s_.lp;
  const SparseVector& dy = dualChange_;
  if (dy.count >= 0 && dy.count >= kDenseRowFraction * lp.m) {
    long long metEntries = 0;
    for (int t = 0; t < dy.count; ++t) {
      const int i = dy.index[t];
      metEntries += lp.arStart[i + 1] - lp.arStart[i];
    }
    if (2 * metEntries < static_cast<long long>(lp.aStart[lp.n]) + lp.n) {
      s_.row.priceMetColumns(dy, lp, s_.basis);
      return;
    }
  }
  s_.priceRow(dy);
}

int SplitTwins::exchange(int* enteredInfeasible) {
  if (enteredInfeasible) *enteredInfeasible = 0;
  if (!hasTwins_) return 0;
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const int m = lp.m, n = lp.n;
  // Raw pointers throughout: VarStatus and rowMark_ are char-sized, and a char store may alias
  // the vectors' data pointers, which the loops then reloaded after every status store.
  const double* workCost = s.workCost.data();
  const double* lower = lp.lower.data();
  const double* upper = lp.upper.data();
  const double* tolP = lp.tolP.data();
  const int* aStart = lp.aStart.data();
  const int* aIndex = lp.aIndex.data();
  const int* twin = twin_.data();
  int* basicVar = b.basicVar.data();
  int* basisPos = b.basisPos.data();
  VarStatus* status = b.status.data();
  double* x = b.x.data();
  double* d = b.d.data();
  int* positions = positions_.data();
  char* rowMark = rowMark_.data();
  // Candidates: basic v < 0 = its lower bound, twin t non-basic at its lower bound 0, and
  // c_v + c_t ≥ 0 (else d'_v would be dual infeasible). The primal test first: most basics
  // are feasible (x and tolP have size N, so a logical v is read safely before v < n).
  int count = 0;
  for (int k = 0; k < m; ++k) {
    const int v = basicVar[k];
    if (!(x[v] < -tolP[v]) || v >= n) continue;
    const int t = twin[v];
    if (t < 0 || basisPos[t] >= 0 || status[t] != VarStatus::kAtLower) continue;
    if (lower[v] != 0.0 || lower[t] != 0.0 || x[t] != 0.0) continue;
    if (workCost[v] + workCost[t] < 0.0) continue;
    positions[count++] = k;
  }
  // Δy = B⁻ᵀg, then α_j = Δyᵀ[A −I]_j in the pivot row (priced from Δy), d'_j = d_j − α_j.
  // When some d'_j would be dual infeasible, the candidates whose leaving column shares a row
  // with such a j are dropped and the rest tried again (exact for block-diagonal couplings such
  // as the chain's input row; at most kTwinRetries times, then nothing is exchanged).
  PivotRow& row = s.row;
  for (int attempt = 0;; ++attempt) {
    if (count == 0) return 0;
    dualChange_.clear();
    {
      double* g = dualChange_.value.data();
      int* gIndex = dualChange_.index.data();
      for (int e = 0; e < count; ++e) {
        const int k = positions[e];
        const int v = basicVar[k];
        g[k] = -(workCost[v] + workCost[twin[v]]);
        gIndex[e] = k;
      }
      dualChange_.count = count;
    }
    s.factor.btranSparse(dualChange_);
    // The entering twins count as basic from here on (their d' is 0, not tested).
    for (int e = 0; e < count; ++e) basisPos[twin[basicVar[positions[e]]]] = positions[e];
    priceDualChange();
    // d'_j is kept in the row's value (the same difference the update below stores).
    int violations = 0;
    {
      double* alpha = row.value.data();
      const int* list = row.list.data();
      const int listCount = static_cast<int>(row.list.size());
      for (int t = 0; t < listCount; ++t) {
        const int j = list[t];
        if (basisPos[j] >= 0) continue;
        const double dj = d[j] - alpha[j];
        alpha[j] = dj;
        if (!s.dualInfeasibleWith(j, dj)) continue;
        ++violations;
        if (j < n) {
          for (int p = aStart[j]; p < aStart[j + 1]; ++p) rowMark[aIndex[p]] = 1;
        } else {
          rowMark[j - n] = 1;
        }
      }
    }
    if (violations == 0) break;
    for (int e = 0; e < count; ++e) basisPos[twin[basicVar[positions[e]]]] = -1;
    row.clear();
    int kept = 0;
    for (int e = 0; e < count; ++e) {
      const int v = basicVar[positions[e]];
      bool touches = false;
      for (int p = aStart[v]; p < aStart[v + 1] && !touches; ++p) touches = rowMark[aIndex[p]];
      if (!touches) positions[kept++] = positions[e];
    }
    std::fill(rowMark_.begin(), rowMark_.end(), 0);
    if (kept == count || attempt + 1 >= kTwinRetries) return 0;
    count = kept;
  }
  {
    const double* dNew = row.value.data();
    for (const int j : row.list)
      if (basisPos[j] < 0) d[j] = dNew[j];
  }
  row.clear();
  int infeasible = 0;
  for (int e = 0; e < count; ++e) {
    const int k = positions[e];
    const int v = basicVar[k];
    const int t = twin[v];
    const double xv = x[v];
    // v leaves at its lower bound 0 (fixed when its upper bound is 0 too); x_B' = D x_B.
    // BasisState::replaceBasic(k, t, ...) inline; basisPos[t] = k is already set.
    basicVar[k] = t;
    basisPos[v] = -1;
    status[t] = VarStatus::kBasic;
    status[v] = leavingStatus(lower[v], upper[v], true);
    x[v] = 0.0;
    x[t] = -xv;
    d[t] = 0.0;
    d[v] = workCost[v] + workCost[t];
    // computePrimal's test on x_t = −x_v > tolP_v > 0 = lower_t: only the upper bound can fail.
    infeasible += -xv > upper[t] + tolP[t];
  }
  if (enteredInfeasible) *enteredInfeasible = infeasible;
  s.factor.negateColumns(positions, count);
  s.stats.twinExchanges += count;
  return count;
}

}  // namespace lp::detail
