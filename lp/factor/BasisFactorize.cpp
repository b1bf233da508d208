// lp::detail::BasisFactor: set-up and the Markowitz factorisation (the solves and updates are in
// BasisFactor.cpp): the reference elimination on colRows_/rowPositions_ (loadActiveSubmatrix,
// eliminateFrom, eliminate, dropColumn) and the same elimination on flat arrays (flatEliminate
// and its steps), which factorize() runs unless told otherwise.
#include "lp/factor/BasisFactor.h"
#include "lp/factor/FactorLoops.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lp::detail {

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
  ++reachEpoch_;  // btranReach's cache (U's pattern is rebuilt)
  reachCacheStarts_.assign(m_, 0);
  reachCacheTopo_.assign(m_, 0);
  reachCacheHits_ = 0;
  stepMark_.assign(m_, 0);
  dfsStack_.assign(m_, 0);
  dfsEdge_.assign(m_, 0);
  topo_.assign(m_, 0);
  mark_.assign(m_, 0);
  signSlot_.assign(m_, -1);
  openSignBatch_ = -1;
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
  posNegated_.assign(m_, 0);
  signStale_ = false;
  posRow_.assign(m_, 0);
  posScale_.assign(m_, 0.0);
  positionArrays_ = false;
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
  rowBlockLen_.assign(updateEntries, 0);  // rowBlockLen_ follows etaIndex_'s size
  rowBatchBlocks_.assign(2 * kMaxUpdates + 2, 0);  // one per record, as etaPivotPos_
  std::size_t tableSize = 1;
  while (tableSize < 2 * updateEntries) tableSize *= 2;
  rowBatchTable_.assign(tableSize, -1);
  reserveTouched(rowBatchUsed_, updateEntries);
  ft_.reserve(m_, kMaxUpdates, updateEntries);
  flatFallbacks_ = 0;
  setupFlatElimination(static_cast<std::size_t>(m_) * std::min(std::max(maxColumnLength, 1), m_));
  setupReplay(static_cast<std::size_t>(m_) * std::min(std::max(maxColumnLength, 1), m_));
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

void BasisFactor::resetUpdates() {
  signStale_ = false;  // the record is dropped, not relisted (its slots are those last listed)
  closeSignBatch();
  positionArrays_ = false;  // a new factor (its steps and pivots)
  etaStart_.assign(1, 0);
  etaIndex_.clear();
  etaValue_.clear();
  etaPivotPos_.clear();
  etaPivotValue_.clear();
  signBatches_ = 0;
  mergedSignBatches_ = 0;
  signEntryOffset_ = 0;
  signHeld_ = 0;
  ft_.reset();
  rowBatchPos_.clear();
  clearRowBlocks();
  rowBatches_ = 0;
  closeRowBatch();
}

int BasisFactor::factorize(const ColumnView& A, const int* basicVar) {
  const int m = m_;
  const bool sameBasis =
      lastBasisSet_ && std::equal(basicVar, basicVar + m, lastBasis_.begin());
  if (sameBasis && !replayValid_ && logForFactor_) {
    // The factor held is this basis's full factorisation, with its log: its program.
    logForFactor_ = false;
    replayValid_ = buildReplay(A, basicVar);
    if (replayValid_) ++replayBuilds_;
  }
  if (sameBasis && replayValid_) {
    resetUpdates();
    if (replayNumerics(A)) {
      ++replays_;
      preparePositionArrays();
      return rank_;
    }
    ++replayFallbacks_;
  }
  replayValid_ = false;
  auto clearFactor = [this] {  // the factor's own arrays (the update records are resetUpdates')
    pivotRow_.clear();
    pivotPos_.clear();
    diag_.clear();
    lStart_.assign(1, 0);
    lRow_.clear();
    lVal_.clear();
    tmpUStart_.assign(1, 0);
    tmpUPos_.clear();
    tmpUVal_.clear();
    singularPos_.clear();
  };
  clearFactor();
  resetUpdates();
  unpivotedRows_.clear();

  int step = 0;
  logOk_ = false;
  if (!flatElimination_ || !flatEliminate(A, basicVar, &step)) {
    // The reference path, or the flat arrays had no room for a step: from the start again.
    if (flatElimination_) ++flatFallbacks_;
    clearFactor();
    markowitzSteps_ = 0;
    loadActiveSubmatrix(A, basicVar);
    step = eliminateFrom(0);
    logOk_ = false;
  }
  finishFactor(step);
  logForFactor_ = replayEnabled_ && logOk_ && rank_ == m && m <= kWorstCaseRows;
  std::copy(basicVar, basicVar + m, lastBasis_.begin());
  lastBasisSet_ = true;
  preparePositionArrays();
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
    ++markowitzSteps_;
    eliminate(bestP, bestQ, step++);
  }
  return step;
}

