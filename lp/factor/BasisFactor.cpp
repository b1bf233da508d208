// lp::detail::BasisFactor: the solves (ftran, btran, their hypersparse variants with the
// depth-first reach), the product-form updates and the sign records (lp/factor/BasisFactor.h);
// set-up and the Markowitz factorisation are in BasisFactorize.cpp.
#include "lp/factor/BasisFactor.h"

#include "lp/factor/FactorLoops.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lp::detail {

// The solves read the factor through local raw pointers: the pattern marks are chars, and a
// char store may alias any object, so loops over the member vectors reloaded every vector's data
// pointer after each mark store (issue 20; the same operations in the same order, so the same
// bits).

void BasisFactor::applyEtasDense(double* v, int firstRecord) {
  const int numEta = static_cast<int>(etaPivotPos_.size());
  if (rowBlocks_ && rowBatches_ > 0 && !rowBlocksCurrent()) updateRowBlocks();
  const int* etaPos = etaPivotPos_.data();
  const int* etaStart = etaStart_.data();
  const int* etaIdx = etaIndex_.data();
  const double* etaVal = etaValue_.data();
  const double* etaPiv = etaPivotValue_.data();
  for (int e = firstRecord; e < numEta; ++e) {
    const int r = etaPos[e];
    if (r < 0) {
      if (r == kSignBatch) applySignRecord(e, v);
      else if (rowBlocks_) applyRowBatchDense(e, v);
      else applyRowBatchFtran(e, v, nullptr, nullptr);
      continue;
    }
    double x = v[r];
    if (x == 0.0) continue;
    x /= etaPiv[e];
    v[r] = x;
    // Four SSE2 pairs a round (subtractScaledPairs<4>; issue 20: the eta sweep is ~25-30 % of
    // the horizon LP's zero-pivot sample at mass-offset, 57-290 entries an eta; an eta's
    // positions are distinct). The same product and the same subtraction of each entry in the
    // same order, so the same bits.
    subtractScaledPairs<4>(v, etaIdx, etaVal, etaStart[e], etaStart[e + 1], x);
  }
}

void BasisFactor::applyLDense(double* v) const {
  const int* pivRow = pivotRow_.data();
  const int* lStart = lStart_.data();
  const int* lRow = lRow_.data();
  const double* lVal = lVal_.data();
  for (const int k : lSteps_) {
    const double x = v[pivRow[k]];
    if (x == 0.0) continue;
    const int last = lStart[k + 1];
    for (int t = lStart[k]; t < last; ++t) v[lRow[t]] -= lVal[t] * x;
  }
}

void BasisFactor::ftran(double* v) {
  // Dense variant (the per-sample x_B solve): no pattern bookkeeping; its own work array, which
  // every step overwrites, then one block copy.
  applyLDense(v);
  if (ft_.active) {
    double* w = work_.data();
    const int count = forrestTomlinSolveU(v, w, scratchIndex_.data());
    for (int t = 0; t < count; ++t) {
      const int pos = scratchIndex_[t];
      v[pos] = w[pos];
      w[pos] = 0.0;
    }
  } else {
    double* w = denseWork_.data();
    const int* pivRow = pivotRow_.data();
    const int* pivPos = pivotPos_.data();
    const double* inv = invDiag_.data();
    const int* ucStart = ucStart_.data();
    const int* ucRow = ucRow_.data();
    const double* ucVal = ucVal_.data();
    if (ucRow_.empty() && positionArrays_) {
      // U diagonal with the per-position arrays (built at the factorisation, header): by
      // position (rank_ = m_), one gather v[posRow_[pos]] where the step order read v, wrote w
      // and read the reciprocal through pivot maps; each entry's operations are the same.
      const double* signedInv = posScale_.data();
      const int* posRow = posRow_.data();
      if (signFolded_) {
        // The one record is the sign batch, folded into posScale_ (header): it is not
        // applied after the sweep.
        const char* negated = posNegated_.data();
        for (int pos = 0; pos < m_; ++pos) {
          double x = v[posRow[pos]];
          if (x != 0.0) x *= signedInv[pos];
          else if (negated[pos]) x = -x;
          w[pos] = x;
        }
        std::copy(w, w + m_, v);
        return;
      }
      // No folded record: σ = +1 everywhere, posScale_[pos] = 1/δ of pos's step (the step
      // order's x *= inv[k]); the records, if any, follow as below.
      for (int pos = 0; pos < m_; ++pos) {
        double x = v[posRow[pos]];
        if (x != 0.0) x *= signedInv[pos];
        w[pos] = x;
      }
    } else if (ucRow_.empty()) {
      // U diagonal (the chain's bases): no step changes another's row, so the same products
      // without the empty column loops (which were half of this sweep). Without the position
      // arrays only (setFoldSignRecords(false), the reference).
      for (int k = 0; k < rank_; ++k) {
        double x = v[pivRow[k]];
        if (x != 0.0) x *= inv[k];
        w[pivPos[k]] = x;
      }
    } else {
      // Long U columns (≥ 4 entries on average, O(1) to tell: chain-long H = 20's hold ~15, 88 %
      // of this solve) take four entries a round; short ones (mass-offset's 1.35) the plain
      // loop, which the unrolled one costs 21 % more instructions there. Either way each entry's
      // product and subtraction are the same, in the same order: the same bits. (SSE2 pairs
      // here, subtractScaledPairs<2>, cut instructions but not time: BasisFactor.h.)
      auto solveU = [&](auto unrolled) {
        for (int k = rank_ - 1; k >= 0; --k) {
          double x = v[pivRow[k]];
          if (x != 0.0) {
            x *= inv[k];
            if constexpr (decltype(unrolled)::value) {
              subtractScaledFourARound(v, ucRow, ucVal, ucStart[k], ucStart[k + 1], x);
            } else {
              for (int t = ucStart[k], last = ucStart[k + 1]; t < last; ++t)
                v[ucRow[t]] -= ucVal[t] * x;
            }
          }
          w[pivPos[k]] = x;
        }
      };
      if (rank_ > 0 && ucStart[rank_] - ucStart[0] >= 4 * rank_) solveU(std::true_type{});
      else solveU(std::false_type{});
    }
    std::copy(w, w + m_, v);
  }
  applyEtasDense(v);
}

