// lp::detail::BasisFactor: the numeric replay of a factorisation (BasisFactor.h, setReplay).
//
// Why: on arm-wall the linearised wall rows change coefficients of basic error columns in rows
// whose logical is non-basic (lp/tracking/HorizonLp.h), which invalidates the LU, and the next
// solve refactorises the same basis: the same columns, the same pattern, new values. The full
// factorize spends most of its instructions on choosing the pivots (bucket lists, singleton
// searches, the Markowitz search, the entry bookkeeping of the active submatrix); with the
// choices known, the arithmetic alone is a short straight-line program.
//
// Exactness: the flat elimination (BasisFactorize.cpp) is a function of the pattern of B and of
// a few value-dependent tests: explicit zeros dropped at the load, a column singleton below
// kSingularTolerance, the threshold test of each row singleton tried, each Markowitz candidate
// column's colMax test and its set of entries passing the threshold (the costs compared are
// structural), and U entries that are exactly zero (no update of their column). If every one of
// these comes out as in the recorded run, the full factorize would take the same steps in the
// same order, so its arithmetic is the program's: each entry of the active submatrix receives
// the same updates (a - l*u per step, one per step, in step order; fill starts as -(l*u)), and
// the L, U and diagonal values are the same bits. The program evaluates every such test on the
// values it computes, in step order, and gives up at the first difference (factorize() then runs
// the full elimination). A test whose column holds a NaN gives up too (std::max is not
// symmetric in a NaN, and the program's entry order is not the elimination's).
//
// Limits: no program for a rank-deficient factor, a factor from the reference path (fill outgrew
// the flat arrays) or m > kWorstCaseRows (the slot map is m × m ints: 490 KB at m = 350, set up
// in setup()). The U-zero check (an exactly zero U entry skips its column's update) is needed in
// principle but the property tests never reached a case that only it decides (removing it left
// both replay tests green; removing the row-singleton or the Markowitz threshold check fails them).
//
// Measured (callgrind, `lpctl arm-wall --duration 1`, 1,000 samples, 641 factorisations; the
// same binary with the replay switched off: 750.5 M instructions in all, factorize 164.3 M):
// - First version, the program built after a second full factorize of the same basis, each
//   test's column found by a scan over m rows: 1.0 M instructions per build (86 builds), 762.8 M
//   in all: worse than no replay. Per-column active lists and each repeated test on an unchanged
//   column emitted once (a rejected row singleton is retried at every step; the program had
//   ~650 tests per factor, now ~130): 184 k per build, 688.9 M.
// - Kept: the program built from the factor held when the basis is refactorised again (its log
//   and its L/U pattern; the simulated structure is checked against it step by step, so a
//   pattern change of A since then fails the build), instead of after a second full factorize:
//   671.3 M (476 replays, 165 full, 86 builds); factorize 85.0 M.
// - Neutral, kept for simplicity: a column singleton's tolerance test folded into a check of
//   every pivot, and the load over the structural columns only (logical slots written once):
//   61.5 k -> 60.0 k per replay. Per replay now (m = 350): ~850 loaded entries (~20 k
//   instructions with the pattern check), ~130 tests over ~480 slots (~16 k), 350 steps with
//   ~320 L and ~285 U entries and ~50 updates (~18 k).
// - Kept (issue 20, replaytrim): a pattern stamp (ColumnView::patternStamp, drawn by
//   ScaledLp::load; A's pattern is fixed between loads, setCoefficient only finds entries). With
//   the build's stamp the load is one gather in slot order (pLoadPos_) plus a zero check of every
//   value (and of the recorded explicit zeros), no per-column bounds or row check. Callgrind
//   `lpctl arm-wall --duration 2` (1,368 replays, 152 builds): replayNumerics 72.9 M -> 64.1 M
//   (53.3 k -> 46.8 k per replay), buildReplay 27.4 M -> 28.2 M (the position list), the run
//   1,169.4 M -> 1,161.7 M; then 1 / pivot stored in the step loop instead of a second loop over
//   m: 62.7 M (45.8 k per replay). A first cut kept the per-column loop and dropped only the
//   row check (a column holds ~3.4 entries, ~240 columns per replay): 72.0 M, the loop's
//   overhead dominates.
// - Counted (issue 20, wallloop; `lpctl arm-wall`, 6,283 samples, the basis of every factorize()
//   keyed by its basicVar): 2,179 factorisations of 395 distinct bases, 1,783 replays, 206
//   builds, 396 full. Every program is replayed at once (it is built at its basis's second
//   factorisation, before that replay), so no build is wasted; 99 bases are factorised exactly
//   twice (build ~183 k + replay ~45 k against ~240 k for a second full factorize), 71 three
//   times, 190 once (no build). Of the 396 full factorisations only 1 is of a basis seen before
//   (12 factorisations earlier): a cache of programs for several bases would replay nothing more.
// - Not tried: a row-eta record of the changed wall rows instead (idea 3 of the task): one
//   btranSparse costs ~13 k instructions at m = 350 (ftran 22 k), so a replay costs about four
//   btrans, before the row etas' cost in every later solve.
#include <algorithm>
#include <atomic>
#include <cmath>