void BasisFactor::finishFactor(int step) {
  const int m = m_;
  rank_ = step;
  ++reachEpoch_;  // btranReach's cache: U's pattern and posStep_ are rebuilt below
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

// ---- Flat elimination ----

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
// The block size a moved column or row gets.
inline int grownCapacity(int len) { return 2 * len + 4; }
}  // namespace

void BasisFactor::setupFlatElimination(std::size_t entries) {
  const std::size_t m = static_cast<std::size_t>(m_);
  for (auto* v : {&tColStart_, &tColLen_, &tColCap_, &tRowStart_, &tRowLen_, &tRowCap_})
    v->assign(m, 0);
  // The entries, and as much again plus 4m for blocks moved by fill.
  const std::size_t space = 2 * entries + 4 * m + 16;
  tColRow_.assign(space, 0);
  tColVal_.assign(space, 0.0);
  tRowPos_.assign(space, 0);
  for (auto* v : {&tPivotRow_, &tPivotPos_}) v->assign(m, 0);
  tDiag_.assign(m, 0.0);
  tLStart_.assign(m + 1, 0);
  tUStart_.assign(m + 1, 0);
  tLRow_.assign(entries + m, 0);
  tLVal_.assign(entries + m, 0.0);
  tUPos_.assign(entries + m, 0);
  tUVal_.assign(entries + m, 0.0);
}