void BasisFactor::btran(double* v) { btranSparse(v, scratchIndex_.data()); }

void BasisFactor::ftranValues(SparseVector& v) {
  // ftranSparse's switch to its hypersparse path, and full rank (the dense U sweep writes every
  // position of its work array only then).
  if (rank_ == m_ && !(v.count >= 0 && v.count < kHyperDensity * m_)) {
    ftran(v.value.data());
    v.count = SparseVector::kUnknownPattern;
    return;
  }
  ftranSparse(v);
}

// The reach before issue 20's register version (reach() below): every step through the stack
// arrays. Kept as the reference the tests compare reach() with (setReachReference).
int BasisFactor::reachReference(const int* starts, int numStarts, const int* startStep,
                                bool forFtran) {
  const int* edgeStart = forFtran ? ucStart_.data() : urStart_.data();
  const int* edgeTarget = forFtran ? ucRow_.data() : urPos_.data();
  const int* targetStep = forFtran ? rowStep_.data() : posStep_.data();
  char* stepMark = stepMark_.data();
  int* stack = dfsStack_.data();
  int* edge = dfsEdge_.data();
  int* topo = topo_.data();
  int numTopo = 0;
  for (int s = 0; s < numStarts; ++s) {
    const int root = startStep[starts[s]];
    if (root < 0 || stepMark[root]) continue;
    int sp = 0;
    stack[sp] = root;
    edge[sp] = edgeStart[root];
    stepMark[root] = 1;
    ++sp;
    while (sp > 0) {
      const int k = stack[sp - 1];
      const int e = edge[sp - 1];
      if (e < edgeStart[k + 1]) {
        edge[sp - 1] = e + 1;
        const int j = targetStep[edgeTarget[e]];
        if (j >= 0 && !stepMark[j]) {
          stepMark[j] = 1;
          stack[sp] = j;
          edge[sp] = edgeStart[j];
          ++sp;
        }
      } else {
        topo[numTopo++] = k;
        --sp;
      }
    }
  }
  return numTopo;
}

int BasisFactor::reach(const int* starts, int numStarts, const int* startStep, bool forFtran) {
  const int* edgeStart = forFtran ? ucStart_.data() : urStart_.data();
  const int* edgeTarget = forFtran ? ucRow_.data() : urPos_.data();
  const int* targetStep = forFtran ? rowStep_.data() : posStep_.data();
  if (reachReference_) return reachReference(starts, numStarts, startStep, forFtran);
  char* stepMark = stepMark_.data();
  int* stack = dfsStack_.data();
  int* edge = dfsEdge_.data();
  int* topo = topo_.data();
  int numTopo = 0;
  // The step on top of the stack lives in registers (k, its next edge e, its last edge) and is
  // spilled only when a child is pushed; a finished step restores its parent from the stack.
  // The same edges in the same order as a stack-only loop, so the same postorder (the solves'
  // sweep order, hence their bits, depend on it): issue 20, the dual pivots' reach was ~1.9 k
  // instructions per ftranColumn at mass-offset H = 50 (BasisFactor.h has the measurement).
  for (int s = 0; s < numStarts; ++s) {
    const int root = startStep[starts[s]];
    if (root < 0 || stepMark[root]) continue;
    stepMark[root] = 1;
    int sp = 0;
    int k = root, e = edgeStart[root], last = edgeStart[root + 1];
    for (;;) {
      int child = -1;
      while (e < last) {
        const int j = targetStep[edgeTarget[e++]];
        if (j >= 0 && !stepMark[j]) {
          child = j;
          break;
        }
      }
      if (child >= 0) {
        stack[sp] = k;
        edge[sp] = e;
        ++sp;
        stepMark[child] = 1;
        k = child;
        e = edgeStart[child];
        last = edgeStart[child + 1];
        continue;
      }
      topo[numTopo++] = k;
      if (sp == 0) break;
      --sp;
      k = stack[sp];
      e = edge[sp];
      last = edgeStart[k + 1];
    }
  }
  return numTopo;
}

