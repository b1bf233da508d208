// Internal: lp::detail::BasisState — the simplex basis and the values that go with it: which
// variable is basic at each position, every variable's status, its value x and reduced cost d
// (scaled space, lp/simplex/ScaledLp.h), and what is known about d. Not part of the public API.
//
// Owns the three rules that used to be written out where they were needed:
//   - where a non-basic variable sits (nonbasicValue, placeNonbasic: the status names the bound;
//     a status that no longer fits the bounds is normalised first);
//   - the basis change (replaceBasic: q enters at position r, the leaving variable takes the
//     status and value it leaves at);
//   - the bound flip of a boxed non-basic variable (flipBound).
//
// Invariants: basisPos[basicVar[k]] = k for every filled position k, basisPos[j] = −1 and
// status[j] ≠ kBasic for non-basic j; a non-basic x_j equals nonbasicValue(status_j, bounds_j)
// (the bound flips and placements keep it so); d_j = 0 for basic j once the duals are computed.
#pragma once

#include <cmath>
#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp::detail {

// The value of a non-basic variable with status st on bounds [lo, up]: the bound its status
// names, 0 for a free variable at zero.
inline double nonbasicValue(VarStatus st, double lo, double up) {
  return st == VarStatus::kAtUpper ? up : (st == VarStatus::kAtZero ? 0.0 : lo);
}

// Whether a non-basic status still fits bounds [lo, up], so that only the value needs placing;
// otherwise placeNonbasic normalises the status.
inline bool statusFitsBounds(VarStatus st, double lo, double up) {
  switch (st) {
    case VarStatus::kAtLower: return lo != up && lo != -kInf;
    case VarStatus::kAtUpper: return lo != up && up != kInf;
    case VarStatus::kFixed: return lo == up;
    default: return false;
  }
}

// The status of a variable that leaves the basis at its lower (atLower) or upper bound.
inline VarStatus leavingStatus(double lo, double up, bool atLower) {
  return lo == up ? VarStatus::kFixed : (atLower ? VarStatus::kAtLower : VarStatus::kAtUpper);
}

// The status a variable gets when it becomes non-basic without a preference: fixed when lo = up,
// the bound its cost prefers when boxed, its finite bound when one-sided, at zero when free.
inline VarStatus defaultNonbasicStatus(double lo, double up, double cost) {
  if (lo == up) return VarStatus::kFixed;
  if (std::isfinite(lo) && std::isfinite(up))
    return cost >= 0.0 ? VarStatus::kAtLower : VarStatus::kAtUpper;
  if (std::isfinite(lo)) return VarStatus::kAtLower;
  if (std::isfinite(up)) return VarStatus::kAtUpper;
  return VarStatus::kAtZero;
}

// What is known of the reduced costs d for the held basis and working costs.
enum class DualKnowledge : unsigned char {
  kStale,     // d must be recomputed (new basis, refactorised or repaired basis, basic cost changed)
  kComputed,  // d = c − [A' −I]ᵀy for the held basis; whether it is dual feasible is not known
  kFeasible,  // computed and dual feasible within tolD: the zero-pivot path may skip its O(N) scan
};

struct BasisState {
  std::vector<int> basicVar;      // size m: the variable at each basis position (−1: unfilled)
  std::vector<int> basisPos;      // size N: position of a basic variable, −1 when non-basic
  std::vector<VarStatus> status;  // size N
  std::vector<double> x, d;       // size N: values and reduced costs
  DualKnowledge duals = DualKnowledge::kStale;
  bool coldStart = true;          // the basis is the slack basis and no solve has started from it

  // Non-basic columns whose value may be non-zero (a superset while valid): computePrimal touches
  // only these, so its cost is O(m + their entries) instead of O(n). Rebuilt (in column order)
  // after it is invalidated: pivots and bound flips invalidate it, placements append to it.
  std::vector<int> nonzeroNonbasic;
  std::vector<char> inNonzeroNonbasic;  // size n
  bool nonzeroNonbasicValid = false;

  int numCols = 0;                      // n: the list holds columns only

  void setup(int m, int n);
  bool isBasic(int j) const { return basisPos[j] >= 0; }

  // Places non-basic j on bounds [lo, up] (workCost: its working cost, for a default status):
  // the status is normalised against the bounds when it no longer fits them (which makes the
  // duals' feasibility unknown), then x_j = nonbasicValue(status).
  void placeNonbasic(int j, double lo, double up, double workCost) {
    if (statusFitsBounds(status[j], lo, up)) {  // the per-sample fast path
      x[j] = nonbasicValue(status[j], lo, up);
      noteNonbasicValue(j);
      return;
    }
    normaliseStatus(j, lo, up, workCost);
    x[j] = nonbasicValue(status[j], lo, up);
    noteNonbasicValue(j);
  }
  // Keeps nonzeroNonbasic a superset after x_j (a column or logical) changed.
  void noteNonbasicValue(int j) {
    if (j < numCols && nonzeroNonbasicValid && x[j] != 0.0 && !inNonzeroNonbasic[j]) {
      inNonzeroNonbasic[j] = 1;
      nonzeroNonbasic.push_back(j);
    }
  }

  // The basis change: q (non-basic) becomes basic at position r, and the variable p that was
  // basic there becomes non-basic with status `leaving` and value leavingValue. x_q, d and the
  // nonzero list are the caller's (a pivot invalidates the list, the twin exchange keeps it).
  void replaceBasic(int r, int q, VarStatus leaving, double leavingValue) {
    const int p = basicVar[r];
    basicVar[r] = q;
    basisPos[q] = r;
    basisPos[p] = -1;
    status[q] = VarStatus::kBasic;
    status[p] = leaving;
    x[p] = leavingValue;
  }

  // x_B ← x_B − θ·α along a column α by basis position (a primal step or a bound flip).
  void moveBasics(const SparseVector& alpha, double theta) {
    const int* idx = alpha.index.data();
    const double* val = alpha.value.data();
    const int* bv = basicVar.data();
    double* xs = x.data();
    for (int t = 0; t < alpha.count; ++t) {
      const int k = idx[t];
      xs[bv[k]] -= theta * val[k];
    }
  }

  // Boxed non-basic j at one bound moves to the other (status and value; the caller updates x_B).
  void flipBound(int j, double lo, double up) {
    if (status[j] == VarStatus::kAtLower) {
      status[j] = VarStatus::kAtUpper;
      x[j] = up;
    } else {
      status[j] = VarStatus::kAtLower;
      x[j] = lo;
    }
  }

  // Duals: a change that may make some d_j wrong-signed (a status normalised, tolerances or a
  // non-basic cost changed) leaves them computed but of unknown feasibility.
  void dualsMayBeInfeasible() {
    if (duals == DualKnowledge::kFeasible) duals = DualKnowledge::kComputed;
  }

 private:
  void normaliseStatus(int j, double lo, double up, double workCost);
};

}  // namespace lp::detail
