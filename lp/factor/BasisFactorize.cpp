// lp::detail::BasisFactor: set-up and the Markowitz factorisation (the solves and updates are in
// BasisFactor.cpp).
#include "lp/factor/BasisFactor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lp::detail {

namespace {
// reserve() that also writes the reserved storage once: the pages are then mapped at set-up
// rather than on first use, where a page fault (several µs on a virtual machine) would land in
// whichever control sample first grows the vector that far.
template <class T>
void reserveTouched(std::vector<T>& v, std::size_t capacity) {
  v.assign(std::max(capacity, v.size()), T{});
  v.clear();
}
}  // namespace

void BasisFactor::Buckets::init(int items) {
  head.assign(items + 2, -1);
  next.assign(items, -1);
  prev.assign(items, -1);
  count.assign(items, -1);
}

void BasisFactor::setup(int numRows, int maxColumnLength, int maxRowLength) {
  m_ = numRows;
  work_.assign(m_, 0.0);
  scratchIndex_.assign(m_, 0);
  denseWork_.assign(m_, 0.0);
  rowStep_.assign(m_, -1);
  posStep_.assign(m_, -1);
  stepMark_.assign(m_, 0);
  dfsStack_.assign(m_, 0);
  dfsEdge_.assign(m_, 0);
  topo_.assign(m_, 0);
  mark_.assign(m_, 0);
  colRows_.resize(m_);
  colVals_.resize(m_);
  rowPositions_.resize(m_);
  // A control LP (m <= kWorstCaseRows) gets the worst case, which no basis can exceed: an active
  // column or row has at most m entries, L and U at most m(m-1)/2 each. A heuristic bound let a
  // factorisation reallocate whenever a new basis first filled in more than any before it
  // (chain-long, m = 200: rows of 161 entries, U past 16m, at samples 727, 1491, ... 4745 of 5 s).
  const bool worstCase = m_ <= kWorstCaseRows;
  const std::size_t colCap =
      worstCase ? m_ : std::min(std::max(maxColumnLength, 1), kReserveCap) + kReserveSlack;
  const std::size_t rowCap =
      worstCase ? m_ : std::min(std::max(maxRowLength, 1), kReserveCap) + kReserveSlack;
  for (int k = 0; k < m_; ++k) {
    reserveTouched(colRows_[k], colCap);
    reserveTouched(colVals_[k], colCap);
    reserveTouched(rowPositions_[k], rowCap);
  }
  // L and U entries. The U rows are built in tmpU* and swapped into ur* at the end of every
  // factorisation, so both buffers of each pair alternate and both get the capacity (reserving
  // only tmpU* let mass-offset H = 50 reallocate inside a control sample).
  const std::size_t m = static_cast<std::size_t>(m_);
  const std::size_t luEntries = worstCase ? std::max(8 * m, m * (m - 1) / 2) : 8 * m;
  for (auto* v : {&lRow_, &tmpUPos_, &urPos_, &ucRow_}) reserveTouched(*v, luEntries);
  for (auto* v : {&lVal_, &tmpUVal_, &urVal_, &ucVal_}) reserveTouched(*v, luEntries);
  reserveTouched(tmpUStart_, m_ + 1);
  colBuckets_.init(m_);  // sized here; factorize() re-initialises them
  rowBuckets_.init(m_);
  rowMark_.assign(m_, -1);
  rowDone_.assign(m_, 0);
  colDone_.assign(m_, 0);
  reserveTouched(pivotRow_, m_);
  reserveTouched(lSteps_, m_);
  reserveTouched(pivotPos_, m_);
  reserveTouched(diag_, m_);
  reserveTouched(invDiag_, m_);
  reserveTouched(singularPos_, m_);
  reserveTouched(unpivotedRows_, m_);
  reserveTouched(lStart_, m_ + 1);
  reserveTouched(ucStart_, m_ + 1);
  reserveTouched(urStart_, m_ + 1);
  reserveTouched(etaStart_, 2 * kMaxUpdates + 3);
  reserveTouched(etaPivotPos_, 2 * kMaxUpdates + 2);  // pivot updates + sign records
  reserveTouched(etaPivotValue_, 2 * kMaxUpdates + 2);
  // Update entries: product-form etas are cut by the density limit (needsRefactor) before a
  // pivot, but row batches arrive between solves on top of them (arm-offset's data update grew
  // past 8m: a reallocation inside a control sample), hence 16m.
  const std::size_t updateEntries = static_cast<std::size_t>(m_) * 16 + 64;
  reserveTouched(etaIndex_, updateEntries);
  reserveTouched(etaValue_, updateEntries);
  reserveTouched(rowBatchPos_, updateEntries);
  std::size_t tableSize = 1;
  while (tableSize < 2 * updateEntries) tableSize *= 2;
  rowBatchTable_.assign(tableSize, -1);
  reserveTouched(rowBatchUsed_, updateEntries);
  ft_.reserve(m_, kMaxUpdates, updateEntries);
  rank_ = 0;
}