int BasisFactor::btranReach(const int* starts, int numStarts, const int** topo) {
  if (reachCache_ && reachCacheEpoch_ == reachEpoch_ && numStarts == reachCacheStartCount_) {
    const int* cached = reachCacheStarts_.data();
    int t = 0;
    while (t < numStarts && starts[t] == cached[t]) ++t;
    if (t == numStarts) {
      ++reachCacheHits_;
      *topo = reachCacheTopo_.data();
      return reachCacheTopoCount_;
    }
  }
  const int numTopo = reach(starts, numStarts, posStep_.data(), false);
  *topo = topo_.data();
  if (reachCache_) {
    std::copy(starts, starts + numStarts, reachCacheStarts_.begin());
    std::copy(topo_.begin(), topo_.begin() + numTopo, reachCacheTopo_.begin());
    reachCacheStartCount_ = numStarts;
    reachCacheTopoCount_ = numTopo;
    reachCacheEpoch_ = reachEpoch_;
  }
  return numTopo;
}

int BasisFactor::ftranSparse(double* v, int* index, int inCount) {
  if (signStale_) materializeSignRecord();
  const bool hyper = inCount >= 0 && inCount < kHyperDensity * m_;
  char* mark = mark_.data();
  int patternCount = 0;
  if (hyper) {
    // L with the pattern tracked (rows).
    const int* pivRow = pivotRow_.data();
    const int* lStart = lStart_.data();
    const int* lRow = lRow_.data();
    const double* lVal = lVal_.data();
    patternCount = inCount;
    for (int t = 0; t < patternCount; ++t) mark[index[t]] = 1;
    for (const int k : lSteps_) {
      const double x = v[pivRow[k]];
      if (x == 0.0) continue;
      const int last = lStart[k + 1];
      for (int t = lStart[k]; t < last; ++t) {
        const int i = lRow[t];
        if (!mark[i]) {
          mark[i] = 1;
          index[patternCount++] = i;
        }
        v[i] -= lVal[t] * x;
      }
    }
    for (int t = 0; t < patternCount; ++t) mark[index[t]] = 0;
  } else {
    applyLDense(v);
  }
  // Back substitution with U by columns. Each row is read once (at its step) and cleared, so v
  // is all zero afterwards and only the non-zero results are moved back into it.
  double* w = work_.data();
  int count = 0;
  if (ft_.active) {
    count = forrestTomlinSolveU(v, w, index);
  } else {
    const int* pivRow = pivotRow_.data();
    const int* pivPos = pivotPos_.data();
    const double* inv = invDiag_.data();
    const int* ucStart = ucStart_.data();
    const int* ucRow = ucRow_.data();
    const double* ucVal = ucVal_.data();
    auto backStep = [&](int k) {
      const int pr = pivRow[k];
      double x = v[pr];
      if (x == 0.0) return;
      v[pr] = 0.0;
      x *= inv[k];
      const int last = ucStart[k + 1];
      for (int t = ucStart[k]; t < last; ++t) v[ucRow[t]] -= ucVal[t] * x;
      const int pos = pivPos[k];
      w[pos] = x;
      index[count++] = pos;
    };
    if (hyper) {
      const int numTopo = reach(index, patternCount, rowStep_.data(), true);
      const int* topo = topo_.data();
      char* stepMark = stepMark_.data();
      for (int t = numTopo - 1; t >= 0; --t) {
        stepMark[topo[t]] = 0;
        backStep(topo[t]);
      }
    } else {
      for (int k = rank_ - 1; k >= 0; --k) backStep(k);
    }
  }
  for (int t = 0; t < count; ++t) {
    const int pos = index[t];
    v[pos] = w[pos];
    w[pos] = 0.0;
    mark[pos] = 1;
  }
  const int numEta = static_cast<int>(etaPivotPos_.size());
  const int* etaPos = etaPivotPos_.data();
  const int* etaStart = etaStart_.data();
  const int* etaIdx = etaIndex_.data();
  const double* etaVal = etaValue_.data();
  const double* etaPiv = etaPivotValue_.data();
  for (int e = 0; e < numEta; ++e) {
    const int r = etaPos[e];
    if (r < 0) {
      if (r == kSignBatch) {
        applySignRecord(e, v);
      } else {
        // Through a copy: count's address taken here kept it in memory for the whole solve
        // (a load and a store per listed entry; issue 20).
        int listed = count;
        applyRowBatchFtran(e, v, index, &listed);
        count = listed;
      }
      continue;
    }
    double x = v[r];
    if (x == 0.0) continue;
    x /= etaPiv[e];
    v[r] = x;
    const int last = etaStart[e + 1];
    for (int t = etaStart[e]; t < last; ++t) {
      const int i = etaIdx[t];
      if (!mark[i]) {
        mark[i] = 1;
        index[count++] = i;
      }
      v[i] -= etaVal[t] * x;
    }
  }
  for (int t = 0; t < count; ++t) mark[index[t]] = 0;
  return count;
}

