#include "lp/simplex/DualRatioTest.h"

#include <algorithm>
#include <cmath>

#include "lp/simplex/SimplexConstants.h"

namespace lp::detail {

void DualRatioTest::setup(int N) {
  candidate_.assign(N, 0);
  ratio_.assign(N, 0.0);
  harris_.assign(N, 0.0);
  absAlpha_.assign(N, 0.0);
  flips_.assign(N, 0);
  numFlips_ = 0;
}

int DualRatioTest::chooseColumn(const PivotRow& row, const BasisState& basis, const ScaledLp& lp,
                                double sign, double slope, double slopeTol) {
  // Passing a group of breakpoints is worth it only while the leaving variable stays infeasible
  // beyond its tolerance afterwards; otherwise (also when the remainder is rounding noise, as on a
  // feasible set that is a single vertex) one of the group enters.
  // Through local pointers: the candidate stores may alias the vectors' data pointers as far as
  // the compiler knows, which it reloaded for every entry (issue 20: chooseColumn 2.97 k ->
  // 2.67 k instructions a pivot, bench/profile_horizon pivot1, mass-offset H = 50). The same
  // operations.
  int nc = 0;
  {
    const int* basisPos = basis.basisPos.data();
    const double* value = row.value.data();
    const VarStatus* status = basis.status.data();
    const double* d = basis.d.data();
    const double* tolD = lp.tolD.data();
    int* candidate = candidate_.data();
    double* absAlpha = absAlpha_.data();
    double* ratio = ratio_.data();
    double* harris = harris_.data();
    for (const int j : row.list) {
      if (basisPos[j] >= 0) continue;
      const double a = value[j];
      const double absA = std::fabs(a);
      if (absA < kPivotTolerance) continue;
      double dfeas;
      if (!enteringSlack(status[j], d[j], sign * a, &dfeas)) continue;
      candidate[nc] = j;
      absAlpha[nc] = absA;
      ratio[nc] = std::max(dfeas, 0.0) / absA;
      harris[nc] = (dfeas + kHarrisFraction * tolD[j]) / absA;
      ++nc;
    }
  }
  numFlips_ = 0;
  while (nc > 0) {
    double thetaMax = kInf;
    for (int k = 0; k < nc; ++k) thetaMax = std::min(thetaMax, harris_[k]);
    double sumRange = 0.0, bestAbs = -1.0;
    bool allBoxed = true;
    int best = -1;
    for (int k = 0; k < nc; ++k) {
      if (ratio_[k] > thetaMax) continue;
      const int j = candidate_[k];
      const double range = lp.upper[j] - lp.lower[j];
      if (!std::isfinite(range) || basis.status[j] == VarStatus::kAtZero) allBoxed = false;
      else sumRange += absAlpha_[k] * range;
      if (absAlpha_[k] > bestAbs) {
        bestAbs = absAlpha_[k];
        best = k;
      }
    }
    if (best < 0) break;  // cannot happen: the Harris minimiser is in the group
    if (allBoxed && slope - sumRange > slopeTol) {
      // Passing all these breakpoints still improves the dual objective: flip them.
      int kept = 0;
      for (int k = 0; k < nc; ++k) {
        if (ratio_[k] <= thetaMax) {
          flips_[numFlips_++] = candidate_[k];
        } else {
          candidate_[kept] = candidate_[k];
          absAlpha_[kept] = absAlpha_[k];
          ratio_[kept] = ratio_[k];
          harris_[kept] = harris_[k];
          ++kept;
        }
      }
      nc = kept;
      slope -= sumRange;
      continue;
    }
    return candidate_[best];
  }
  return -1;
}

double DualRatioTest::rowChangeBound(const PivotRow& row, const BasisState& basis,
                                     const ScaledLp& lp, double sign) {
  double total = 0.0;
  for (int j : row.list) {
    if (basis.isBasic(j)) continue;
    const double a = row.value[j];
    if (std::fabs(a) <= kZeroEntry) continue;
    const double sa = sign * a;
    const double range = lp.upper[j] - lp.lower[j];
    switch (basis.status[j]) {
      case VarStatus::kAtLower:
        if (sa < 0.0) total += std::fabs(a) * range;
        break;
      case VarStatus::kAtUpper:
        if (sa > 0.0) total += std::fabs(a) * range;
        break;
      case VarStatus::kAtZero:
        return kInf;
      default:
        break;
    }
    if (!std::isfinite(total)) return kInf;
  }
  return total;
}

}  // namespace lp::detail
