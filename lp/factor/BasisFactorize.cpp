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
  const std::size_t colCap = std::min(std::max(maxColumnLength, 1), kReserveCap) + kReserveSlack;
  const std::size_t rowCap = std::min(std::max(maxRowLength, 1), kReserveCap) + kReserveSlack;
  for (int k = 0; k < m_; ++k) {
    reserveTouched(colRows_[k], colCap);
    reserveTouched(colVals_[k], colCap);
    reserveTouched(rowPositions_[k], rowCap);
  }
  // L and U entries. The U rows are built in tmpU* and swapped into ur* at the end of every
  // factorisation, so both buffers of each pair alternate and both get the capacity (reserving
  // only tmpU* let mass-offset H = 50 reallocate inside a control sample).
  const std::size_t luEntries = static_cast<std::size_t>(m_) * 8;
  for (auto* v : {&lRow_, &tmpUPos_, &urPos_, &ucRow_}) reserveTouched(*v, luEntries);
  for (auto* v : {&lVal_, &tmpUVal_, &urVal_, &ucVal_}) reserveTouched(*v, luEntries);
  reserveTouched(tmpUStart_, m_ + 1);
  rowMark_.assign(m_, -1);
  rowDone_.assign(m_, 0);
  colDone_.assign(m_, 0);
  reserveTouched(pivotRow_, m_);
  reserveTouched(lSteps_, m_);
  reserveTouched(pivotPos_, m_);
  reserveTouched(diag_, m_);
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
  setupTriangularPass(static_cast<std::size_t>(m_) * std::min(std::max(maxColumnLength, 1), m_));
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

  int step = 0;
  bool kernel = true;
  if (triangularPass_) {
    step = triangularPass(A, basicVar, &kernel);
    if (kernel) handOffToKernel();
  } else {
    loadActiveSubmatrix(A, basicVar);
  }
  hadKernel_ = kernel;
  if (kernel) step = eliminateFrom(step);
  finishFactor(step);
  return rank_;
}

void BasisFactor::loadActiveSubmatrix(const ColumnView& A, const int* basicVar) {
  const int m = m_;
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
}

int BasisFactor::eliminateFrom(int step) {
  const int m = m_;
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
  return step;
}

void BasisFactor::finishFactor(int step) {
  const int m = m_;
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
}

// ---- Triangular pass ----

namespace {
// Removes the first occurrence of `item` from list[0..*len) by moving the last entry into its
// place (the order std::find + swap with back + pop_back leaves in a std::vector).
inline void swapRemove(int* list, int* len, int item) {
  const int n = *len;
  for (int t = 0; t < n; ++t) {
    if (list[t] == item) {
      list[t] = list[n - 1];
      *len = n - 1;
      return;
    }
  }
}
inline void pushPair(int* stack, int* top, int item, int stamp) {
  stack[2 * *top] = item;
  stack[2 * *top + 1] = stamp;
  ++*top;
}
}  // namespace

void BasisFactor::setupTriangularPass(std::size_t entries) {
  const std::size_t m = static_cast<std::size_t>(m_);
  for (auto* v : {&tColStart_, &tColLen_, &tRowStart_, &tRowLen_, &tColCount_, &tColStamp_,
                  &tRowCount_, &tRowStamp_})
    v->assign(m, 0);
  tOrder_.assign(2 * m + entries + 1, 0);  // stamps: m at the start, one per entry removed
  tColRow_.assign(entries, 0);
  tRowPos_.assign(entries, 0);
  tColVal_.assign(entries, 0.0);
  // Every count change of a column or row is one bucket insertion: m at the start, at most one
  // per entry later.
  for (auto* v : {&tColStack0_, &tColStack1_, &tRowStack1_}) v->assign(2 * (m + entries), 0);
}