int BasisFactor::btranSparse(double* v, int* index, int inCount) {
  if (signStale_) materializeSignRecord();
  const bool hyper = inCount >= 0 && inCount < kHyperDensity * m_;
  char* mark = mark_.data();
  int patternCount = inCount;
  if (hyper)
    for (int t = 0; t < patternCount; ++t) mark[index[t]] = 1;
  {
    const int* etaPos = etaPivotPos_.data();
    const int* etaStart = etaStart_.data();
    const int* etaIdx = etaIndex_.data();
    const double* etaVal = etaValue_.data();
    const double* etaPiv = etaPivotValue_.data();
    for (int e = static_cast<int>(etaPivotPos_.size()) - 1; e >= 0; --e) {
      const int r = etaPos[e];
      if (r < 0) {
        if (r == kSignBatch) {
          applySignRecord(e, v);
        } else {
          int listed = patternCount;  // a copy, as in ftranSparse (address taken)
          applyRowBatchBtran(e, v, hyper ? index : nullptr, &listed);
          patternCount = listed;
        }
        continue;
      }
      double s = subtractDotFourARound(v[r], v, etaIdx, etaVal, etaStart[e], etaStart[e + 1]);
      s /= etaPiv[e];
      v[r] = s;
      if (hyper && s != 0.0 && !mark[r]) {
        mark[r] = 1;
        index[patternCount++] = r;
      }
    }
  }
  if (hyper)
    for (int t = 0; t < patternCount; ++t) mark[index[t]] = 0;
  // Forward substitution with Uᵀ by rows of U; positions are cleared as they are read.
  double* w = work_.data();
  int count = 0;
  const int* pivRow = pivotRow_.data();
  if (ft_.active) {
    count = forrestTomlinSolveUTranspose(v, w, index);
  } else {
    const int* pivPos = pivotPos_.data();
    const double* inv = invDiag_.data();
    const int* urStart = urStart_.data();
    const int* urPos = urPos_.data();
    const double* urVal = urVal_.data();
    auto forwardStep = [&](int k) {
      const int pos = pivPos[k];
      double x = v[pos];
      if (x == 0.0) return;
      v[pos] = 0.0;
      x *= inv[k];
      const int last = urStart[k + 1];
      for (int t = urStart[k]; t < last; ++t) v[urPos[t]] -= urVal[t] * x;
      const int pr = pivRow[k];
      w[pr] = x;
      index[count++] = pr;
    };
    if (hyper && patternCount < kHyperDensity * m_) {
      const int* topo = nullptr;
      const int numTopo = btranReach(index, patternCount, &topo);
      char* stepMark = stepMark_.data();
      for (int t = numTopo - 1; t >= 0; --t) {
        stepMark[topo[t]] = 0;
        forwardStep(topo[t]);
      }
    } else {
      for (int k = 0; k < rank_; ++k) forwardStep(k);
    }
  }
  for (int t = 0; t < count; ++t) {
    const int pr = index[t];
    v[pr] = w[pr];
    w[pr] = 0.0;
    mark[pr] = 1;
  }
  if (ft_.active) {
    int listed = count;  // a copy (address taken)
    applyRowEtasTranspose(v, index, &listed);
    count = listed;
  }
  {
    const int* lStart = lStart_.data();
    const int* lRow = lRow_.data();
    const double* lVal = lVal_.data();
    for (auto it = lSteps_.rbegin(); it != lSteps_.rend(); ++it) {
      const int k = *it;
      const int pr = pivRow[k];
      double s = v[pr];
      const int last = lStart[k + 1];
      for (int t = lStart[k]; t < last; ++t) s -= lVal[t] * v[lRow[t]];
      if (s != 0.0 && !mark[pr]) {
        mark[pr] = 1;
        index[count++] = pr;
      }
      v[pr] = s;
    }
  }
  for (int t = 0; t < count; ++t) mark[index[t]] = 0;
  return count;
}

int BasisFactor::btranSignedPermutation(const int* positions, const double* g, int count,
                                        double* y, int* index) const {
  const int* posStep = posStep_.data();
  const int* pivRow = pivotRow_.data();
  int listed = 0;
  if (signFolded_) {  // σ/δ held per position: (σ g)(1/δ) = g (σ/δ) exactly
    const double* signedInv = posScale_.data();
    const int* posRow = posRow_.data();
    for (int t = 0; t < count; ++t) {
      const double x = g[t];
      if (x == 0.0) continue;
      const int pos = positions[t];
      const int row = posRow[pos];
      y[row] = x * signedInv[pos];
      index[listed++] = row;
    }
    return listed;
  }
  const double* inv = invDiag_.data();
  // σ_pos = −1 exactly where the open sign record lists pos (signSlot_); without a record, +1.
  const int* slot = openSignBatch_ == 0 ? signSlot_.data() : nullptr;
  for (int t = 0; t < count; ++t) {
    const int pos = positions[t];
    double x = g[t];
    if (slot && slot[pos] >= 0) x = -x;
    if (x == 0.0) continue;  // btranSparse neither lists nor writes it (it stays at index pos)
    const int k = posStep[pos];
    const int row = pivRow[k];
    y[row] = x * inv[k];
    index[listed++] = row;
  }
  return listed;
}

void BasisFactor::update(const double* alpha, int pivotPos) { update(alpha, nullptr, m_, pivotPos); }