void BasisFactor::dropColumn(int q) {
  for (int i : colRows_[q]) {
    auto& rp = rowPositions_[i];
    auto it = std::find(rp.begin(), rp.end(), q);
    if (it != rp.end()) {
      *it = rp.back();
      rp.pop_back();
    }
    rowBuckets_.remove(i);
    rowBuckets_.insert(i, static_cast<int>(rp.size()));
  }
  colRows_[q].clear();
  colVals_[q].clear();
  colDone_[q] = 1;
  colBuckets_.remove(q);
  singularPos_.push_back(q);
}

void BasisFactor::eliminate(int p, int q, int step) {
  (void)step;
  auto& qRows = colRows_[q];
  auto& qVals = colVals_[q];
  double pivot = 0.0;
  for (std::size_t t = 0; t < qRows.size(); ++t)
    if (qRows[t] == p) pivot = qVals[t];
  pivotRow_.push_back(p);
  pivotPos_.push_back(q);
  diag_.push_back(pivot);

  // Multipliers of the other rows of the pivot column become the L eta of this step.
  const std::size_t lBegin = lRow_.size();
  for (std::size_t t = 0; t < qRows.size(); ++t) {
    const int i = qRows[t];
    if (i == p) continue;
    lRow_.push_back(i);
    lVal_.push_back(qVals[t] / pivot);
    auto& rp = rowPositions_[i];
    auto it = std::find(rp.begin(), rp.end(), q);
    if (it != rp.end()) {
      *it = rp.back();
      rp.pop_back();
    }
  }
  const std::size_t lEnd = lRow_.size();
  lStart_.push_back(static_cast<int>(lEnd));

  // The pivot row's other entries become the U row of this step; each such column is updated.
  for (int j : rowPositions_[p]) {
    if (j == q) continue;
    auto& jRows = colRows_[j];
    auto& jVals = colVals_[j];
    double apj = 0.0;
    for (std::size_t t = 0; t < jRows.size(); ++t) {
      if (jRows[t] == p) {
        apj = jVals[t];
        jRows[t] = jRows.back();
        jVals[t] = jVals.back();
        jRows.pop_back();
        jVals.pop_back();
        break;
      }
    }
    tmpUPos_.push_back(j);
    tmpUVal_.push_back(apj);
    if (lEnd > lBegin && apj != 0.0) {
      const std::size_t original = jRows.size();
      for (std::size_t t = 0; t < original; ++t) rowMark_[jRows[t]] = static_cast<int>(t);
      for (std::size_t t = lBegin; t < lEnd; ++t) {
        const int i = lRow_[t];
        const double delta = lVal_[t] * apj;
        if (rowMark_[i] >= 0) {
          jVals[rowMark_[i]] -= delta;
        } else {
          jRows.push_back(i);
          jVals.push_back(-delta);
          rowPositions_[i].push_back(j);
        }
      }
      for (std::size_t t = 0; t < original; ++t) rowMark_[jRows[t]] = -1;
    }
    colBuckets_.remove(j);
    colBuckets_.insert(j, static_cast<int>(jRows.size()));
  }
  tmpUStart_.push_back(static_cast<int>(tmpUPos_.size()));

  rowPositions_[p].clear();
  rowDone_[p] = 1;
  rowBuckets_.remove(p);
  qRows.clear();
  qVals.clear();
  colDone_[q] = 1;
  colBuckets_.remove(q);
  for (std::size_t t = lBegin; t < lEnd; ++t) {
    const int i = lRow_[t];
    rowBuckets_.remove(i);
    rowBuckets_.insert(i, static_cast<int>(rowPositions_[i].size()));
  }
}