int BasisFactor::triangularPass(const ColumnView& A, const int* basicVar, bool* kernel) {
  const int m = m_;
  std::size_t bound = 0;
  for (int k = 0; k < m; ++k) {
    const int var = basicVar[k];
    if (var >= 0 && var < A.numCols) bound += A.colStart[var + 1] - A.colStart[var];
    else if (var >= A.numCols) ++bound;
  }
  if (tColRow_.size() < bound) setupTriangularPass(bound);  // allocates (setup's guess too small)

  int* colStart = tColStart_.data();
  int* colLen = tColLen_.data();
  int* colRow = tColRow_.data();
  double* colVal = tColVal_.data();
  int* rowStart = tRowStart_.data();
  int* rowLen = tRowLen_.data();
  int* rowPos = tRowPos_.data();
  int* colCount = tColCount_.data();
  int* colStamp = tColStamp_.data();
  int* rowCount = tRowCount_.data();
  int* rowStamp = tRowStamp_.data();
  char* rowDone = rowDone_.data();
  char* colDone = colDone_.data();

  // The basis columns (explicit zeros dropped) and, by a counting sort, its rows: positions in
  // increasing order, as loadActiveSubmatrix pushes them.
  for (int i = 0; i < m; ++i) rowLen[i] = 0;
  int nz = 0;
  for (int k = 0; k < m; ++k) {
    colStart[k] = nz;
    const int var = basicVar[k];
    if (var >= 0 && var < A.numCols) {
      for (int p = A.colStart[var]; p < A.colStart[var + 1]; ++p) {
        if (A.value[p] == 0.0) continue;
        colRow[nz] = A.rowIndex[p];
        colVal[nz++] = A.value[p];
        ++rowLen[A.rowIndex[p]];
      }
    } else if (var >= A.numCols) {
      colRow[nz] = var - A.numCols;
      colVal[nz++] = -1.0;
      ++rowLen[var - A.numCols];
    }
    colLen[k] = nz - colStart[k];
  }
  for (int i = 0, s = 0; i < m; ++i) {
    rowStart[i] = s;
    s += rowLen[i];
    rowLen[i] = 0;
  }
  for (int k = 0; k < m; ++k) {
    for (int t = colStart[k]; t < colStart[k] + colLen[k]; ++t) {
      const int i = colRow[t];
      rowPos[rowStart[i] + rowLen[i]++] = k;
    }
  }
  // The buckets as loadActiveSubmatrix fills them: positions, then rows, in increasing order.
  int* stack0 = tColStack0_.data();
  int* stack1 = tColStack1_.data();
  int* rowStack1 = tRowStack1_.data();
  tColTop0_ = tColTop1_ = tRowTop1_ = 0;
  tColClock_ = tRowClock_ = 0;
  for (int k = 0; k < m; ++k) {
    colDone[k] = 0;
    const int c = colLen[k];
    colCount[k] = c;
    colStamp[k] = ++tColClock_;
    if (c == 0) pushPair(stack0, &tColTop0_, k, tColClock_);
    else if (c == 1) pushPair(stack1, &tColTop1_, k, tColClock_);
  }
  for (int i = 0; i < m; ++i) {
    rowDone[i] = 0;
    const int c = rowLen[i];
    rowCount[i] = c;
    rowStamp[i] = ++tRowClock_;
    if (c == 1) pushPair(rowStack1, &tRowTop1_, i, tRowClock_);
  }

  // Outputs sized for the pass (a singleton step adds at most the entries it removes) and cut
  // to what was written when it ends.
  pivotRow_.resize(m);
  pivotPos_.resize(m);
  diag_.resize(m);
  lStart_.resize(m + 1);
  tmpUStart_.resize(m + 1);
  lRow_.resize(bound);
  lVal_.resize(bound);
  tmpUPos_.resize(bound);
  tmpUVal_.resize(bound);
  tSteps_ = tLEntries_ = tUEntries_ = 0;
  *kernel = triangularSteps();
  const int step = tSteps_;
  pivotRow_.resize(step);
  pivotPos_.resize(step);
  diag_.resize(step);
  lStart_.resize(step + 1);
  tmpUStart_.resize(step + 1);
  lRow_.resize(tLEntries_);
  lVal_.resize(tLEntries_);
  tmpUPos_.resize(tUEntries_);
  tmpUVal_.resize(tUEntries_);
  return step;
}