void BasisFactor::update(const double* alpha, const int* index, int count, int pivotPos) {
  if (signStale_) materializeSignRecord();  // before the eta's entries follow the record's
  // index == nullptr: the dense form, positions 0..m−1 in order.
  // The kept entries are gathered in scratch arrays (the dense ftran's and the solves' index
  // scratch, free here) and appended with one range insert each (memcpy), where two push_backs
  // an entry cost ~25 instructions (issue 20: 1.8 k a dual pivot at mass-offset H = 50) and a
  // resize of etaValue_ value-initialised it element by element (2.5 k at H = 200). The same
  // entries in the same order.
  int* keptIndex = scratchIndex_.data();
  double* keptValue = denseWork_.data();
  int kept = 0;
  for (int t = 0; t < count; ++t) {
    const int i = index ? index[t] : t;
    if (i == pivotPos) continue;
    const double a = alpha[i];
    if (std::fabs(a) > 1e-14) {
      keptIndex[kept] = i;
      keptValue[kept] = a;
      ++kept;
    }
  }
  etaIndex_.insert(etaIndex_.end(), keptIndex, keptIndex + kept);
  etaValue_.insert(etaValue_.end(), keptValue, keptValue + kept);
  etaStart_.push_back(static_cast<int>(etaIndex_.size()));
  closeSignBatch();
  etaPivotPos_.push_back(pivotPos);
  etaPivotValue_.push_back(alpha[pivotPos]);
  closeRowBatch();
}

int* BasisFactor::rowBatchSlotOf(int pos, int logicalPos) {
  // Open addressing, linear probing; the table holds only the open batch's entries (at most half
  // full, rowBatchTableFull() otherwise), so a probe ends at the entry or at an empty slot.
  const std::size_t mask = rowBatchTable_.size() - 1;
  std::size_t h = (static_cast<std::size_t>(pos) * 0x9E3779B1u ^
                   static_cast<std::size_t>(logicalPos) * 0x85EBCA77u) & mask;
  const int aux = static_cast<int>(etaPivotValue_[openRowBatch_]) - etaStart_[openRowBatch_];
  for (;;) {
    const int t = rowBatchTable_[h];
    if (t < 0 || (etaIndex_[t] == logicalPos && rowBatchPos_[aux + t] == pos))
      return &rowBatchTable_[h];
    h = (h + 1) & mask;
  }
}

void BasisFactor::closeRowBatch() {
  for (const std::size_t h : rowBatchUsed_) rowBatchTable_[h] = -1;
  rowBatchUsed_.clear();
  openRowBatch_ = -1;
}

// addLogicalRowChange (BasisFactor.h) when its guess at the cursor misses: the hash lookup, or a
// new entry, or a new batch. Measured (callgrind, 1 s closed loops): through the hash alone a call
// cost ~75 instructions on arm-offset (~200 calls a sample: K's entries in the input rows) and
// ~94 on arm-wall, most of it the call, the hash and the slot probe. With the cursor, ~150 of
// arm-offset's ~200 calls a sample hit inline; the misses are mostly the appends of a batch
// opened after a pivot or refactorisation (~24 a sample) and the call after each of them.
// addLogicalRowChange's instructions per sample: arm-offset 15.0 k -> 5.1 k (lookup) + the
// inline check.
void BasisFactor::addLogicalRowChangeLookup(int pos, int logicalPos, double delta) {
  if (delta == 0.0) return;
  if (signStale_) materializeSignRecord();  // before a row batch's entries follow the record's
  if (openRowBatch_ >= 0) {  // merge into the open batch: (pos, logicalPos) looked up by hash
    const bool indexed = 2 * rowBatchUsed_.size() < rowBatchTable_.size();
    int* slot = indexed ? rowBatchSlotOf(pos, logicalPos) : nullptr;
    if (slot && *slot >= 0) {
      etaValue_[*slot] += delta;
      rowBatchCursor_ = *slot + 1;
      return;
    }
    if (!indexed) {  // more entries than the table indexes: a scan (never in the tracking LPs)
      const int first = etaStart_[openRowBatch_], last = etaStart_[openRowBatch_ + 1];
      const int aux = static_cast<int>(etaPivotValue_[openRowBatch_]) - first;
      for (int t = first; t < last; ++t) {
        if (etaIndex_[t] == logicalPos && rowBatchPos_[aux + t] == pos) {
          etaValue_[t] += delta;
          rowBatchCursor_ = t + 1;
          return;
        }
      }
    }
    if (slot) {
      *slot = static_cast<int>(etaIndex_.size());
      rowBatchUsed_.push_back(static_cast<std::size_t>(slot - rowBatchTable_.data()));
    }
    etaIndex_.push_back(logicalPos);
    etaValue_.push_back(delta);
    rowBatchPos_.push_back(pos);
    ++etaStart_[openRowBatch_ + 1];
    rowBatchCursor_ = static_cast<int>(etaIndex_.size());
    return;
  }
  closeSignBatch();
  etaPivotValue_.push_back(static_cast<double>(rowBatchPos_.size()));
  etaPivotPos_.push_back(kRowBatch);
  etaStart_.push_back(static_cast<int>(etaIndex_.size()));  // empty; the entry is added below
  openRowBatch_ = static_cast<int>(etaPivotPos_.size()) - 1;
  rowBatchCursor_ = static_cast<int>(etaIndex_.size());
  rowBatchPosOffset_ = static_cast<int>(rowBatchPos_.size()) - static_cast<int>(etaIndex_.size());
  ++rowBatches_;
  addLogicalRowChangeLookup(pos, logicalPos, delta);
}

