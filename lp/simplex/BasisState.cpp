#include "lp/simplex/BasisState.h"

namespace lp::detail {

void BasisState::setup(int m, int n) {
  const int N = n + m;
  numCols = n;
  basicVar.assign(m, -1);
  basisPos.assign(N, -1);
  status.assign(N, VarStatus::kAtLower);
  x.assign(N, 0.0);
  d.assign(N, 0.0);
  nonzeroNonbasic.assign(n, 0);  // capacity n, pages touched now (not in a control sample)
  nonzeroNonbasic.clear();
  inNonzeroNonbasic.assign(n, 0);
  nonzeroNonbasicValid = false;
  duals = DualKnowledge::kStale;
  coldStart = true;
}

void BasisState::normaliseStatus(int j, double lower, double upper, double workCost) {
  VarStatus& st = status[j];
  const VarStatus before = st;
  const bool lo = std::isfinite(lower), up = std::isfinite(upper);
  if (lower == upper) st = VarStatus::kFixed;
  else if (st == VarStatus::kFixed)
    st = lo ? VarStatus::kAtLower : (up ? VarStatus::kAtUpper : VarStatus::kAtZero);
  if (st == VarStatus::kAtLower && !lo) st = up ? VarStatus::kAtUpper : VarStatus::kAtZero;
  if (st == VarStatus::kAtUpper && !up) st = lo ? VarStatus::kAtLower : VarStatus::kAtZero;
  if (st == VarStatus::kAtZero && (lo || up)) st = lo ? VarStatus::kAtLower : VarStatus::kAtUpper;
  if (st == VarStatus::kBasic) st = defaultNonbasicStatus(lower, upper, workCost);
  if (st != before) dualsMayBeInfeasible();
}

}  // namespace lp::detail
