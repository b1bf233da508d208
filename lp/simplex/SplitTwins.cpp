// lp::detail::SplitTwins: finding the twin pairs and exchanging basic split variables for their
// twins in one step (the method and why: lp/simplex/SplitTwins.h).
#include "lp/simplex/SplitTwins.h"

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace lp::detail {

namespace {
std::uint64_t zeroTestBits(double a) {
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  return bits;
}

// α_j = column j of A' against y, from 0.0 over the column in storage order (PivotRow::price's
// column-wise sum, so the same bits).
inline double columnDot(const int* aStart, const int* aIndex, const double* aValue, int j,
                        const double* y) {
  double a = 0.0;
  const int last = aStart[j + 1];
  for (int p = aStart[j]; p < last; ++p) a += aValue[p] * y[aIndex[p]];
  return a;
}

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
  twin_.assign(n + m, -1);  // (the logicals' −1: findCandidates tests no v < n)
  positions_.assign(m, 0);
  rowMark_.assign(m, 0);
  colMark_.assign(n, 0);
  metList_.assign(n, 0);
  pendingVar_.assign(n + m, 0);
  pendingD_.assign(n + m, 0.0);
  gScratch_.assign(m, 0.0);
  undoD_.assign(m, 0.0);
  checkList_.assign(m, 0);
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
  buildRowOthers();
}

void SplitTwins::buildRowOthers() {
  const ScaledLp& lp = s_.lp;
  const int m = lp.m;
  const int* aStart = lp.aStart.data();
  const int* arStart = lp.arStart.data();
  const int* arIndex = lp.arIndex.data();
  auto singletonTwin = [&](int j) { return twin_[j] >= 0 && aStart[j + 1] - aStart[j] == 1; };
  std::vector<int> start(m + 1, 0);
  rowOtherIndex_.clear();
  rowOtherIndex_.reserve(lp.arIndex.size());
  for (int i = 0; i < m; ++i) {
    int singletons = 0;
    for (int q = arStart[i]; q < arStart[i + 1]; ++q) singletons += singletonTwin(arIndex[q]);
    // Exactly one singleton pair (its two columns): left out; none or several: the whole row.
    const bool skip = singletons == 2;
    for (int q = arStart[i]; q < arStart[i + 1]; ++q)
      if (!(skip && singletonTwin(arIndex[q]))) rowOtherIndex_.push_back(arIndex[q]);
    start[i + 1] = static_cast<int>(rowOtherIndex_.size());
  }
  rowOther_.assign(m, RowRange{});
  rowHasOthers_.assign(m, 0);
  rowsWithOthers_.clear();
  rowsWithOthers_.reserve(m);
  for (int i = 0; i < m; ++i) {
    rowOther_[i] = {rowOtherIndex_.data() + start[i], rowOtherIndex_.data() + start[i + 1]};
    if (start[i + 1] > start[i]) {
      rowHasOthers_[i] = 1;
      rowsWithOthers_.push_back(i);
    }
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
  // A singleton pair left out of its row's list: that row is read whole from now on (O(1)).
  if (lp.aStart[j + 1] - lp.aStart[j] == 1) {
    const int r = lp.aIndex[lp.aStart[j]];
    rowOther_[r] = {lp.arIndex.data() + lp.arStart[r], lp.arIndex.data() + lp.arStart[r + 1]};
    if (!rowHasOthers_[r]) {  // (the pair itself is in the whole row now)
      rowHasOthers_[r] = 1;
      rowsWithOthers_.push_back(r);  // (reserved m at load: no allocation)
    }
  }
}

int SplitTwins::priceAndTestColumnwise(int* pendingCount, bool exchangedRowsOnly, int count,
                                       bool lastAttempt) {
  const SimplexCore& s = s_;
  const ScaledLp& lp = s.lp;
  const BasisState& b = s.basis;
  const int n = lp.n;
  const double* rho = dualChange_.value.data();
  const int* rows = dualChange_.index.data();
  const int rowCount = dualChange_.count;
  const int* arStart = lp.arStart.data();
  const int* arIndex = lp.arIndex.data();
  const int* aStart = lp.aStart.data();
  const int* aIndex = lp.aIndex.data();
  const double* aValue = lp.aValue.data();
  const int* basisPos = b.basisPos.data();
  const double* d = b.d.data();
  char* colMark = colMark_.data();
  char* rowMark = rowMark_.data();
  int* pendingVar = pendingVar_.data();
  double* pendingD = pendingD_.data();
  const VarStatus* status = b.status.data();
  const double* tolD = lp.tolD.data();
  int pending = 0, violations = 0;
  // Whether the exchange already fails whatever the rest of the test finds (header): one
  // candidate, the last attempt, or every candidate's v meeting a marked row (marks only grow,
  // so candidates before `alive` stay dropped).
  const int* candidates = positions_.data();
  const int* basicVar = b.basicVar.data();
  // SimplexCore::pivotSampleShortcuts (Simplex::setPivotSampleShortcuts): false runs the test of
  // a failing exchange to its end, the reference.
  const bool failFast = s.pivotSampleShortcuts;
  int alive = 0;
  bool decided = false;
  auto failsAnyway = [&]() {
    if (!failFast) return false;
    if (count == 1 || lastAttempt) return true;
    for (; alive < count; ++alive) {
      const int v = basicVar[candidates[alive]];
      bool touches = false;
      for (int p = aStart[v]; p < aStart[v + 1] && !touches; ++p) touches = rowMark[aIndex[p]];
      if (!touches) return false;
    }
    return true;
  };
  auto test = [&](int j, double dj) {
    pendingVar[pending] = j;
    pendingD[pending++] = dj;
    // SimplexCore::dualInfeasibleWith through the raw pointers (the mark stores are chars).
    if (!dualInfeasibleAt(status[j], dj, tolD[j])) return;
    ++violations;
    if (j < n) {
      for (int p = aStart[j]; p < aStart[j + 1]; ++p) rowMark[aIndex[p]] = 1;
    } else {
      rowMark[j - n] = 1;
    }
    decided = failsAnyway();
  };
  // One pass over Δy's rows: the row logical (column −e_i, α = −Δy_i) is tested at once, and
  // the non-basic structurals meeting the row are gathered (each once) for the pass below.
  int* met = metList_.data();
  int metCount = 0;
  const int* logicalPos = basisPos + n;
  // Rows of exchanged positions only (a signed-permutation factor): a row's one singleton twin
  // pair is that position's v and t, both basic here, so its list without them
  // (rowOtherIndex_) meets the same non-basic columns.
  auto gatherRow = [&](const int* first, const int* last) {
    for (const int* q = first; q < last; ++q) {
      const int j = *q;
      if (basisPos[j] >= 0 || colMark[j]) continue;
      colMark[j] = 1;
      met[metCount++] = j;
    }
  };
  if (failFast && (count <= 2 || lastAttempt)) {
    // Likely to fail early (the horizon LP's exchanges: one or two candidates, all failing):
    // each structural priced and tested as its first row meets it, so the deciding violation
    // stops the gather too. The same d' and marks as the two passes below (each column's sum
    // over its whole column from the complete Δy, each logical once), only tested in another
    // order, which neither the marks, the count's sign nor the pending d' (distinct j) see.
    const RowRange* rowOther = rowOther_.data();
    for (int t = 0; t < rowCount && !decided; ++t) {
      const int i = rows[t];
      const double ri = rho[i];
      const int* first = exchangedRowsOnly ? rowOther[i].first : arIndex + arStart[i];
      const int* lastInRow = exchangedRowsOnly ? rowOther[i].last : arIndex + arStart[i + 1];
      for (const int* q = first; q < lastInRow; ++q) {
        const int j = *q;
        if (basisPos[j] >= 0 || colMark[j]) continue;
        colMark[j] = 1;
        met[metCount++] = j;
        const double a = columnDot(aStart, aIndex, aValue, j, rho);
        if (a != 0.0) test(j, d[j] - a);
        if (decided) break;
      }
      if (decided) break;
      if (ri != 0.0 && (exchangedRowsOnly || logicalPos[i] < 0)) test(n + i, d[n + i] - -ri);
    }
    for (int t = 0; t < metCount; ++t) colMark[met[t]] = 0;
    if (decided) ++s_.stats.twinTestsCut;
    *pendingCount = pending;
    return violations;
  }
  if (exchangedRowsOnly) {
    // Row i is pivoted at an exchanged position, on its v: the logical of row i, whose column
    // −e_i could only pivot on row i, is non-basic (no logicalPos test).
    const RowRange* rowOther = rowOther_.data();
    for (int t = 0; t < rowCount; ++t) {
      const int i = rows[t];
      const double ri = rho[i];
      gatherRow(rowOther[i].first, rowOther[i].last);
      if (ri != 0.0) test(n + i, d[n + i] - -ri);
      if (decided) break;
    }
  } else {
    for (int t = 0; t < rowCount; ++t) {
      const int i = rows[t];
      const double ri = rho[i];
      gatherRow(arIndex + arStart[i], arIndex + arStart[i + 1]);
      if (ri != 0.0 && logicalPos[i] < 0) test(n + i, d[n + i] - -ri);
      if (decided) break;
    }
  }
  if (decided) {  // the met columns' marks cleared, nothing priced
    for (int t = 0; t < metCount; ++t) colMark[met[t]] = 0;
    ++s_.stats.twinTestsCut;
    *pendingCount = pending;
    return violations;
  }
  // α_j as PivotRow::price's column-wise loop forms it (from 0.0 over the column in storage
  // order); a column whose rows all have Δy = 0 gives ±0 there and is not priced, as here.
  for (int t = 0; t < metCount; ++t) {
    const int j = met[t];
    colMark[j] = 0;
    const double a = columnDot(aStart, aIndex, aValue, j, rho);
    if (a != 0.0) test(j, d[j] - a);
    if (decided) {
      for (int u = t + 1; u < metCount; ++u) colMark[met[u]] = 0;
      ++s_.stats.twinTestsCut;
      break;
    }
  }
  *pendingCount = pending;
  return violations;
}

int SplitTwins::exchangeFoldedRows(int count) {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const int n = lp.n;
  const BasisFactor::FoldedSigns f = s.factor.foldedSigns();
  const int* posRow = f.posRow;
  double* signedInv = f.signedInv;
  char* negated = f.negated;
  int held = f.held;
  const int* positions = positions_.data();
  const double* gList = gScratch_.data();
  const double* tolD = lp.tolD.data();
  const int* aStart = lp.aStart.data();
  const int* aIndex = lp.aIndex.data();
  const double* aValue = lp.aValue.data();
  const int* basisPos = b.basisPos.data();
  const VarStatus* status = b.status.data();
  double* d = b.d.data();
  char* colMark = colMark_.data();
  char* rowMark = rowMark_.data();
  int* met = metList_.data();
  int metCount = 0;
  double* y = dualChange_.value.data();
  int* rows = dualChange_.index.data();
  int listed = 0;
  double* undoD = undoD_.data();
  const RowRange* rowOther = rowOther_.data();
  int violations = 0;
  // priceAndTestColumnwise's test (SimplexCore::dualInfeasibleWith) on the raw pointers.
  auto wrong = [&](int j, double dj) { return dualInfeasibleAt(status[j], dj, tolD[j]); };
  // Per candidate: Δy's entry (btranSignedPermutation's folded branch, σ/δ read before the
  // negation), its row's logical (non-basic: row i is pivoted on the exchanged v) given
  // d' = d − (−ri) at once with the old d logged, and negateColumns' folded merge for the
  // position. The logicals that are not fixed (the chain's are: equality rows) are tested after
  // the loop, from checkList, so that the loop stays small (its registers).
  int* checkList = checkList_.data();
  int checks = 0;
  int unnegated = 0;  // positions whose σ goes back to +1 (held: +1 for the others, −1 for these)
  double* dRow = d + n;                  // d of row i's logical
  const VarStatus* statusRow = status + n;  // its status
  for (int e = 0; e < count; ++e) {
    const int k = positions[e];
    const double g = gList[e];
    const double sk = signedInv[k];
    signedInv[k] = -sk;
    const char wasNegated = negated[k];
    negated[k] = wasNegated ^ 1;
    unnegated += wasNegated;
    if (g == 0.0) continue;
    const int i = posRow[k];
    const double ri = g * sk;
    y[i] = ri;
    rows[listed] = i;
    const double dl = dRow[i];
    undoD[listed++] = dl;
    if (ri == 0.0) continue;
    dRow[i] = dl - -ri;
    if (statusRow[i] != VarStatus::kFixed) checkList[checks++] = i;
  }
  held += count - 2 * unnegated;
  for (int c = 0; c < checks; ++c) {
    const int i = checkList[c];
    if (!wrong(n + i, dRow[i])) continue;
    ++violations;
    rowMark[i] = 1;
  }
  // priceAndTestColumnwise(exchangedRowsOnly)'s gather: the non-basic structurals of each row
  // with Δy_i ≠ 0 other than its singleton pair (v, t), once each. A row listed with Δy_i = 0
  // (an underflow) adds nothing: a column met only there sums to 0.0 and is not priced, as in
  // priceAndTestColumnwise; the order of the gathered columns does not matter (each j's d' is
  // its own sum, the row marks a set). Over the rows whose list is not empty (rowsWithOthers_)
  // when they are fewer than Δy's (the chain: the input's row only), else over Δy's rows.
  auto gather = [&](int i) {
    const RowRange r = rowOther[i];
    for (const int* q = r.first; q < r.last; ++q) {
      const int j = *q;
      if (basisPos[j] >= 0 || colMark[j]) continue;
      colMark[j] = 1;
      met[metCount++] = j;
    }
  };
  const int withOthers = static_cast<int>(rowsWithOthers_.size());
  if (withOthers < listed) {
    for (int u = 0; u < withOthers; ++u) {
      const int i = rowsWithOthers_[u];
      if (y[i] != 0.0) gather(i);
    }
  } else {
    for (int u = 0; u < listed; ++u) gather(rows[u]);
  }
  dualChange_.count = listed;
  // The structurals met, priced and tested as priceAndTestColumnwise does.
  int pending = 0;
  for (int u = 0; u < metCount; ++u) {
    const int j = met[u];
    colMark[j] = 0;
    const double a = columnDot(aStart, aIndex, aValue, j, y);
    if (a == 0.0) continue;
    const double dj = d[j] - a;
    pendingVar_[pending] = j;
    pendingD_[pending++] = dj;
    if (!wrong(j, dj)) continue;
    ++violations;
    for (int p = aStart[j]; p < aStart[j + 1]; ++p) rowMark[aIndex[p]] = 1;
  }
  if (violations == 0) {
    for (int u = 0; u < pending; ++u) d[pendingVar_[u]] = pendingD_[u];
    s.factor.commitFoldedNegation(count, held);
    return 0;
  }
  // Refused: the logicals' d and the negations undone exactly (a negation twice is the identity).
  for (int u = 0; u < listed; ++u) d[n + rows[u]] = undoD[u];
  for (int e = 0; e < count; ++e) {
    const int k = positions[e];
    signedInv[k] = -signedInv[k];
    negated[k] ^= 1;
  }
  return violations;
}

void SplitTwins::prefetchExchange(const int* listed, int listedCount) {
  SimplexCore& s = s_;
  const BasisState& b = s.basis;
  const int* basicVar = b.basicVar.data();
  const int* twin = twin_.data();
  const double* workCost = s.workCost.data();
  const VarStatus* status = b.status.data();
  const int* basisPos = b.basisPos.data();
  const double* d = b.d.data();
  // The rows' lines (exchangeFoldedRows: Δy_i, d of row i's logical, the position's σ) only
  // where that pass can run: a folded signed-permutation factor, whose posRow is current.
  const bool rows = s.factor.isSignedPermutation() && s.factor.foldedNegationApplies();
  const BasisFactor::FoldedSigns f = s.factor.foldedSigns();
  const double* dRow = d + s.lp.n;
  const double* y = dualChange_.value.data();
  for (int q = 0; q < listedCount; ++q) {
    const int k = listed[q];
    const int v = basicVar[k];
    __builtin_prefetch(twin + v);
    __builtin_prefetch(workCost + v);
    __builtin_prefetch(status + v, 1);
    __builtin_prefetch(basisPos + v, 1);
    __builtin_prefetch(d + v, 1);
    if (!rows) continue;
    const int i = f.posRow[k];
    __builtin_prefetch(dRow + i, 1);
    __builtin_prefetch(y + i, 1);
    __builtin_prefetch(f.negated + k, 1);
  }
}

// Out of line (and updateBasis below): inside exchange() the loops shared its registers with
// everything live across the attempts and spilled (issue 20, fifth round: SplitTwins.h).
template <bool kListed>
[[gnu::noinline]] int SplitTwins::findCandidates(const int* listed, int listedCount,
                                                 int* nonzeroGOut) {
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const int m = lp.m;
  const double* workCost = s.workCost.data();
  const double* lower = lp.lower.data();
  const double* tolP = lp.tolP.data();
  const int* twin = twin_.data();
  const int* basicVar = b.basicVar.data();
  int* basisPos = b.basisPos.data();
  const VarStatus* status = b.status.data();
  const double* x = b.x.data();
  int* positions = positions_.data();
  double* gList = gScratch_.data();
  int count = 0;
  int zeroG = 0;
  const int scanned = kListed ? listedCount : m;
  for (int q = 0; q < scanned; ++q) {
    const int k = kListed ? listed[q] : q;
    const int v = basicVar[k];
    if (!(x[v] < -tolP[v])) continue;
    const int t = twin[v];  // −1 for a logical v (twin_ has size N)
    // A basic t has status kBasic (BasisState: every basisPos[j] ≥ 0 is set with kBasic, every
    // non-basic status only where basisPos[j] < 0), and the scan meets each t once (t's twin is
    // v, basic at one position), so the listed scan, right after computePrimal, leaves
    // basisPos[t] untested (−2.5k at 4713: the test's address register had spilled three
    // pointers); the full scan, the reference, keeps the test.
    if (t < 0 || (!kListed && basisPos[t] >= 0) || status[t] != VarStatus::kAtLower) continue;
    // lower_v ≠ 0 || lower_t ≠ 0 || x_t ≠ 0 on the bit patterns: a ≠ 0.0 exactly when a is not
    // ±0 (NaN included), i.e. when its bits without the sign are not all zero (one test).
    if (((zeroTestBits(lower[v]) | zeroTestBits(lower[t]) | zeroTestBits(x[t])) << 1) != 0)
      continue;
    const double costSum = workCost[v] + workCost[t];
    if (costSum < 0.0) continue;
    positions[count] = k;
    gList[count++] = -costSum;
    if (costSum == 0.0) ++zeroG;  // (rare: the count of g ≠ 0 is count − zeroG)
    basisPos[t] = k;  // the entering twins count as basic from here on (d'_t = 0, untested)
  }
  *nonzeroGOut = count - zeroG;
  return count;
}

[[gnu::noinline]] int SplitTwins::updateBasis(int count) {
  BasisState& b = s_.basis;
  const ScaledLp& lp = s_.lp;
  const double* upper = lp.upper.data();
  const double* tolP = lp.tolP.data();
  const int* twin = twin_.data();
  int* basicVar = b.basicVar.data();
  int* basisPos = b.basisPos.data();
  VarStatus* status = b.status.data();
  double* x = b.x.data();
  double* d = b.d.data();
  const int* positions = positions_.data();
  const double* gList = gScratch_.data();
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
    // lower_v = 0 (a candidate): leavingStatus(0, upper_v, true) without reading lower_v.
    status[v] = upper[v] == 0.0 ? VarStatus::kFixed : VarStatus::kAtLower;
    x[v] = 0.0;
    x[t] = -xv;
    d[t] = 0.0;
    d[v] = -gList[e];  // c_v + c_t: g_k = −(c_v + c_t) and the negation are exact
    // computePrimal's test on x_t = −x_v > tolP_v > 0 = lower_t: only the upper bound can fail.
    infeasible += -xv > upper[t] + tolP[t];
  }
  return infeasible;
}

void SplitTwins::solveDualChange(int count) {
  double* g = dualChange_.value.data();
  int* gIndex = dualChange_.index.data();
  for (int e = 0; e < count; ++e) {
    g[positions_[e]] = gScratch_[e];
    gIndex[e] = positions_[e];
  }
  dualChange_.count = count;
  s_.factor.btranSparse(dualChange_);
}

void SplitTwins::solveOneCandidate() {
  SimplexCore& s = s_;
  const double gk = gScratch_[0];
  const int k = positions_[0];
  double* dv = dualChange_.value.data();
  int* di = dualChange_.index.data();
  SparseVector& rho = s.rowEp;
  // g_k = ±2^e, −8 <= e <= 8 (header). The solve done is the one of the smaller values (g_k e_k
  // for |g_k| <= 1, e_k for |g_k| > 1), under the FE flags; the other vector is its copy scaled
  // by the power of two, exact when that solve neither rounded into the subnormal range nor
  // overflowed (flags) and the scaled copy did not overflow (flags).
  std::uint64_t bits;
  std::memcpy(&bits, &gk, sizeof bits);
  const int exponent = static_cast<int>((bits >> 52) & 0x7FF) - 1023;
  const bool scalable = (bits & 0x000FFFFFFFFFFFFFULL) == 0 && exponent >= -8 && exponent <= 8;
  if (!scalable) {
    solveDualChange(1);
    return;
  }
  std::feclearexcept(FE_UNDERFLOW | FE_OVERFLOW);
  if (exponent <= 0) {
    solveDualChange(1);  // the reference solve itself
    if (std::fetestexcept(FE_UNDERFLOW | FE_OVERFLOW)) return;
    const double up = 1.0 / gk;  // ±2^−e, exact
    rho.clear();
    double* rv = rho.value.data();
    int* ri = rho.index.data();
    const int n = dualChange_.count;
    for (int t = 0; t < n; ++t) {
      const int i = di[t];
      rv[i] = up * dv[i];
      ri[t] = i;
    }
    rho.count = n;
    if (std::fetestexcept(FE_OVERFLOW)) {
      rho.clear();
      return;
    }
  } else {
    rho.clear();
    rho.push(k, 1.0);
    s.factor.btranSparse(rho);  // exactly btranUnitRow(k)'s solve
    const double* rv = rho.value.data();
    const int* ri = rho.index.data();
    const int n = rho.count;
    for (int t = 0; t < n; ++t) {
      const int i = ri[t];
      dv[i] = gk * rv[i];
      di[t] = i;
    }
    dualChange_.count = n;
    if (std::fetestexcept(FE_UNDERFLOW | FE_OVERFLOW)) {  // the reference solve of g_k e_k
      dualChange_.clear();
      solveDualChange(1);
      s.stashRowEp(k);  // ρ_k itself is btranUnitRow(k)'s whatever the flags
      return;
    }
  }
  s.stashRowEp(k);
  ++s.stats.twinUnitRowSolves;
}

int SplitTwins::exchange(int* enteredInfeasible, int listedInfeasible) {
  if (enteredInfeasible) *enteredInfeasible = 0;
  if (!hasTwins_) return 0;
  SimplexCore& s = s_;
  BasisState& b = s.basis;
  const ScaledLp& lp = s.lp;
  const int m = lp.m, n = lp.n;
  // Raw pointers throughout: VarStatus and rowMark_ are char-sized, and a char store may alias
  // the vectors' data pointers, which the loops then reloaded after every status store.
  const double* workCost = s.workCost.data();
  const int* aStart = lp.aStart.data();
  const int* aIndex = lp.aIndex.data();
  const int* twin = twin_.data();
  int* basicVar = b.basicVar.data();
  int* basisPos = b.basisPos.data();
  double* d = b.d.data();
  int* positions = positions_.data();
  char* rowMark = rowMark_.data();
  // Candidates (findCandidates): basic v < 0 = its lower bound, twin t non-basic at its lower
  // bound 0, and c_v + c_t ≥ 0 (else d'_v would be dual infeasible). The primal test first:
  // most basics are feasible (x and tolP have size N, so a logical v is read safely before
  // v < n). The first attempt's g_k = −(c_v + c_t) and the entering twins' basisPos are set
  // there too (a retry sets them again for the candidates it keeps).
  double* gList = gScratch_.data();  // g by candidate (positions_ order)
  int nonzeroG = 0;
  if (shortcuts_ && listedInfeasible >= kDenseRowFraction * m)
    prefetchExchange(s.infeasiblePos.data(), listedInfeasible);
  int count = shortcuts_ && listedInfeasible >= 0
                  ? findCandidates<true>(s.infeasiblePos.data(), listedInfeasible, &nonzeroG)
                  : findCandidates<false>(nullptr, 0, &nonzeroG);
  // Δy = B⁻ᵀg, then α_j = Δyᵀ[A −I]_j in the pivot row (priced from Δy), d'_j = d_j − α_j.
  // When some d'_j would be dual infeasible, the candidates whose leaving column shares a row
  // with such a j are dropped and the rest tried again (exact for block-diagonal couplings such
  // as the chain's input row; at most kTwinRetries times, then nothing is exchanged).
  PivotRow& row = s.row;
  int pending = 0;          // d' of the column-wise test (pendingVar_, pendingD_)
  bool columnwise = false;  // this attempt's Δy went through priceAndTestColumnwise
  bool signedPermutation = false;  // and came from btranSignedPermutation
  bool folded = false;             // or from exchangeFoldedRows, which did the test's work
  for (int attempt = 0;; ++attempt) {
    if (count == 0) return 0;
    dualChange_.clear();
    if (attempt > 0) {  // g and basisPos for the candidates kept
      nonzeroG = 0;
      for (int e = 0; e < count; ++e) {
        const int k = positions[e];
        const int v = basicVar[k];
        const int t = twin[v];
        const double gk = -(workCost[v] + workCost[t]);
        gList[e] = gk;
        nonzeroG += gk != 0.0;
        basisPos[t] = k;
      }
    }
    // A signed-permutation factor (the chain) gives Δy entry by entry in O(|S|); its pattern
    // order differs from btranSparse's, which only the order-free column-wise test may see.
    // nonzeroG ≥ kDenseRowFraction·m ≥ kHyperDensity·m: btranSparse would have swept densely
    // (no reach) and listed exactly the non-zero g's rows, so the test below takes the
    // column-wise branch either way.
    static_assert(kDenseRowFraction >= BasisFactor::kHyperDensity);
    const bool signedFactor = shortcuts_ && s.factor.isSignedPermutation();
    signedPermutation = signedFactor && nonzeroG >= kDenseRowFraction * m;
    // One candidate k on a folded factor with Δy_r(k) = g_k σ_k/δ_k ≠ 0 (the chain's single
    // crossings): Δy is one entry (solveOneCandidate's btranSparse gives the same bits), and
    // PivotRow::price's row-wise α_j = +0.0 + Δy_r a_rj over that one row is the column-wise
    // sum of exchangeFoldedRows bit for bit (every other term is a_pj · 0, and an α that is 0 is
    // +0, whose d − α = d is the d exchangeFoldedRows leaves unpriced); the same columns (row
    // r's non-basic ones: its singleton pair is v and t, both basic) and its logical's d'. So the
    // one pass replaces the btran, the row pricing and negateColumns (with its relisting of the
    // folded record, O(m)). Issue 20, seventh round: SplitTwins.h.
    const bool single =
        signedFactor && count == 1 && s.factor.foldedNegationApplies() &&
        gList[0] * s.factor.foldedSigns().signedInv[positions[0]] != 0.0;
    // A folded signed-permutation factor: Δy, the rows' logicals' d' and the negation in one
    // pass over the candidates, then the structurals' test (exchangeFoldedRows; the basis update
    // stays updateBasis's); on a violation it has undone them, and the refusal below proceeds as
    // after the column-wise test.
    folded = (signedPermutation || single) && s.factor.foldedNegationApplies();
    int violations = 0;
    if (folded) {
      violations = exchangeFoldedRows(count);
      ++s.stats.twinFoldedAttempts;
      s.stats.twinFoldedRefusals += violations > 0;
    } else {
      if (signedPermutation) {
        dualChange_.count = s.factor.btranSignedPermutation(
            positions, gList, count, dualChange_.value.data(), dualChange_.index.data());
      } else if (shortcuts_ && s.pivotSampleShortcuts && count == 1) {
        solveOneCandidate();
      } else {
        solveDualChange(count);
      }
      columnwise = shortcuts_ && dualChange_.count >= kDenseRowFraction * m;
      if (columnwise) {
        violations = priceAndTestColumnwise(&pending, signedPermutation, count,
                                            attempt + 1 >= kTwinRetries);
      } else {
        // Sparse Δy: priced row-wise by PivotRow (the same sums as the dual iterations' rows);
        // d'_j is kept in the row's value (the same difference the update below stores).
        s.priceRow(dualChange_);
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
    }
    if (violations == 0) break;
    for (int e = 0; e < count; ++e) basisPos[twin[basicVar[positions[e]]]] = -1;
    row.clear();  // (nothing listed after the column-wise test)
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
  if (folded) {
    // (exchangeFoldedRows stored the d' and negated the positions)
  } else if (columnwise) {
    for (int t = 0; t < pending; ++t) d[pendingVar_[t]] = pendingD_[t];
  } else {
    const double* dNew = row.value.data();
    for (const int j : row.list)
      if (basisPos[j] < 0) d[j] = dNew[j];
    row.clear();
  }
  s.dropRowEpStash();  // the basis changes: rowEp's ρ_k is not the new basis's
  const int infeasible = updateBasis(count);
  if (enteredInfeasible) *enteredInfeasible = infeasible;
  if (!folded) s.factor.negateColumns(positions, count);
  s.stats.twinExchanges += count;
  return count;
}

}  // namespace lp::detail