void BasisFactor::applyRowBatchFtran(int e, double* v, int* index, int* count) {
  const int first = etaStart_[e];
  const int aux = static_cast<int>(etaPivotValue_[e]) - first;
  for (int t = first; t < etaStart_[e + 1]; ++t) {
    const double x = v[rowBatchPos_[aux + t]];
    if (x == 0.0) continue;
    const int q = etaIndex_[t];
    if (index && !mark_[q]) {
      mark_[q] = 1;
      index[(*count)++] = q;
    }
    v[q] += etaValue_[t] * x;
  }
}

bool BasisFactor::rowBlocksCurrent() const {
  const int numEta = static_cast<int>(etaPivotPos_.size());
  if (blocksBuiltRecords_ == numEta) return true;
  // Only the last record can still grow, and only while it is the open row batch.
  return blocksBuiltRecords_ == numEta - 1 && openRowBatch_ == numEta - 1 &&
         blocksBuiltEnd_ == etaStart_[numEta];
}

void BasisFactor::clearRowBlocks() { blocksBuiltRecords_ = blocksBuiltEnd_ = 0; }

void BasisFactor::updateRowBlocks() {
  const int numEta = static_cast<int>(etaPivotPos_.size());
  if (blocksBuiltRecords_ > numEta) clearRowBlocks();  // cannot happen (every reset clears); be safe
  if (rowBlockLen_.size() < etaIndex_.size()) rowBlockLen_.resize(etaIndex_.size());
  if (static_cast<int>(rowBatchBlocks_.size()) < numEta) rowBatchBlocks_.resize(numEta);
  const int* q = etaIndex_.data();
  const int* posOf = rowBatchPos_.data();
  int* len = rowBlockLen_.data();
  for (int e = blocksBuiltRecords_; e < numEta; ++e) {
    if (etaPivotPos_[e] != kRowBatch) continue;
    // The whole batch, backwards: entry t continues entry t + 1's block when t + 1 has its pos
    // and the next logical position (O(1) an entry; a batch is rebuilt only when it grew).
    const int first = etaStart_[e], last = etaStart_[e + 1];
    const int aux = static_cast<int>(etaPivotValue_[e]) - first;  // pos of t: posOf[aux + t]
    // A prefix of kRowBlockProbe entries decides first: short blocks there (arm-wall's batches
    // open with the wall rows' single entries) take the entry loop without building the rest
    // (the build cost ~15 instructions an entry, on ~1/3 of arm-wall's zero-pivot samples). Which
    // loop runs does not change a bit of the result, only its cost.
    const int probeEnd = std::min(last, first + kRowBlockProbe);
    int probeBlocks = 0;
    for (int t = first; t < probeEnd; ++t)
      probeBlocks += t == first || !(posOf[aux + t] == posOf[aux + t - 1] && q[t] == q[t - 1] + 1);
    if (kMinRowBlockLength * probeBlocks > probeEnd - first) {
      rowBatchBlocks_[e] = last - first;  // as if every entry were a block of its own
      continue;
    }
    int blocks = 0;
    for (int t = last - 1; t >= first; --t) {
      const bool continues =
          t + 1 < last && posOf[aux + t + 1] == posOf[aux + t] && q[t + 1] == q[t] + 1;
      len[t] = continues ? len[t + 1] + 1 : 1;
      blocks += !continues;
    }
    rowBatchBlocks_[e] = blocks;
  }
  const bool lastOpen = numEta > 0 && openRowBatch_ == numEta - 1;
  blocksBuiltRecords_ = lastOpen ? numEta - 1 : numEta;
  blocksBuiltEnd_ = lastOpen ? etaStart_[numEta] : 0;
}

void BasisFactor::applyRowBatchDense(int e, double* v) const {
  const int first = etaStart_[e], last = etaStart_[e + 1];
  if (last - first < kMinRowBlockLength * rowBatchBlocks_[e]) {
    // Short blocks (arm-wall's wall rows): entry by entry, as applyRowBatchFtran, on local
    // pointers.
    const int aux = static_cast<int>(etaPivotValue_[e]) - first;
    const int* posOf = rowBatchPos_.data();
    const int* q = etaIndex_.data();
    const double* d = etaValue_.data();
    // Two entries a round: both x are read first (no pos of a batch is a logicalPos, so no
    // update of the batch changes them); the updates stay in entry order.
    int t = first;
    for (; t + 2 <= last; t += 2) {
      const double x0 = v[posOf[aux + t]], x1 = v[posOf[aux + t + 1]];
      if (x0 != 0.0) v[q[t]] += d[t] * x0;
      if (x1 != 0.0) v[q[t + 1]] += d[t + 1] * x1;
    }
    if (t < last) {
      const double x = v[posOf[aux + t]];
      if (x != 0.0) v[q[t]] += d[t] * x;
    }
    return;
  }
  applyRowBatchBlocks(e, v);
}