bool BasisFactor::triangularSteps() {
  const int m = m_;
  const int* colStart = tColStart_.data();
  const int* colLen = tColLen_.data();
  const int* colRow = tColRow_.data();
  const double* colVal = tColVal_.data();
  const int* rowStart = tRowStart_.data();
  const int* rowPos = tRowPos_.data();
  const int* colCount = tColCount_.data();
  const int* colStamp = tColStamp_.data();
  const int* rowCount = tRowCount_.data();
  const int* rowStamp = tRowStamp_.data();
  char* colDone = colDone_.data();
  int* stack0 = tColStack0_.data();
  const int* stack1 = tColStack1_.data();
  const int* rowStack1 = tRowStack1_.data();
  // Stale stack entries (the item has left the bucket or re-entered it since) are skipped.
  auto live = [](const int* stack, int e, const int* count, const int* stamp, int c) {
    const int item = stack[2 * e];
    return count[item] == c && stamp[item] == stack[2 * e + 1];
  };
  while (tSteps_ + static_cast<int>(singularPos_.size()) < m) {
    while (tColTop0_ > 0 && !live(stack0, tColTop0_ - 1, colCount, colStamp, 0)) --tColTop0_;
    if (tColTop0_ > 0) {  // an empty column: dependent
      const int q = stack0[2 * --tColTop0_];
      tColCount_[q] = -1;
      colDone[q] = 1;
      singularPos_.push_back(q);
      continue;
    }
    while (tColTop1_ > 0 && !live(stack1, tColTop1_ - 1, colCount, colStamp, 1)) --tColTop1_;
    if (tColTop1_ > 0) {  // a column singleton
      const int q = stack1[2 * (tColTop1_ - 1)];
      if (std::fabs(colVal[colStart[q]]) < kSingularTolerance) {
        triangularDropColumn(q);
      } else {
        triangularEliminate(colRow[colStart[q]], q);
      }
      continue;
    }
    while (tRowTop1_ > 0 && !live(rowStack1, tRowTop1_ - 1, rowCount, rowStamp, 1)) --tRowTop1_;
    bool done = false;
    int tried = 0;
    for (int e = tRowTop1_ - 1; e >= 0 && tried < 8; --e) {
      if (!live(rowStack1, e, rowCount, rowStamp, 1)) continue;
      const int p = rowStack1[2 * e];
      const int q = rowPos[rowStart[p]];
      double colMax = 0.0, apq = 0.0;
      for (int t = colStart[q]; t < colStart[q] + colLen[q]; ++t) {
        colMax = std::max(colMax, std::fabs(colVal[t]));
        if (colRow[t] == p) apq = colVal[t];
      }
      if (std::fabs(apq) >= kSingularTolerance && std::fabs(apq) >= kMarkowitzThreshold * colMax) {
        triangularEliminate(p, q);
        done = true;
        break;
      }
      ++tried;
    }
    if (done) continue;
    return true;
  }
  return false;
}

