// Split-variable twins: columns j and k with a_k = −a_j, as in e = e⁺ − e⁻ for a cost w|e|.
//
// Why: when the sign of many errors changes in one sample (the chain's n/2 states crossing
// their reference at once), each basic e⁺_i goes negative and the plain dual simplex swaps it for
// e⁻_i with one full iteration each (row pricing, ratio test, two ftrans, an LU update), i.e.
// hundreds of pivots for what is a change of sign. This is the breakpoint of a piecewise-linear
// cost w|e| being crossed (Fourer, "A simplex algorithm for piecewise-linear programming I",
// Math. Programming 33, 1985); here it is done for all such rows at once:
//
//   B' = B·D (D diagonal, −1 at the exchanged positions S)  ⇒  B'⁻¹ = D·B⁻¹,  x_B' = D·x_B,
//   y' = y + B⁻ᵀg with g_k = −(c_v + c_t) for k ∈ S,         d' = d − [A −I]ᵀ(y' − y),
//   d'_v = c_v + c_t for the leaving v (at its lower bound 0), d'_t = 0.
//
// One sparse btran and one sparse row pricing for all of S, a sign record in the factor (no LU
// update, no fill), unchanged dual steepest-edge weights (ρ' = ±ρ). The exchange is taken only
// when d' stays dual feasible, so the dual simplex that follows keeps its invariant; otherwise it
// is skipped and the dual simplex pivots as before.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>

#include "lp/simplex/SimplexImpl.h"

namespace lp {

namespace {
std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  return h;
}
}  // namespace

void Simplex::Impl::findSplitTwins() {
  twin.assign(n, -1);
  twinPositions.assign(m, 0);
  twinRowMark.assign(m, 0);
  twinDualChange.setup(m);
  hasTwins = false;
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
      if (twin[j] >= 0) continue;
      for (std::size_t b = a + 1; b < end; ++b) {
        const int k = order[b];
        if (twin[k] < 0 && negatives(j, k)) {
          twin[j] = k;
          twin[k] = j;
          hasTwins = true;
          break;
        }
      }
    }
    g = end;
  }
}

void Simplex::Impl::breakTwinIfChanged(int j, int p) {
  const int k = twin[j];
  if (k < 0) return;
  const int q = aStart[k] + (p - aStart[j]);
  if (aValue[q] == -aValue[p]) return;
  twin[j] = -1;
  twin[k] = -1;
}

int Simplex::Impl::exchangeSplitTwins() {
  if (!hasTwins) return 0;
  // Candidates: basic v < 0 = its lower bound, twin t non-basic at its lower bound 0, and
  // c_v + c_t ≥ 0 (else d'_v would be dual infeasible).
  int count = 0;
  for (int k = 0; k < m; ++k) {
    const int v = basicVar[k];
    if (v >= n) continue;
    const int t = twin[v];
    if (t < 0 || basisPos[t] >= 0 || status[t] != VarStatus::kAtLower) continue;
    if (lower[v] != 0.0 || lower[t] != 0.0 || x[t] != 0.0) continue;
    if (!(x[v] < -tolP[v])) continue;
    if (workCost[v] + workCost[t] < 0.0) continue;
    twinPositions[count++] = k;
  }
  // Δy = B⁻ᵀg, then α_j = Δyᵀ[A −I]_j in `row` (computeRow prices Δy), d'_j = d_j − α_j.
  // When some d'_j would be dual infeasible, the candidates whose leaving column shares a row
  // with such a j are dropped and the rest tried again (exact for block-diagonal couplings such
  // as the chain's input row; at most kTwinRetries times, then nothing is exchanged).
  for (int attempt = 0;; ++attempt) {
    if (count == 0) return 0;
    twinDualChange.clear();
    for (int s = 0; s < count; ++s) {
      const int k = twinPositions[s];
      const int v = basicVar[k];
      twinDualChange.push(k, -(workCost[v] + workCost[twin[v]]));
    }
    factor.btranSparse(twinDualChange);
    // The entering twins count as basic from here on (their d' is 0, not tested).
    for (int s = 0; s < count; ++s) basisPos[twin[basicVar[twinPositions[s]]]] = twinPositions[s];
    computeRow(twinDualChange);
    int violations = 0;
    for (int j : rowList) {
      if (basisPos[j] >= 0) continue;
      if (!dualInfeasibleWith(j, d[j] - row[j])) continue;
      ++violations;
      if (j < n) {
        for (int p = aStart[j]; p < aStart[j + 1]; ++p) twinRowMark[aIndex[p]] = 1;
      } else {
        twinRowMark[j - n] = 1;
      }
    }
    if (violations == 0) break;
    for (int s = 0; s < count; ++s) basisPos[twin[basicVar[twinPositions[s]]]] = -1;
    clearRow();
    int kept = 0;
    for (int s = 0; s < count; ++s) {
      const int v = basicVar[twinPositions[s]];
      bool touches = false;
      for (int p = aStart[v]; p < aStart[v + 1] && !touches; ++p) touches = twinRowMark[aIndex[p]];
      if (!touches) twinPositions[kept++] = twinPositions[s];
    }
    std::fill(twinRowMark.begin(), twinRowMark.end(), 0);
    if (kept == count || attempt + 1 >= kTwinRetries) return 0;
    count = kept;
  }
  for (int j : rowList)
    if (basisPos[j] < 0) d[j] -= row[j];
  clearRow();
  for (int s = 0; s < count; ++s) {
    const int k = twinPositions[s];
    const int v = basicVar[k];
    const int t = twin[v];
    basicVar[k] = t;
    basisPos[v] = -1;
    status[t] = VarStatus::kBasic;
    x[t] = -x[v];
    d[t] = 0.0;
    status[v] = upper[v] == 0.0 ? VarStatus::kFixed : VarStatus::kAtLower;
    x[v] = 0.0;
    d[v] = workCost[v] + workCost[t];
  }
  factor.negateColumns(twinPositions.data(), count);
  stats.twinExchanges += count;
  return count;
}

}  // namespace lp