void BasisFactor::applyRowBatchBlocks(int e, double* v) const {
  const int first = etaStart_[e], last = etaStart_[e + 1];
  const int aux = static_cast<int>(etaPivotValue_[e]) - first;
  const int* posOf = rowBatchPos_.data();
  const int* q = etaIndex_.data();
  const double* d = etaValue_.data();
  const int* len = rowBlockLen_.data();
  int t = first;
  while (t < last) {
    const int end = t + len[t];
    const double x = v[posOf[aux + t]];
    if (x != 0.0) {
      // Within a block the rows q[t] + k are distinct (a batch holds each (pos, logicalPos)
      // once) and none is a pos of the batch, so loading them all first is the same arithmetic.
      double* vq = v + q[t];  // vq[k] = v[q[t + k]]
      const double* dt = d + t;
      const int count = end - t;
      int k = 0;
#if defined(__SSE2__)
      const __m128d x2 = _mm_set1_pd(x);
      for (; k + 2 <= count; k += 2)
        _mm_storeu_pd(vq + k, _mm_add_pd(_mm_loadu_pd(vq + k), _mm_mul_pd(_mm_loadu_pd(dt + k), x2)));
#endif
      for (; k < count; ++k) vq[k] += dt[k] * x;
    }
    t = end;
  }
}

void BasisFactor::applyRowBatchBtran(int e, double* v, int* index, int* count) {
  const int first = etaStart_[e];
  const int aux = static_cast<int>(etaPivotValue_[e]) - first;
  for (int t = first; t < etaStart_[e + 1]; ++t) {
    const double x = v[etaIndex_[t]];
    if (x == 0.0) continue;
    const int p = rowBatchPos_[aux + t];
    v[p] += etaValue_[t] * x;
    if (index && !mark_[p]) {
      mark_[p] = 1;
      index[(*count)++] = p;
    }
  }
}

void BasisFactor::applySignRecord(int e, double* v) const {
  for (int t = etaStart_[e]; t < etaStart_[e + 1]; ++t) v[etaIndex_[t]] = -v[etaIndex_[t]];
}

void BasisFactor::negateColumns(const int* positions, int count) {
  if (count <= 0) return;
  if (ft_.active && etaPivotPos_.empty()) {  // a column scale of the updated U (exact)
    for (int t = 0; t < count; ++t) ft_.slotSign[ft_.posSlot[positions[t]]] *= -1.0;
    ft_.anyNegative = true;
    return;
  }
  ++signBatches_;
  closeRowBatch();
  int* slotOf = signSlot_.data();
  if (openSignBatch_ >= 0 && mergeSignRecords_) {
    // The last record is a sign record: D_last·D = one diagonal, so the positions are toggled
    // in it (a position negated twice drops out: the swap with the batch's last entry keeps the
    // batch contiguous; the order of a batch's entries does not matter, each is an exact
    // negation). Counted as a batch of `count` entries all the same (signEntryOffset_).
    // On a raw array with room for every position added, then cut to the entries held: the
    // same entries in the same places as push_back/pop_back on the vectors, whose out-of-line
    // emplace_back cost 23 instructions an added entry (the reserve of setup() covers the room,
    // so this does not allocate). A sign record's values are all −1 (never read, kept aligned
    // with etaIndex_), so etaValue_ only follows the size.
    ++mergedSignBatches_;
    if (signFolded_) {
      // Folded: σ lives in posScale_ and posNegated_, and the record's entries are rebuilt from
      // posNegated_ only when something reads them (materializeSignRecord): per position one
      // negation and one toggle instead of the slot bookkeeping (issue 20, fourth round:
      // SplitTwins.h). The same counts as the merge below.
      double* signedInv = posScale_.data();
      char* negated = posNegated_.data();
      int held = signHeld_;
      for (int t = 0; t < count; ++t) {
        const int pos = positions[t];
        signedInv[pos] = -signedInv[pos];
        held += negated[pos] ? -1 : 1;
        negated[pos] ^= 1;
      }
      finishFoldedMerge(count, held);
      return;
    }
    const int before = static_cast<int>(etaIndex_.size());
    etaIndex_.resize(before + count);
    int* idx = etaIndex_.data();
    int size = before;
    for (int t = 0; t < count; ++t) {
      const int pos = positions[t];
      const int slot = slotOf[pos];
      if (slot >= 0) {
        const int moved = idx[size - 1];
        idx[slot] = moved;
        slotOf[moved] = slot;
        slotOf[pos] = -1;
        --size;
      } else {
        slotOf[pos] = size;
        idx[size] = pos;
        ++size;
      }
    }
    etaIndex_.resize(size);
    etaValue_.resize(size, -1.0);
    etaStart_.back() = size;
    signEntryOffset_ += count - static_cast<long long>(size - before);
    return;
  }
  const int first = static_cast<int>(etaIndex_.size());
  etaIndex_.resize(first + count);
  etaValue_.resize(first + count, -1.0);
  int* idx = etaIndex_.data();
  for (int t = 0; t < count; ++t) {
    idx[first + t] = positions[t];
    slotOf[positions[t]] = first + t;
  }
  etaStart_.push_back(static_cast<int>(etaIndex_.size()));
  etaPivotPos_.push_back(kSignBatch);
  etaPivotValue_.push_back(-1.0);
  openSignBatch_ = static_cast<int>(etaPivotPos_.size()) - 1;
  // The first record of a factor with diagonal U: fold it (signFolded_, header). Without merging
  // (tests) a second record can follow while this one stays open; then no fold.
  signFolded_ =
      foldSignRecords_ && openSignBatch_ == 0 && ucRow_.empty() && !ft_.active && rank_ == m_;
  if (signFolded_) {
    // σ = +1 so far (this is the first record): the arrays of the factorisation, posNegated_
    // all zero (built so, and a refused exchange undoes its negations).
    if (!positionArrays_) buildPositionArrays();
    double* signedInv = posScale_.data();
    char* negated = posNegated_.data();
    for (int t = 0; t < count; ++t) {
      signedInv[positions[t]] = -signedInv[positions[t]];
      negated[positions[t]] = 1;
    }
    signHeld_ = count;
    signStale_ = false;
  }
}

