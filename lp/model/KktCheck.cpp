#include "lp/model/KktCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace lp {

double KktReport::maxViolation() const {
  return std::max({maxPrimalInfeasibility, maxDualInfeasibility, maxComplementarity});
}

double KktReport::maxViolationByTerms() const {
  return std::max(
      {maxPrimalInfeasibilityByTerms, maxDualInfeasibilityByTerms, maxComplementarityByTerms});
}

std::string KktReport::summary() const {
  std::ostringstream os;
  os << "primal " << maxPrimalInfeasibility << " (index " << worstPrimalIndex << "; by terms "
     << maxPrimalInfeasibilityByTerms << "), dual "
     << maxDualInfeasibility << " (index " << worstDualIndex << "), complementarity "
     << maxComplementarity << " (index " << worstComplementarityIndex << "), d mismatch "
     << reducedCostMismatch << ", Ax mismatch " << rowActivityMismatch << ", objective mismatch "
     << objectiveMismatch << ", duality gap " << dualityGap;
  return os.str();
}

namespace {

// Accumulates the three KKT measures of one variable (column or row activity) with value v,
// bounds [lo, hi], dual value dual (d_j or y_i) and dual scale (1 + |c_j| or 1 + max|c|), in the
// plain scaling and by terms: primalTerms = Σ_j |a_ij x_j| for a row (0 for a column) and
// dualTerms = Σ_i |a_ij y_i| for a column (0 for a row) join the scales of the value and the
// dual (the rounding of A x and of c − Aᵀy is relative to them).
struct Accumulator {
  KktReport& report;
  double dualObjective = 0.0;

  void add(int index, double v, double lo, double hi, double dual, double dualScale,
           double primalTerms, double dualTerms) {
    lo = solverBound(lo);  // bounds as the solvers read them (magnitudes from 1e20 on infinite)
    hi = solverBound(hi);
    // Primal feasibility.
    double primal = 0.0, primalByTerms = 0.0;
    if (v < lo) {
      primal = (lo - v) / (1.0 + std::fabs(lo));
      primalByTerms = (lo - v) / (1.0 + std::fabs(lo) + primalTerms);
    }
    if (v > hi) {
      primal = std::max(primal, (v - hi) / (1.0 + std::fabs(hi)));
      primalByTerms = std::max(primalByTerms, (v - hi) / (1.0 + std::fabs(hi) + primalTerms));
    }
    if (primal > report.maxPrimalInfeasibility) {
      report.maxPrimalInfeasibility = primal;
      report.worstPrimalIndex = index;
    }
    report.maxPrimalInfeasibilityByTerms =
        std::max(report.maxPrimalInfeasibilityByTerms, primalByTerms);
    // Dual feasibility: a positive dual needs a finite lower bound, a negative one an upper bound.
    double wrongSigned = 0.0;
    if (dual > 0.0 && lo == -kInf) wrongSigned = dual;
    if (dual < 0.0 && hi == kInf) wrongSigned = -dual;
    if (wrongSigned / dualScale > report.maxDualInfeasibility) {
      report.maxDualInfeasibility = wrongSigned / dualScale;
      report.worstDualIndex = index;
    }
    report.maxDualInfeasibilityByTerms =
        std::max(report.maxDualInfeasibilityByTerms, wrongSigned / (dualScale + dualTerms));
    // Complementarity: the bound the dual's sign asks for.
    if (dual != 0.0) {
      const double bound = dual > 0.0 ? lo : hi;
      double comp = std::fabs(dual) / dualScale;
      double compByTerms = std::fabs(dual) / (dualScale + dualTerms);
      if (std::isfinite(bound)) {
        comp = std::min(comp, std::fabs(v - bound) / (1.0 + std::fabs(bound)));
        compByTerms =
            std::min(compByTerms, std::fabs(v - bound) / (1.0 + std::fabs(bound) + primalTerms));
      }
      if (comp > report.maxComplementarity) {
        report.maxComplementarity = comp;
        report.worstComplementarityIndex = index;
      }
      report.maxComplementarityByTerms = std::max(report.maxComplementarityByTerms, compByTerms);
      dualObjective += dual * (std::isfinite(bound) ? bound : v);
    }
  }
};

}  // namespace

KktReport checkKkt(const Model& model, const Result& result) {
  const int m = model.numRows(), n = model.numCols();
  if (static_cast<int>(result.x.size()) != n)
    throw std::invalid_argument("lp::checkKkt: result.x has " + std::to_string(result.x.size()) +
                                " entries, expected " + std::to_string(n) + " (one per column)");
  if (static_cast<int>(result.rowDual.size()) != m)
    throw std::invalid_argument("lp::checkKkt: result.rowDual has " +
                                std::to_string(result.rowDual.size()) + " entries, expected " +
                                std::to_string(m) + " (one per row)");
  const bool haveD = !result.reducedCost.empty();
  const bool haveAx = !result.rowActivity.empty();
  if (haveD && static_cast<int>(result.reducedCost.size()) != n)
    throw std::invalid_argument("lp::checkKkt: result.reducedCost has the wrong length");
  if (haveAx && static_cast<int>(result.rowActivity.size()) != m)
    throw std::invalid_argument("lp::checkKkt: result.rowActivity has the wrong length");

  KktReport report;
  Accumulator acc{report};
  const SparseMatrix& A = model.A;
  std::vector<double> ax(m, 0.0), terms(m, 0.0);  // A x and Σ_j |a_ij x_j| per row
  double maxCost = 0.0, primalObjective = model.objectiveOffset;
  for (int j = 0; j < n; ++j) {
    maxCost = std::max(maxCost, std::fabs(model.cost[j]));
    primalObjective += model.cost[j] * result.x[j];
  }
  for (int j = 0; j < n; ++j) {
    double d = model.cost[j], dualTerms = 0.0;  // d_j = c_j − a_jᵀy and Σ_i |a_ij y_i|
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p) {
      ax[A.rowIndex[p]] += A.value[p] * result.x[j];
      terms[A.rowIndex[p]] += std::fabs(A.value[p] * result.x[j]);
      d -= A.value[p] * result.rowDual[A.rowIndex[p]];
      dualTerms += std::fabs(A.value[p] * result.rowDual[A.rowIndex[p]]);
    }
    const double scale = 1.0 + std::fabs(model.cost[j]);
    if (haveD)
      report.reducedCostMismatch =
          std::max(report.reducedCostMismatch, std::fabs(result.reducedCost[j] - d) / scale);
    acc.add(j, result.x[j], model.colLower[j], model.colUpper[j], d, scale, 0.0, dualTerms);
  }
  for (int i = 0; i < m; ++i) {
    if (haveAx)
      report.rowActivityMismatch = std::max(
          report.rowActivityMismatch, std::fabs(result.rowActivity[i] - ax[i]) / (1.0 + std::fabs(ax[i])));
    acc.add(n + i, ax[i], model.rowLower[i], model.rowUpper[i], result.rowDual[i], 1.0 + maxCost,
            terms[i], 0.0);
  }
  report.objectiveMismatch =
      std::fabs(result.objective - primalObjective) / (1.0 + std::fabs(primalObjective));
  const double dualObjective = acc.dualObjective + model.objectiveOffset;
  report.dualityGap =
      std::fabs(primalObjective - dualObjective) / (1.0 + std::fabs(primalObjective));
  return report;
}

}  // namespace lp