#include "lp/factor/BasisFactor.h"
#include "lp/factor/FactorLoops.h"

namespace lp::detail {

std::uint64_t nextPatternStamp() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

void BasisFactor::setupReplay(std::size_t entries) {
  const std::size_t m = static_cast<std::size_t>(m_);
  replayValid_ = false;
  lastBasisSet_ = false;
  lastBasis_.assign(m, -1);
  // Per factorisation at most 8 row-singleton tries and 4 Markowitz columns per step.
  const std::size_t events = 12 * m + 16;
  for (auto* v : {&logStep_, &logP_, &logQ_, &logOutcome_}) v->assign(events, 0);
  logRows_.assign(4 * entries + 4 * m + 16, 0);
  logOk_ = logForFactor_ = false;
  if (m_ > kWorstCaseRows) {
    slotMap_.clear();
    return;
  }
  slotMap_.assign(m * m, -1);
  for (auto* v : {&pLoadVar_, &pLoadBegin_, &pLoadEnd_, &pResetSlots_}) reserveTouched(*v, m);
  reserveTouched(pLoadPos_, entries + m);
  reserveTouched(pLoadZeroPos_, entries + m);
  reserveTouched(pLoadRow_, entries + m);
  pTestStart_.assign(m + 1, 0);
  pDiagSlot_.assign(m, 0);
  for (auto* v : {&pTestKind_, &pTestP_, &pTestExpect_}) reserveTouched(*v, events + m);
  reserveTouched(pTestSlotStart_, events + m + 1);
  reserveTouched(pTestSlots_, 8 * entries + 8 * m);
  reserveTouched(pTestFlags_, 8 * entries + 8 * m);
  for (auto* v : {&pLSlot_, &pUSlot_, &pUcIndex_, &pUpd_, &pUpdL_}) reserveTouched(*v, 2 * entries + m);
  reserveTouched(pUpdStart_, 2 * entries + m + 1);
  reserveTouched(replayVal_, 2 * entries + m);
}

bool BasisFactor::buildReplay(const ColumnView& A, const int* basicVar) {
  const int m = m_;
  int* map = slotMap_.data();
  // Active entries per column and row of the simulated elimination (scratch: rowMark_ is all -1
  // between calls and is restored; tColLen_/tRowLen_ are free after flatEliminate).
  int* colCount = tColLen_.data();
  int* rowCount = tRowLen_.data();
  for (int i = 0; i < m; ++i) colCount[i] = rowCount[i] = 0;
  int slots = 0;
  bool ok = true;

  // The load, as flatEliminate does it: the structural entries get slots 0.. in position order
  // (the replay loads them in that order), then each logical its slot.
  pLoadRow_.clear();
  pLoadVar_.clear();
  pLoadBegin_.clear();
  pLoadEnd_.clear();
  pLoadPos_.clear();
  pLoadZeroPos_.clear();
  pPatternStamp_ = A.patternStamp;
  for (int k = 0; k < m; ++k) {
    const int var = basicVar[k];
    if (var < 0 || var >= A.numCols) continue;
    pLoadVar_.push_back(var);
    pLoadBegin_.push_back(A.colStart[var]);
    pLoadEnd_.push_back(A.colStart[var + 1]);
    for (int p = A.colStart[var]; p < A.colStart[var + 1]; ++p) {
      const int i = A.rowIndex[p];
      if (A.value[p] == 0.0) {
        pLoadRow_.push_back(~i);
        pLoadZeroPos_.push_back(p);
        continue;
      }
      pLoadRow_.push_back(i);
      pLoadPos_.push_back(p);
      if (map[k * m + i] >= 0) ok = false;  // a repeated row: not what flatEliminate assumes
      map[k * m + i] = slots++;
      ++colCount[k];
      ++rowCount[i];
    }
  }
  const int structuralSlots = slots;
  for (int k = 0; k < m; ++k) {
    const int var = basicVar[k];
    if (var < A.numCols) continue;
    const int i = var - A.numCols;
    map[k * m + i] = slots++;
    ++colCount[k];
    ++rowCount[i];
  }
  const int logicalEnd = slots;

  // The active rows of each column (colRows_, free outside the reference path; any order:
  // colMax does not depend on it without NaNs) and a version per column, bumped whenever the
  // column loses an entry or gets an update: a test repeated on an unchanged column (a rejected
  // row singleton is tried again at every step until its column changes) sees the same values
  // and gives the same outcome, so it is emitted once.
  int* rowMark = rowMark_.data();
  int* version = tRowCap_.data();    // scratch (size m)
  int* testedAt = tColStart_.data();  // version of the column's last emitted test, or -1
  int* testedP = tRowStart_.data();   // and its p (-1: a Markowitz candidate)
  for (int j = 0; j < m; ++j) {
    version[j] = 0;
    testedAt[j] = -1;
    colRows_[j].clear();
  }
  for (int j = 0; j < m; ++j) {
    const int* col = map + static_cast<std::size_t>(j) * m;
    const int var = basicVar[j];
    if (var >= 0 && var < A.numCols) {
      for (int p = A.colStart[var]; p < A.colStart[var + 1]; ++p)
        if (A.value[p] != 0.0 && col[A.rowIndex[p]] >= 0) colRows_[j].push_back(A.rowIndex[p]);
    } else {
      colRows_[j].push_back(var - A.numCols);
    }
  }
  // Each active slot of column q, flagged when its row is marked in rowMark_ (a Markowitz
  // candidate's passing rows).
  auto columnSlots = [&](int q) {
    const int* col = map + static_cast<std::size_t>(q) * m;
    for (int i : colRows_[q]) {
      pTestSlots_.push_back(col[i]);
      pTestFlags_.push_back(rowMark[i] >= 0 ? 1 : 0);
    }
  };
  auto removeRow = [&](int j, int i) {
    auto& rows = colRows_[j];
    auto it = std::find(rows.begin(), rows.end(), i);
    if (it != rows.end()) {
      *it = rows.back();
      rows.pop_back();
    }
  };

  int* ucFill = tColCap_.data();  // scratch: the next uc entry of each step (finishFactor's fill)
  for (int k = 0; k < m; ++k) ucFill[k] = ucStart_[k];
  pTestKind_.clear();
  pTestP_.clear();
  pTestExpect_.clear();
  pTestSlotStart_.assign(1, 0);
  pTestSlots_.clear();
  pTestFlags_.clear();
  pLSlot_.resize(lRow_.size());
  pUSlot_.resize(urPos_.size());
  pUcIndex_.resize(urPos_.size());
  pUpdStart_.resize(urPos_.size() + 1);
  pUpdStart_[0] = 0;
  pUpd_.clear();
  pUpdL_.clear();
  int event = 0;
  for (int k = 0; k < m && ok; ++k) {
    pTestStart_[k] = static_cast<int>(pTestKind_.size());
    for (; event < logCount_ && logStep_[event] == k; ++event) {
      const int q = logQ_[event];
      if (testedAt[q] == version[q] && testedP[q] == logP_[event]) continue;  // seen as it is
      testedAt[q] = version[q];
      testedP[q] = logP_[event];
      if (logP_[event] >= 0) {
        columnSlots(q);
        const int slot = map[q * m + logP_[event]];
        if (slot < 0) ok = false;
        pTestKind_.push_back(1);
        pTestP_.push_back(slot);
        pTestExpect_.push_back(logOutcome_[event]);
      } else {
        // The rows that passed the threshold (up to the next Markowitz event's), marked.
        int next = event + 1;
        while (next < logCount_ && logP_[next] >= 0) ++next;
        const int rowsBegin = logOutcome_[event];
        const int rowsEnd = next < logCount_ ? logOutcome_[next] : logRowCount_;
        for (int t = rowsBegin; t < rowsEnd; ++t) rowMark[logRows_[t]] = 1;
        columnSlots(q);
        for (int t = rowsBegin; t < rowsEnd; ++t) rowMark[logRows_[t]] = -1;
        pTestKind_.push_back(2);
        pTestP_.push_back(-1);
        pTestExpect_.push_back(0);
      }
      pTestSlotStart_.push_back(static_cast<int>(pTestSlots_.size()));
    }
    const int p = pivotRow_[k], q = pivotPos_[k];
    const int diagSlot = map[q * m + p];
    if (diagSlot < 0) {
      ok = false;
      break;
    }
    pDiagSlot_[k] = diagSlot;
    const int lBegin = lStart_[k], lEnd = lStart_[k + 1];
    const int uBegin = urStart_[k], uEnd = urStart_[k + 1];
    if (colCount[q] != 1 + (lEnd - lBegin) || rowCount[p] != 1 + (uEnd - uBegin)) {
      ok = false;
      break;
    }
    for (int t = lBegin; t < lEnd; ++t) {
      const int slot = map[q * m + lRow_[t]];
      if (slot < 0) ok = false;
      pLSlot_[t] = slot;
    }
    for (int u = uBegin; u < uEnd && ok; ++u) {
      const int j = urPos_[u];
      const int slot = map[j * m + p];
      if (slot < 0 || posStep_[j] < 0) {
        ok = false;
        break;
      }
      pUSlot_[u] = slot;
      pUcIndex_[u] = ucFill[posStep_[j]]++;
      if (lEnd > lBegin && urVal_[u] != 0.0) {
        for (int t = lBegin; t < lEnd; ++t) {
          const int i = lRow_[t];
          int& target = map[j * m + i];
          if (target >= 0) {
            pUpd_.push_back(target);
          } else {
            target = slots++;
            ++colCount[j];
            ++rowCount[i];
            colRows_[j].push_back(i);
            pUpd_.push_back(~target);
          }
          pUpdL_.push_back(t);
        }
      }
      pUpdStart_[u + 1] = static_cast<int>(pUpd_.size());
    }
    if (!ok) break;
    // Step k done: column q and row p leave the active submatrix.
    map[q * m + p] = -1;
    for (int t = lBegin; t < lEnd; ++t) {
      map[q * m + lRow_[t]] = -1;
      --rowCount[lRow_[t]];
    }
    for (int u = uBegin; u < uEnd; ++u) {
      const int j = urPos_[u];
      map[j * m + p] = -1;
      --colCount[j];
      removeRow(j, p);
      ++version[j];
    }
    colCount[q] = rowCount[p] = 0;
  }
  pTestStart_[m] = static_cast<int>(pTestKind_.size());
  if (ok && event != logCount_) ok = false;
  if (!ok) {
    std::fill(slotMap_.begin(), slotMap_.end(), -1);
    return false;
  }
  numSlots_ = slots;
  // The logicals' slots hold -1 from now on; those that receive updates are reset by each replay.
  replayVal_.resize(slots);
  for (int t = structuralSlots; t < logicalEnd; ++t) replayVal_[t] = -1.0;
  pResetSlots_.clear();
  for (int target : pUpd_)
    if (target >= structuralSlots && target < logicalEnd) pResetSlots_.push_back(target);
  std::sort(pResetSlots_.begin(), pResetSlots_.end());
  pResetSlots_.erase(std::unique(pResetSlots_.begin(), pResetSlots_.end()), pResetSlots_.end());
  return true;
}

bool BasisFactor::replayNumerics(const ColumnView& A) {
  const int m = m_;
  ++reachEpoch_;  // (the pattern stays; invalidated anyway, as after any factorisation)
  double* val = replayVal_.data();
  // The load: the pattern (rows and explicit zeros) must be the recorded one.
  {
    const int* aStart = A.colStart;
    const int* aRow = A.rowIndex;
    const double* aVal = A.value;
    const int* loadRow = pLoadRow_.data();
    const int* loadVar = pLoadVar_.data();
    const int* loadBegin = pLoadBegin_.data();
    const int* loadEnd = pLoadEnd_.data();
    // The same non-zero stamp as at the build: the same colStart/rowIndex, so only the values'
    // zero pattern can differ: a gather in slot order (no per-column loop, no row check) that
    // gives up if a recorded non-zero is now zero or a recorded zero is not (NaN included).
    if (A.patternStamp != 0 && A.patternStamp == pPatternStamp_) {
      const int* pos = pLoadPos_.data();
      const int structural = static_cast<int>(pLoadPos_.size());
      bool anyZero = false;
      for (int t = 0; t < structural; ++t) {
        const double a = aVal[pos[t]];
        anyZero |= a == 0.0;
        val[t] = a;
      }
      for (int p : pLoadZeroPos_) anyZero |= !(aVal[p] == 0.0);
      if (anyZero) return false;
    } else {
      const int columns = static_cast<int>(pLoadVar_.size());
      int s = 0;
      for (int c = 0; c < columns; ++c) {
        const int var = loadVar[c], begin = loadBegin[c], end = loadEnd[c];
        if (aStart[var] != begin || aStart[var + 1] != end) return false;
        const int* expect = loadRow - begin;
        for (int p = begin; p < end; ++p) {
          const double a = aVal[p];
          const bool zero = a == 0.0;
          if ((zero ? ~aRow[p] : aRow[p]) != expect[p]) return false;
          if (!zero) val[s++] = a;  // (an unconditional store would hit the logicals' first slot)
        }
        loadRow += end - begin;
      }
    }
    for (int t : pResetSlots_) val[t] = -1.0;
  }
  const int* testStart = pTestStart_.data();
  const int* testKind = pTestKind_.data();
  const int* testP = pTestP_.data();
  const int* testExpect = pTestExpect_.data();
  const int* testSlotStart = pTestSlotStart_.data();
  const int* testSlots = pTestSlots_.data();
  const char* testFlags = pTestFlags_.data();
  const int* diagSlot = pDiagSlot_.data();
  const int* lStart = lStart_.data();
  const int* lSlot = pLSlot_.data();
  const int* uStart = urStart_.data();
  const int* uSlot = pUSlot_.data();
  const int* ucIndex = pUcIndex_.data();
  const int* updStart = pUpdStart_.data();
  const int* upd = pUpd_.data();
  const int* updL = pUpdL_.data();
  double* diag = diag_.data();
  // finishFactor's 1 / diag, written in the step loop (a failed replay's partial write is
  // overwritten by the full factorize that follows).
  double* invDiag = invDiag_.data();
  double* lVal = lVal_.data();
  double* urVal = urVal_.data();
  double* ucVal = ucVal_.data();
  for (int k = 0; k < m; ++k) {
    for (int e = testStart[k]; e < testStart[k + 1]; ++e) {
      const int kind = testKind[e];
      double colMax = 0.0;
      for (int t = testSlotStart[e]; t < testSlotStart[e + 1]; ++t) {
        const double v = val[testSlots[t]];
        if (v != v) return false;  // NaN
        colMax = std::max(colMax, std::fabs(v));
      }
      if (kind == 1) {
        const double apq = val[testP[e]];
        const bool accept =
            std::fabs(apq) >= kSingularTolerance && std::fabs(apq) >= kMarkowitzThreshold * colMax;
        if (accept != (testExpect[e] != 0)) return false;
      } else {
        if (colMax < kSingularTolerance) return false;
        for (int t = testSlotStart[e]; t < testSlotStart[e + 1]; ++t) {
          const bool pass = !(std::fabs(val[testSlots[t]]) < kMarkowitzThreshold * colMax);
          if (pass != (testFlags[t] != 0)) return false;
        }
      }
    }
    // A column singleton's test (below kSingularTolerance: dropped), applied to every pivot:
    // row singletons and Markowitz pivots passed their own tests above, so this only gives up
    // on a Markowitz pivot in [0.1, 1) · kSingularTolerance that the full factorize would take.
    const double pivot = val[diagSlot[k]];
    if (std::fabs(pivot) < kSingularTolerance) return false;
    diag[k] = pivot;
    invDiag[k] = 1.0 / pivot;
    for (int t = lStart[k]; t < lStart[k + 1]; ++t) lVal[t] = val[lSlot[t]] / pivot;
    const bool hasL = lStart[k + 1] > lStart[k];
    for (int u = uStart[k]; u < uStart[k + 1]; ++u) {
      const double apj = val[uSlot[u]];
      urVal[u] = apj;
      ucVal[ucIndex[u]] = apj;
      if (!hasL) continue;
      const int b = updStart[u], e = updStart[u + 1];
      if ((apj != 0.0) != (e > b)) return false;
      for (int t = b; t < e; ++t) {
        const double delta = lVal[updL[t]] * apj;
        const int target = upd[t];
        if (target >= 0) val[target] -= delta;
        else val[~target] = -delta;
      }
    }
  }
  return true;
}

}  // namespace lp::detail
