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

int SplitTwins::exchange() {
  if (!hasTwins_) return 0;
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const std::vector<double>& workCost = s.workCost;
  // Candidates: basic v < 0 = its lower bound, twin t non-basic at its lower bound 0, and
  // c_v + c_t ≥ 0 (else d'_v would be dual infeasible).
  int count = 0;
  for (int k = 0; k < lp.m; ++k) {
    const int v = b.basicVar[k];
    if (v >= lp.n) continue;
    const int t = twin_[v];
    if (t < 0 || b.isBasic(t) || b.status[t] != VarStatus::kAtLower) continue;
    if (lp.lower[v] != 0.0 || lp.lower[t] != 0.0 || b.x[t] != 0.0) continue;
    if (!(b.x[v] < -lp.tolP[v])) continue;
    if (workCost[v] + workCost[t] < 0.0) continue;
    positions_[count++] = k;
  }
  // Δy = B⁻ᵀg, then α_j = Δyᵀ[A −I]_j in the pivot row (priced from Δy), d'_j = d_j − α_j.
  // When some d'_j would be dual infeasible, the candidates whose leaving column shares a row
  // with such a j are dropped and the rest tried again (exact for block-diagonal couplings such
  // as the chain's input row; at most kTwinRetries times, then nothing is exchanged).
  for (int attempt = 0;; ++attempt) {
    if (count == 0) return 0;
    dualChange_.clear();
    for (int e = 0; e < count; ++e) {
      const int k = positions_[e];
      const int v = b.basicVar[k];
      dualChange_.push(k, -(workCost[v] + workCost[twin_[v]]));
    }
    s.factor.btranSparse(dualChange_);
    // The entering twins count as basic from here on (their d' is 0, not tested).
    for (int e = 0; e < count; ++e) b.basisPos[twin_[b.basicVar[positions_[e]]]] = positions_[e];
    s.priceRow(dualChange_);
    int violations = 0;
    for (int j : s.row.list) {
      if (b.isBasic(j)) continue;
      if (!s.dualInfeasibleWith(j, b.d[j] - s.row.value[j])) continue;
      ++violations;
      if (j < lp.n) {
        for (int p = lp.aStart[j]; p < lp.aStart[j + 1]; ++p) rowMark_[lp.aIndex[p]] = 1;
      } else {
        rowMark_[j - lp.n] = 1;
      }
    }
    if (violations == 0) break;
    for (int e = 0; e < count; ++e) b.basisPos[twin_[b.basicVar[positions_[e]]]] = -1;
    s.row.clear();
    int kept = 0;
    for (int e = 0; e < count; ++e) {
      const int v = b.basicVar[positions_[e]];
      bool touches = false;
      for (int p = lp.aStart[v]; p < lp.aStart[v + 1] && !touches; ++p)
        touches = rowMark_[lp.aIndex[p]];
      if (!touches) positions_[kept++] = positions_[e];
    }
    std::fill(rowMark_.begin(), rowMark_.end(), 0);
    if (kept == count || attempt + 1 >= kTwinRetries) return 0;
    count = kept;
  }
  for (int j : s.row.list)
    if (!b.isBasic(j)) b.d[j] -= s.row.value[j];
  s.row.clear();
  for (int e = 0; e < count; ++e) {
    const int k = positions_[e];
    const int v = b.basicVar[k];
    const int t = twin_[v];
    const double xv = b.x[v];
    // v leaves at its lower bound 0 (fixed when its upper bound is 0 too); x_B' = D x_B.
    b.replaceBasic(k, t, leavingStatus(lp.lower[v], lp.upper[v], true), 0.0);
    b.x[t] = -xv;
    b.d[t] = 0.0;
    b.d[v] = workCost[v] + workCost[t];
  }
  s.factor.negateColumns(positions_.data(), count);
  s.stats.twinExchanges += count;
  return count;
}

}  // namespace lp::detail