bool BasisFactor::flatEliminate(const ColumnView& A, const int* basicVar, int* steps) {
  const int m = m_;
  std::size_t bound = 0;
  for (int k = 0; k < m; ++k) {
    const int var = basicVar[k];
    if (var >= 0 && var < A.numCols) bound += A.colStart[var + 1] - A.colStart[var];
    else if (var >= A.numCols) ++bound;
  }
  if (tColRow_.size() < 2 * bound + 4 * static_cast<std::size_t>(m) + 16)
    setupFlatElimination(bound);  // allocates (setup's estimate was too small)

  int* colStart = tColStart_.data();
  int* colLen = tColLen_.data();
  int* colCap = tColCap_.data();
  int* colRow = tColRow_.data();
  double* colVal = tColVal_.data();
  int* rowStart = tRowStart_.data();
  int* rowLen = tRowLen_.data();
  int* rowCap = tRowCap_.data();
  int* rowPos = tRowPos_.data();
  char* rowDone = rowDone_.data();
  char* colDone = colDone_.data();

  // The basis columns (explicit zeros dropped) and, by a counting sort, its rows: positions in
  // increasing order, as loadActiveSubmatrix pushes them.
  for (int i = 0; i < m; ++i) rowLen[i] = 0;
  const int* aStart = A.colStart;  // locals: the stores below could alias A's members
  const int* aRow = A.rowIndex;
  const double* aVal = A.value;
  const int n = A.numCols;
  int nz = 0;
  for (int k = 0; k < m; ++k) {
    colStart[k] = nz;
    colDone[k] = 0;
    const int var = basicVar[k];
    if (var >= 0 && var < n) {
      const int end = aStart[var + 1];
      for (int p = aStart[var]; p < end; ++p) {
        const double a = aVal[p];
        if (a == 0.0) continue;
        const int i = aRow[p];
        colRow[nz] = i;
        colVal[nz++] = a;
        ++rowLen[i];
      }
    } else if (var >= n) {
      colRow[nz] = var - n;
      colVal[nz++] = -1.0;
      ++rowLen[var - n];
    }
    colLen[k] = colCap[k] = nz - colStart[k];
  }
  tColEnd_ = nz;
  for (int i = 0, s = 0; i < m; ++i) {
    rowStart[i] = s;
    rowCap[i] = rowLen[i];
    s += rowLen[i];
    rowLen[i] = 0;
    rowDone[i] = 0;
  }
  tRowEnd_ = nz;
  for (int k = 0; k < m; ++k) {
    const int end = colStart[k] + colLen[k];
    for (int t = colStart[k]; t < end; ++t) {
      const int i = colRow[t];
      rowPos[rowStart[i] + rowLen[i]++] = k;
    }
  }
  colBuckets_.init(m);
  rowBuckets_.init(m);
  for (int k = 0; k < m; ++k) colBuckets_.insert(k, colLen[k]);
  for (int i = 0; i < m; ++i) rowBuckets_.insert(i, rowLen[i]);

  // Outputs into scratch arrays through raw pointers (set-up sized them; flatEliminateStep grows
  // the L and U entries if fill makes more than they hold), copied out at the end.
  tSteps_ = tLEntries_ = tUEntries_ = 0;
  markowitzSteps_ = 0;
  // The log of the value-dependent tests (for buildReplay); overflow just disables the replay.
  logCount_ = logRowCount_ = 0;
  logOk_ = true;
  const int logCapacity = static_cast<int>(logStep_.size());
  const int logRowCapacity = static_cast<int>(logRows_.size());

  // eliminateFrom(0) on the flat arrays.
  const int* colHead = colBuckets_.head.data();
  const int* rowHead = rowBuckets_.head.data();
  const int* rowNext = rowBuckets_.next.data();
  const int* colNext = colBuckets_.next.data();
  bool room = true;
  while (tSteps_ + static_cast<int>(singularPos_.size()) < m) {
    // Empty columns are dependent.
    if (colHead[0] >= 0) {
      const int q = colHead[0];
      colBuckets_.remove(q);
      colDone[q] = 1;
      singularPos_.push_back(q);
      continue;
    }
    // Column singletons: no multipliers, no fill.
    if (colHead[1] >= 0) {
      const int q = colHead[1];
      if (std::fabs(tColVal_[tColStart_[q]]) < kSingularTolerance) {
        flatDropColumn(q);
      } else {
        flatColumnSingletonStep(tColRow_[tColStart_[q]], q);
      }
      continue;
    }
    // Row singletons: no fill; accept when stable.
    bool done = false;
    int tried = 0;
    for (int p = rowHead[1]; p >= 0 && tried < 8; p = rowNext[p], ++tried) {
      const int q = tRowPos_[tRowStart_[p]];
      const int qBegin = tColStart_[q], qEnd = qBegin + tColLen_[q];
      const int* qRow = tColRow_.data();
      const double* qVal = tColVal_.data();
      double colMax = 0.0, apq = 0.0;
      for (int t = qBegin; t < qEnd; ++t) {
        colMax = std::max(colMax, std::fabs(qVal[t]));
        if (qRow[t] == p) apq = qVal[t];
      }
      const bool accept =
          std::fabs(apq) >= kSingularTolerance && std::fabs(apq) >= kMarkowitzThreshold * colMax;
      if (logCount_ < logCapacity) {
        logStep_[logCount_] = tSteps_;
        logP_[logCount_] = p;
        logQ_[logCount_] = q;
        logOutcome_[logCount_++] = accept ? 1 : 0;
      } else {
        logOk_ = false;
      }
      if (accept) {
        flatRowSingletonStep(p, q);
        done = true;
        break;
      }
    }
    if (done) continue;
    // Markowitz search over the columns of smallest count.
    const int* cStart = tColStart_.data();
    const int* cLen = tColLen_.data();
    const int* cRow = tColRow_.data();
    const double* cVal = tColVal_.data();
    const int* rLen = tRowLen_.data();
    long long bestCost = std::numeric_limits<long long>::max();
    int bestP = -1, bestQ = -1, examined = 0, dropQ = -1;
    for (int c = 2; c <= m && dropQ < 0; ++c) {
      for (int q = colHead[c]; q >= 0; q = colNext[q]) {
        const int qBegin = cStart[q], qEnd = qBegin + cLen[q];
        double colMax = 0.0;
        for (int t = qBegin; t < qEnd; ++t) colMax = std::max(colMax, std::fabs(cVal[t]));
        if (colMax < kSingularTolerance) {
          dropQ = q;
          break;
        }
        if (logCount_ < logCapacity && logRowCount_ + (qEnd - qBegin) <= logRowCapacity) {
          logStep_[logCount_] = tSteps_;
          logP_[logCount_] = -1;
          logQ_[logCount_] = q;
          logOutcome_[logCount_++] = logRowCount_;
        } else {
          logOk_ = false;
        }
        for (int t = qBegin; t < qEnd; ++t) {
          if (std::fabs(cVal[t]) < kMarkowitzThreshold * colMax) continue;
          const int i = cRow[t];
          if (logOk_) logRows_[logRowCount_++] = i;
          const long long cost = static_cast<long long>(rLen[i] - 1) * (c - 1);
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
      flatDropColumn(dropQ);
      continue;
    }
    if (bestQ < 0) {
      // Nothing acceptable is left (should not happen: empty columns are caught above).
      for (int k = 0; k < m; ++k)
        if (!colDone_[k]) flatDropColumn(k);
      break;
    }
    if (!flatRoomFor(bestP, bestQ)) {
      room = false;
      break;
    }
    ++markowitzSteps_;
    flatEliminateStep(bestP, bestQ);
  }
  const int step = tSteps_;
  pivotRow_.assign(tPivotRow_.begin(), tPivotRow_.begin() + step);
  pivotPos_.assign(tPivotPos_.begin(), tPivotPos_.begin() + step);
  diag_.assign(tDiag_.begin(), tDiag_.begin() + step);
  lStart_.assign(tLStart_.begin(), tLStart_.begin() + step + 1);
  tmpUStart_.assign(tUStart_.begin(), tUStart_.begin() + step + 1);
  lRow_.assign(tLRow_.begin(), tLRow_.begin() + tLEntries_);
  lVal_.assign(tLVal_.begin(), tLVal_.begin() + tLEntries_);
  tmpUPos_.assign(tUPos_.begin(), tUPos_.begin() + tUEntries_);
  tmpUVal_.assign(tUVal_.begin(), tUVal_.begin() + tUEntries_);
  *steps = step;
  return room;
}

bool BasisFactor::flatRoomFor(int p, int q) const {
  const int nL = tColLen_[q] - 1, nU = tRowLen_[p] - 1;
  if (nL <= 0 || nU <= 0) return true;  // no fill
  // A block that grows from L to at most L + n entries moves at most to blocks of
  // grownCapacity(L), grownCapacity of that, ...: in all at most 2 · grownCapacity(L + n).
  std::size_t colNeed = 0, rowNeed = 0;
  const int* pRow = tRowPos_.data() + tRowStart_[p];
  for (int u = 0; u < tRowLen_[p]; ++u) colNeed += 2 * grownCapacity(tColLen_[pRow[u]] + nL);
  const int* qRow = tColRow_.data() + tColStart_[q];
  for (int t = 0; t < tColLen_[q]; ++t) rowNeed += 2 * grownCapacity(tRowLen_[qRow[t]] + nU);
  return tColEnd_ + colNeed <= tColRow_.size() && tRowEnd_ + rowNeed <= tRowPos_.size();
}

int* BasisFactor::flatColumnSlot(int j) {
  if (tColLen_[j] == tColCap_[j]) {  // move the block to the end (flatRoomFor checked the room)
    const int from = tColStart_[j], len = tColLen_[j], to = tColEnd_;
    std::copy(tColRow_.begin() + from, tColRow_.begin() + from + len, tColRow_.begin() + to);
    std::copy(tColVal_.begin() + from, tColVal_.begin() + from + len, tColVal_.begin() + to);
    tColStart_[j] = to;
    tColCap_[j] = grownCapacity(len);
    tColEnd_ += tColCap_[j];
  }
  return &tColLen_[j];
}

int* BasisFactor::flatRowSlot(int i) {
  if (tRowLen_[i] == tRowCap_[i]) {
    const int from = tRowStart_[i], len = tRowLen_[i], to = tRowEnd_;
    std::copy(tRowPos_.begin() + from, tRowPos_.begin() + from + len, tRowPos_.begin() + to);
    tRowStart_[i] = to;
    tRowCap_[i] = grownCapacity(len);
    tRowEnd_ += tRowCap_[i];
  }
  return &tRowLen_[i];
}

// eliminate() on the flat arrays.
void BasisFactor::flatEliminateStep(int p, int q) {
  int* colStart = tColStart_.data();
  int* colLen = tColLen_.data();
  int* rowLen = tRowLen_.data();
  int* rowMark = rowMark_.data();

  // Room in the outputs for this step's L and U entries (fill can make more than the basis had).
  if (static_cast<std::size_t>(tLEntries_ + colLen[q]) > tLRow_.size()) {
    tLRow_.resize(2 * tLRow_.size() + colLen[q]);
    tLVal_.resize(tLRow_.size());
  }
  if (static_cast<std::size_t>(tUEntries_ + rowLen[p]) > tUPos_.size()) {
    tUPos_.resize(2 * tUPos_.size() + rowLen[p]);
    tUVal_.resize(tUPos_.size());
  }
  int* colRow = tColRow_.data();
  double* colVal = tColVal_.data();
  const int qBegin = colStart[q], qEnd = qBegin + colLen[q];
  double pivot = 0.0;
  for (int t = qBegin; t < qEnd; ++t)
    if (colRow[t] == p) pivot = colVal[t];
  const int step = tSteps_++;
  tPivotRow_[step] = p;
  tPivotPos_[step] = q;
  tDiag_[step] = pivot;

  // Multipliers of the other rows of the pivot column become the L eta of this step.
  int* lRow = tLRow_.data();
  double* lVal = tLVal_.data();
  const int lBegin = tLEntries_;
  int lEnd = lBegin;
  for (int t = qBegin; t < qEnd; ++t) {
    const int i = colRow[t];
    if (i == p) continue;
    lRow[lEnd] = i;
    lVal[lEnd++] = colVal[t] / pivot;
    swapRemove(tRowPos_.data() + tRowStart_[i], rowLen + i, q);
  }
  tLEntries_ = lEnd;
  tLStart_[step + 1] = lEnd;

  // The pivot row's other entries become the U row of this step; each such column is updated.
  int* uPos = tUPos_.data();
  double* uVal = tUVal_.data();
  int uEnd = tUEntries_;
  const int pLen = rowLen[p];
  for (int u = 0; u < pLen; ++u) {
    const int j = tRowPos_[tRowStart_[p] + u];  // row p's block does not move in this loop
    if (j == q) continue;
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
    if (lEnd > lBegin && apj != 0.0) {
      const int original = colLen[j];
      for (int t = 0; t < original; ++t) rowMark[jRow[t]] = t;
      for (int t = lBegin; t < lEnd; ++t) {
        const int i = lRow[t];
        const double delta = lVal[t] * apj;
        if (rowMark[i] >= 0) {
          colVal[colStart[j] + rowMark[i]] -= delta;
        } else {
          int* len = flatColumnSlot(j);
          colRow[colStart[j] + *len] = i;
          colVal[colStart[j] + *len] = -delta;
          ++*len;
          int* rlen = flatRowSlot(i);
          tRowPos_[tRowStart_[i] + *rlen] = j;
          ++*rlen;
        }
      }
      jRow = colRow + colStart[j];  // the block may have moved
      for (int t = 0; t < original; ++t) rowMark[jRow[t]] = -1;
    }
    colBuckets_.remove(j);
    colBuckets_.insert(j, colLen[j]);
  }
  tUEntries_ = uEnd;
  tUStart_[step + 1] = uEnd;

  rowLen[p] = 0;
  rowDone_[p] = 1;
  rowBuckets_.remove(p);
  colLen[q] = 0;
  colDone_[q] = 1;
  colBuckets_.remove(q);
  for (int t = lBegin; t < lEnd; ++t) {
    const int i = lRow[t];
    rowBuckets_.remove(i);
    rowBuckets_.insert(i, rowLen[i]);
  }
}

// flatEliminateStep() for a column singleton: no multipliers, hence no fill and no L rows to
// re-bucket; the same operations in the same order otherwise.
void BasisFactor::flatColumnSingletonStep(int p, int q) {
  int* colStart = tColStart_.data();
  int* colLen = tColLen_.data();
  int* colRow = tColRow_.data();
  double* colVal = tColVal_.data();
  int* rowLen = tRowLen_.data();
  const int pLen = rowLen[p];
  if (static_cast<std::size_t>(tUEntries_ + pLen) > tUPos_.size()) {
    tUPos_.resize(2 * tUPos_.size() + pLen);
    tUVal_.resize(tUPos_.size());
  }
  const int step = tSteps_++;
  tPivotRow_[step] = p;
  tPivotPos_[step] = q;
  tDiag_[step] = colVal[colStart[q]];
  tLStart_[step + 1] = tLEntries_;

  int* uPos = tUPos_.data();
  double* uVal = tUVal_.data();
  int uEnd = tUEntries_;
  const int* pRow = tRowPos_.data() + tRowStart_[p];
  for (int u = 0; u < pLen; ++u) {
    const int j = pRow[u];
    if (j == q) continue;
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
    colBuckets_.remove(j);
    colBuckets_.insert(j, colLen[j]);
  }
  tUEntries_ = uEnd;
  tUStart_[step + 1] = uEnd;

  rowLen[p] = 0;
  rowDone_[p] = 1;
  rowBuckets_.remove(p);
  colLen[q] = 0;
  colDone_[q] = 1;
  colBuckets_.remove(q);
}

// flatEliminateStep() for a row singleton: no U row, hence no fill and no columns to update;
// the same operations in the same order otherwise.
void BasisFactor::flatRowSingletonStep(int p, int q) {
  const int qBegin = tColStart_[q], qLen = tColLen_[q], qEnd = qBegin + qLen;
  if (static_cast<std::size_t>(tLEntries_ + qLen) > tLRow_.size()) {
    tLRow_.resize(2 * tLRow_.size() + qLen);
    tLVal_.resize(tLRow_.size());
  }
  const int* colRow = tColRow_.data();
  const double* colVal = tColVal_.data();
  double pivot = 0.0;
  for (int t = qBegin; t < qEnd; ++t)
    if (colRow[t] == p) pivot = colVal[t];
  const int step = tSteps_++;
  tPivotRow_[step] = p;
  tPivotPos_[step] = q;
  tDiag_[step] = pivot;

  int* lRow = tLRow_.data();
  double* lVal = tLVal_.data();
  int* rowPos = tRowPos_.data();
  const int* rowStart = tRowStart_.data();
  int* rowLen = tRowLen_.data();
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
  tLStart_[step + 1] = lEnd;
  tUStart_[step + 1] = tUEntries_;

  rowLen[p] = 0;
  rowDone_[p] = 1;
  rowBuckets_.remove(p);
  tColLen_[q] = 0;
  colDone_[q] = 1;
  colBuckets_.remove(q);
  for (int t = lBegin; t < lEnd; ++t) {
    const int i = lRow[t];
    rowBuckets_.remove(i);
    rowBuckets_.insert(i, rowLen[i]);
  }
}

void BasisFactor::flatDropColumn(int q) {
  const int qBegin = tColStart_[q], qEnd = qBegin + tColLen_[q];
  for (int t = qBegin; t < qEnd; ++t) {
    const int i = tColRow_[t];
    swapRemove(tRowPos_.data() + tRowStart_[i], &tRowLen_[i], q);
    rowBuckets_.remove(i);
    rowBuckets_.insert(i, tRowLen_[i]);
  }
  tColLen_[q] = 0;
  colDone_[q] = 1;
  colBuckets_.remove(q);
  singularPos_.push_back(q);
}

}  // namespace lp::detail