int BasisFactor::factorize(const ColumnView& A, const int* basicVar) {
  const int m = m_;
  pivotRow_.clear();
  pivotPos_.clear();
  diag_.clear();
  lStart_.assign(1, 0);
  lRow_.clear();
  lVal_.clear();
  tmpUStart_.assign(1, 0);
  tmpUPos_.clear();
  tmpUVal_.clear();
  etaStart_.assign(1, 0);
  etaIndex_.clear();
  etaValue_.clear();
  etaPivotPos_.clear();
  etaPivotValue_.clear();
  signBatches_ = 0;
  ft_.reset();
  rowBatchPos_.clear();
  rowBatches_ = 0;
  closeRowBatch();
  singularPos_.clear();
  unpivotedRows_.clear();

  for (int i = 0; i < m; ++i) {
    rowPositions_[i].clear();
    rowDone_[i] = 0;
  }
  for (int k = 0; k < m; ++k) {
    colRows_[k].clear();
    colVals_[k].clear();
    colDone_[k] = 0;
    const int var = basicVar[k];
    if (var >= 0 && var < A.numCols) {
      for (int p = A.colStart[var]; p < A.colStart[var + 1]; ++p) {
        if (A.value[p] == 0.0) continue;
        colRows_[k].push_back(A.rowIndex[p]);
        colVals_[k].push_back(A.value[p]);
        rowPositions_[A.rowIndex[p]].push_back(k);
      }
    } else if (var >= A.numCols) {
      const int i = var - A.numCols;
      colRows_[k].push_back(i);
      colVals_[k].push_back(-1.0);
      rowPositions_[i].push_back(k);
    }
  }
  colBuckets_.init(m);
  rowBuckets_.init(m);
  for (int k = 0; k < m; ++k) colBuckets_.insert(k, static_cast<int>(colRows_[k].size()));
  for (int i = 0; i < m; ++i) rowBuckets_.insert(i, static_cast<int>(rowPositions_[i].size()));

  int step = 0;
  while (step + static_cast<int>(singularPos_.size()) < m) {
    // Empty columns are dependent.
    if (colBuckets_.head[0] >= 0) {
      const int q = colBuckets_.head[0];
      colBuckets_.remove(q);
      colDone_[q] = 1;
      singularPos_.push_back(q);
      continue;
    }
    // Column singletons: no multipliers, no fill.
    if (colBuckets_.head[1] >= 0) {
      const int q = colBuckets_.head[1];
      if (std::fabs(colVals_[q][0]) < kSingularTolerance) {
        dropColumn(q);
      } else {
        eliminate(colRows_[q][0], q, step++);
      }
      continue;
    }
    // Row singletons: no fill; accept when stable.
    bool done = false;
    int tried = 0;
    for (int p = rowBuckets_.head[1]; p >= 0 && tried < 8; p = rowBuckets_.next[p], ++tried) {
      const int q = rowPositions_[p][0];
      double colMax = 0.0, apq = 0.0;
      for (std::size_t t = 0; t < colRows_[q].size(); ++t) {
        colMax = std::max(colMax, std::fabs(colVals_[q][t]));
        if (colRows_[q][t] == p) apq = colVals_[q][t];
      }
      if (std::fabs(apq) >= kSingularTolerance && std::fabs(apq) >= kMarkowitzThreshold * colMax) {
        eliminate(p, q, step++);
        done = true;
        break;
      }
    }
    if (done) continue;
    // Markowitz search over the columns of smallest count.
    long long bestCost = std::numeric_limits<long long>::max();
    int bestP = -1, bestQ = -1, examined = 0, dropQ = -1;
    for (int c = 2; c <= m && dropQ < 0; ++c) {
      for (int q = colBuckets_.head[c]; q >= 0; q = colBuckets_.next[q]) {
        double colMax = 0.0;
        for (double v : colVals_[q]) colMax = std::max(colMax, std::fabs(v));
        if (colMax < kSingularTolerance) {
          dropQ = q;
          break;
        }
        for (std::size_t t = 0; t < colRows_[q].size(); ++t) {
          if (std::fabs(colVals_[q][t]) < kMarkowitzThreshold * colMax) continue;
          const int i = colRows_[q][t];
          const long long cost = static_cast<long long>(rowPositions_[i].size() - 1) * (c - 1);
          if (cost < bestCost) {
            bestCost = cost;
            bestP = i;
            bestQ = q;
          }
        }
        if (++examined >= kSearchColumns) break;
      }
      if (examined >= kSearchColumns && bestQ >= 0) break;
    }
    if (dropQ >= 0) {
      dropColumn(dropQ);
      continue;
    }
    if (bestQ < 0) {
      // Nothing acceptable is left (should not happen: empty columns are caught above).
      for (int k = 0; k < m; ++k)
        if (!colDone_[k]) dropColumn(k);
      break;
    }
    eliminate(bestP, bestQ, step++);
  }
  rank_ = step;
  for (int i = 0; i < m; ++i)
    if (!rowDone_[i]) unpivotedRows_.push_back(i);

  // U: row-wise by step as recorded, column-wise by step by transposition.
  urStart_.swap(tmpUStart_);
  urPos_.swap(tmpUPos_);
  urVal_.swap(tmpUVal_);
  std::vector<int>& posStep = rowMark_;  // reuse as position → step map, restored below
  for (int k = 0; k < rank_; ++k) posStep[pivotPos_[k]] = k;
  ucStart_.assign(rank_ + 1, 0);
  for (std::size_t t = 0; t < urPos_.size(); ++t) {
    const int s = posStep[urPos_[t]];
    if (s >= 0) ++ucStart_[s + 1];
  }
  for (int k = 0; k < rank_; ++k) ucStart_[k + 1] += ucStart_[k];
  ucRow_.resize(ucStart_[rank_]);
  ucVal_.resize(ucStart_[rank_]);
  {
    std::vector<int>& fill = tmpUStart_;  // reuse
    fill.assign(ucStart_.begin(), ucStart_.end() - 1);
    for (int k = 0; k < rank_; ++k) {
      for (int t = urStart_[k]; t < urStart_[k + 1]; ++t) {
        const int s = posStep[urPos_[t]];
        if (s < 0) continue;
        ucRow_[fill[s]] = pivotRow_[k];
        ucVal_[fill[s]++] = urVal_[t];
      }
    }
  }
  std::fill(rowMark_.begin(), rowMark_.end(), -1);
  std::fill(rowStep_.begin(), rowStep_.end(), -1);
  std::fill(posStep_.begin(), posStep_.end(), -1);
  for (int k = 0; k < rank_; ++k) {
    rowStep_[pivotRow_[k]] = k;
    posStep_[pivotPos_[k]] = k;
  }
  lSteps_.clear();
  for (int k = 0; k < rank_; ++k)
    if (lStart_[k + 1] > lStart_[k]) lSteps_.push_back(k);
  invDiag_.resize(diag_.size());
  for (std::size_t k = 0; k < diag_.size(); ++k) invDiag_[k] = 1.0 / diag_[k];
  luNonzeros_ = static_cast<int>(lRow_.size() + ucRow_.size());
  return rank_;
}

}  // namespace lp::detail