// eliminate() for a column singleton (no multipliers) or a row singleton (no U row): no fill.
void BasisFactor::triangularEliminate(int p, int q) {
  const int* colStart = tColStart_.data();
  int* colLen = tColLen_.data();
  int* colRow = tColRow_.data();
  double* colVal = tColVal_.data();
  const int* rowStart = tRowStart_.data();
  int* rowLen = tRowLen_.data();
  int* rowPos = tRowPos_.data();
  int* colCount = tColCount_.data();
  int* colStamp = tColStamp_.data();
  int* rowCount = tRowCount_.data();
  int* rowStamp = tRowStamp_.data();

  const int qBegin = colStart[q], qEnd = qBegin + colLen[q];
  double pivot = 0.0;
  for (int t = qBegin; t < qEnd; ++t)
    if (colRow[t] == p) pivot = colVal[t];
  const int step = tSteps_++;
  pivotRow_[step] = p;
  pivotPos_[step] = q;
  diag_[step] = pivot;

  // The output arrays were sized for the pass (triangularPass): written through raw pointers.
  int* lRow = lRow_.data();
  double* lVal = lVal_.data();
  const int lBegin = tLEntries_;
  int lEnd = lBegin;
  for (int t = qBegin; t < qEnd; ++t) {
    const int i = colRow[t];
    if (i == p) continue;
    lRow[lEnd] = i;
    lVal[lEnd++] = colVal[t] / pivot;
    swapRemove(rowPos + rowStart[i], rowLen + i, q);
  }
  tLEntries_ = lEnd;
  lStart_[step + 1] = lEnd;

  int* uPos = tmpUPos_.data();
  double* uVal = tmpUVal_.data();
  int uEnd = tUEntries_;
  const int* pRow = rowPos + rowStart[p];
  const int pLen = rowLen[p];
  for (int u = 0; u < pLen; ++u) {
    const int j = pRow[u];
    if (j == q) continue;
    // Only for a column singleton: lEnd == lBegin, so the column loses its entry in row p and
    // nothing else.
    int* jRow = colRow + colStart[j];
    double* jVal = colVal + colStart[j];
    const int jLen = colLen[j];
    double apj = 0.0;
    for (int t = 0; t < jLen; ++t) {
      if (jRow[t] == p) {
        apj = jVal[t];
        jRow[t] = jRow[jLen - 1];
        jVal[t] = jVal[jLen - 1];
        colLen[j] = jLen - 1;
        break;
      }
    }
    uPos[uEnd] = j;
    uVal[uEnd++] = apj;
    colCount[j] = colLen[j];
    colStamp[j] = ++tColClock_;
    if (colLen[j] == 0) pushPair(tColStack0_.data(), &tColTop0_, j, tColClock_);
    else if (colLen[j] == 1) pushPair(tColStack1_.data(), &tColTop1_, j, tColClock_);
  }
  tUEntries_ = uEnd;
  tmpUStart_[step + 1] = uEnd;

  rowLen[p] = 0;
  rowDone_[p] = 1;
  rowCount[p] = -1;
  colLen[q] = 0;
  colDone_[q] = 1;
  colCount[q] = -1;
  for (int t = lBegin; t < lEnd; ++t) {
    const int i = lRow[t];
    rowCount[i] = rowLen[i];
    rowStamp[i] = ++tRowClock_;
    if (rowLen[i] == 1) pushPair(tRowStack1_.data(), &tRowTop1_, i, tRowClock_);
  }
}

void BasisFactor::triangularDropColumn(int q) {
  const int qBegin = tColStart_[q], qEnd = qBegin + tColLen_[q];
  for (int t = qBegin; t < qEnd; ++t) {
    const int i = tColRow_[t];
    swapRemove(tRowPos_.data() + tRowStart_[i], &tRowLen_[i], q);
    tRowCount_[i] = tRowLen_[i];
    tRowStamp_[i] = ++tRowClock_;
    if (tRowLen_[i] == 1) pushPair(tRowStack1_.data(), &tRowTop1_, i, tRowClock_);
  }
  tColLen_[q] = 0;
  colDone_[q] = 1;
  tColCount_[q] = -1;
  singularPos_.push_back(q);
}

void BasisFactor::handOffToKernel() {
  const int m = m_;
  for (int k = 0; k < m; ++k) {
    const int b = tColStart_[k], e = b + tColLen_[k];
    if (e > b) {
      colRows_[k].assign(tColRow_.begin() + b, tColRow_.begin() + e);
      colVals_[k].assign(tColVal_.begin() + b, tColVal_.begin() + e);
    } else {
      colRows_[k].clear();
      colVals_[k].clear();
    }
  }
  for (int i = 0; i < m; ++i) {
    const int b = tRowStart_[i], e = b + tRowLen_[i];
    if (e > b) rowPositions_[i].assign(tRowPos_.begin() + b, tRowPos_.begin() + e);
    else rowPositions_[i].clear();
  }
  // A bucket list is in the reverse order of insertion: re-inserting its items by stamp gives
  // the same lists. Stamps are distinct and at most the clock: the items are listed by stamp
  // in tOrder_ (−1: no item has that stamp any more).
  auto rebuild = [this, m](Buckets& buckets, const std::vector<int>& count,
                           const std::vector<int>& stamp, int clock) {
    buckets.init(m);
    if (static_cast<int>(tOrder_.size()) <= clock) tOrder_.resize(clock + 1);
    int* order = tOrder_.data();
    std::fill(order, order + clock + 1, -1);
    for (int k = 0; k < m; ++k)
      if (count[k] >= 0) order[stamp[k]] = k;
    for (int t = 0; t <= clock; ++t)
      if (order[t] >= 0) buckets.insert(order[t], count[order[t]]);
  };
  rebuild(colBuckets_, tColCount_, tColStamp_, tColClock_);
  rebuild(rowBuckets_, tRowCount_, tRowStamp_, tRowClock_);
}

}  // namespace lp::detail