void BasisFactor::commitFoldedNegation(int count, int held) {
  // negateColumns' path to its folded merge around the caller's loop: the same counts.
  if (count <= 0) return;
  ++signBatches_;
  closeRowBatch();
  if (openSignBatch_ < 0) {
    // The first record since the factorisation (the eta file is empty: foldedNegationApplies):
    // negateColumns' new record, opened folded, with σ held in posScale_/posNegated_ (which
    // were all +1 before the caller's loop) and its entries listed when read, as after a merge.
    // The same counts as that record: one record, no merged batch, `held` entries.
    etaStart_.push_back(static_cast<int>(etaIndex_.size()));  // (empty: relisted when read)
    etaPivotPos_.push_back(kSignBatch);
    etaPivotValue_.push_back(-1.0);
    openSignBatch_ = 0;
    signFolded_ = true;
  } else {
    ++mergedSignBatches_;
  }
  finishFoldedMerge(count, held);
}

void BasisFactor::finishFoldedMerge(int count, int held) {
  // A batch of `count` entries of which `held` are held now (signEntryOffset_: the entries the
  // merges dropped); the record's entries are relisted when read (materializeSignRecord).
  signEntryOffset_ += count - static_cast<long long>(held - signHeld_);
  signHeld_ = held;
  signStale_ = true;
}

void BasisFactor::materializeSignRecord() {
  // The folded record is the only one (record 0, entries [0, etaStart_[1]) as last listed, with
  // their slots): relisted from posNegated_ in position order. The order of a record's entries
  // does not matter (each negates its own position exactly).
  int* slotOf = signSlot_.data();
  for (int t = etaStart_[0]; t < etaStart_[1]; ++t) slotOf[etaIndex_[t]] = -1;
  etaIndex_.resize(signHeld_);
  etaValue_.resize(signHeld_, -1.0);
  int* idx = etaIndex_.data();
  const char* negated = posNegated_.data();
  int size = 0;
  for (int pos = 0; pos < m_; ++pos)
    if (negated[pos]) {
      slotOf[pos] = size;
      idx[size++] = pos;
    }
  etaStart_[1] = size;
  signStale_ = false;
}

void BasisFactor::preparePositionArrays() {
  // O(m) at a factorisation, where the first exchange after it paid it before (issue 20: 8.0 k
  // of the chain's 81.0 k instruction sample 1); U diagonal only (the arrays serve no other).
  if (foldSignRecords_ && rank_ == m_ && ucRow_.empty()) buildPositionArrays();
}

void BasisFactor::buildPositionArrays() {
  std::fill(posNegated_.begin(), posNegated_.end(), 0);  // σ = +1 (no record yet)
  const int* posStep = posStep_.data();
  const int* pivRow = pivotRow_.data();
  const double* inv = invDiag_.data();
  int* posRow = posRow_.data();
  double* posScale = posScale_.data();
  for (int pos = 0; pos < m_; ++pos) {
    const int k = posStep[pos];
    posRow[pos] = pivRow[k];
    posScale[pos] = inv[k];
  }
  positionArrays_ = true;
}

void BasisFactor::closeSignBatch() {
  if (signStale_) materializeSignRecord();
  // A folded record leaves σ/δ in posScale_: no longer the plain 1/δ the dense ftran's
  // position loop reads without a fold (rebuilt at the next factorisation).
  if (signFolded_) positionArrays_ = false;
  signFolded_ = false;
  if (openSignBatch_ < 0) return;
  int* slotOf = signSlot_.data();
  for (int t = etaStart_[openSignBatch_]; t < etaStart_[openSignBatch_ + 1]; ++t)
    slotOf[etaIndex_[t]] = -1;
  openSignBatch_ = -1;
}

BasisFactor::UpdateFileSize BasisFactor::updateFileSize() const {
  UpdateFileSize size;
  size.records = static_cast<int>(etaPivotPos_.size());
  size.entries = static_cast<int>(listedEntries());  // a stale folded record as relisted
  for (int e = 0; e < size.records; ++e) {
    if (etaPivotPos_[e] < 0) continue;
    ++size.pivotEtas;
    size.pivotEtaEntries += etaStart_[e + 1] - etaStart_[e];
  }
  return size;
}

bool BasisFactor::needsRefactor() const {
  return numUpdates() - signBatches_ - rowBatches_ >= kMaxUpdates ||
         signBatches_ + rowBatches_ >= kMaxUpdates ||
         updateEntries() > 3LL * densityUnit() ||
         ft_.unstable;
}

}  // namespace lp::detail
