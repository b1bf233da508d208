// diag_horizon_basis — issue 20 diagnostic, not a timing: records a scenario's horizon trace as
// bench_horizon does (app::recordStudyTrace) and replays it through one lp::HorizonLp with the
// in-house simplex (the same pivots as bench_horizon's replay: an extra zero-pivot solve() per
// sample reads the basis). Per sample with pivots in [DIAG_FROM, DIAG_TO] it prints which
// variables left and entered the basis, decoded by stage j (e(j) is x̂(j)), e±/u/d and state or
// input, and a SUMMARY line of pivot and refactorisation counts with a deterministic cost proxy
// (5 µs per pivot + 10 µs per refactorisation: p99 and max). The findings are in
// lp/tracking/HorizonLp.h ("Pivot bursts at Δt_pred > dt").
// Env:
//   DIAG_CASE=scenario:H (default mass-offset:50), DIAG_SAMPLES=S (2000), DIAG_FROM, DIAG_TO,
//   DIAG_DTPRED (s: --prediction-dt)
//   DIAG_GLPK=1        a GLPK HorizonLp beside it: its J and max |u(0) − u_GLPK(0)| per sample
//   DIAG_TIES=1        per pivoting sample, GLPK's optimum without the tie-break and with u(0)
//                      fixed at its upper bound (are the optima tied?)
//   DIAG_PLAN_FROM/_TO/_LEN  print the planned u(j) and errors e(j) of those samples
//   DIAG_COLDCHECK=k   samples 0..k: the same LP solved cold by GLPK, CLP and the simplex, with
//                      lp::checkKkt of each answer
//   DIAG_P=Δt_pred/dt  the period for the anticipation experiments:
//   DIAG_ANTICIPATE=T  set the held basis with the basis change of sample k − P replayed one stage
//                      earlier when it differs in >= T basic positions (DIAG_MAXDIST, DIAG_MAXCONF
//                      limit it; DIAG_FULL=1 shifts the whole basis of k − P instead; DIAG_ORACLE=1
//                      keeps it only when a probe solve says it starts primal feasible)
//   DIAG_U_OUT=file    the returned u(0) per sample
//   DIAG_DISTANCE=1    per pivoting sample: its pivots against the basis distance (the number of
//                      basis positions whose variable differs between the start basis and the
//                      optimal basis it ends on, |B_end \ B_start|: a lower bound on the pivots of
//                      any simplex path from that start), its bound flips and non-basic status
//                      changes, the primal/dual split, and the variables that entered and left
//                      again (or left and came back); a DISTANCE summary over all pivoting samples,
//                      the p99 set (the 1 % with most pivots, ties by refactorisations) and the
//                      bursts (>= 8 pivots). Needs the pivot log (lp::Simplex::setPivotLog).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "app/control/HorizonTrace.h"
#include "app/run/ClosedLoop.h"
#include "app/studies/RuntimeStudy.h"
#include "lp/model/KktCheck.h"
#include "lp/reference/ReferenceSolvers.h"
#include "lp/simplex/Simplex.h"
#include "lp/tracking/HorizonLayout.h"
#include "lp/tracking/HorizonLp.h"

namespace {
std::string colName(const lp::detail::HorizonLayout& L, int c) {
  char b[64];
  if (c < L.eMinus) std::snprintf(b, sizeof b, "e+(j%d,x%d)", (c - L.ePlus) % L.H + 1, (c - L.ePlus) / L.H);
  else if (c < L.u) std::snprintf(b, sizeof b, "e-(j%d,x%d)", (c - L.eMinus) % L.H + 1, (c - L.eMinus) / L.H);
  else if (c < L.uMinus) std::snprintf(b, sizeof b, "u%s(j%d,l%d)", (c - L.u) / L.r < L.splitSteps ? "+" : "", (c - L.u) / L.r, (c - L.u) % L.r);
  else if (c < L.dPlus) std::snprintf(b, sizeof b, "u-(j%d,l%d)", (c - L.uMinus) / L.r, (c - L.uMinus) % L.r);
  else if (c < L.dMinus) std::snprintf(b, sizeof b, "d+(j%d,l%d)", (c - L.dPlus) / L.r, (c - L.dPlus) % L.r);
  else if (c < L.vPlus) std::snprintf(b, sizeof b, "d-(j%d,l%d)", (c - L.dMinus) / L.r, (c - L.dMinus) % L.r);
  else if (c < L.vMinus) std::snprintf(b, sizeof b, "v+(%d)", c - L.vPlus);
  else if (c < L.s) std::snprintf(b, sizeof b, "v-(%d)", c - L.vMinus);
  else std::snprintf(b, sizeof b, "s(%d)", c - L.s);
  return b;
}
std::string rowName(const lp::detail::HorizonLayout& L, int i) {
  char b[64];
  if (i < L.rateRow) std::snprintf(b, sizeof b, "dyn(j%d,x%d)", (i - L.dyn) / L.n + 1, (i - L.dyn) % L.n);
  else if (i < L.inputRow) std::snprintf(b, sizeof b, "rate(j%d,l%d)", (i - L.rateRow) / L.r, (i - L.rateRow) % L.r);
  else if (i < L.softRow) std::snprintf(b, sizeof b, "in(j%d,l%d)", (i - L.inputRow) / L.r, (i - L.inputRow) % L.r);
  else if (i < L.gRow) std::snprintf(b, sizeof b, "soft(j%d,b%d)", (i - L.softRow) / L.nb + 1, (i - L.softRow) % L.nb);
  else std::snprintf(b, sizeof b, "G(j%d,g%d)", (i - L.gRow) / L.mG + 1, (i - L.gRow) % L.mG);
  return b;
}
// The same variable one stage earlier (-1 at stage 0); N-index (columns, then rows).
int shiftDown(const lp::detail::HorizonLayout& L, int v) {
  if (v >= L.numCols) {
    const int i = v - L.numCols;
    if (i < L.rateRow) return i - L.dyn >= L.n ? v - L.n : -1;
    if (i < L.inputRow) return i - L.rateRow >= L.r ? v - L.r : -1;
    if (i < L.softRow) return i - L.inputRow >= L.r ? v - L.r : -1;
    if (i < L.gRow) return i - L.softRow >= L.nb ? v - L.nb : -1;
    return i - L.gRow >= L.mG ? v - L.mG : -1;
  }
  if (v < L.u) {
    const int k = v - (v < L.eMinus ? L.ePlus : L.eMinus);
    return k % L.H == 0 ? -1 : v - 1;
  }
  if (v < L.uMinus) return v - L.u >= L.r ? v - L.r : -1;
  if (v < L.dPlus) return v - L.uMinus >= L.r ? v - L.r : -1;
  if (v < L.dMinus) return v - L.dPlus >= L.r ? v - L.r : -1;
  if (v < L.vPlus) return v - L.dMinus >= L.r ? v - L.r : -1;
  return -1;  // v, s: not mapped in the diagnostic
}
const char* st(lp::VarStatus s) {
  switch (s) {
    case lp::VarStatus::kBasic: return "B";
    case lp::VarStatus::kAtLower: return "L";
    case lp::VarStatus::kAtUpper: return "U";
    case lp::VarStatus::kAtZero: return "Z";
    case lp::VarStatus::kFixed: return "F";
  }
  return "?";
}
}  // namespace

int main() {
  lp::registerReferenceSolvers();
  std::string cs = std::getenv("DIAG_CASE") ? std::getenv("DIAG_CASE") : "mass-offset:50";
  const int S = std::getenv("DIAG_SAMPLES") ? std::atoi(std::getenv("DIAG_SAMPLES")) : 2000;
  const int from = std::getenv("DIAG_FROM") ? std::atoi(std::getenv("DIAG_FROM")) : 0;
  const int to = std::getenv("DIAG_TO") ? std::atoi(std::getenv("DIAG_TO")) : S;
  const int planFrom = std::getenv("DIAG_PLAN_FROM") ? std::atoi(std::getenv("DIAG_PLAN_FROM")) : -1;
  const int planTo = std::getenv("DIAG_PLAN_TO") ? std::atoi(std::getenv("DIAG_PLAN_TO")) : -2;
  const int planLen = std::getenv("DIAG_PLAN_LEN") ? std::atoi(std::getenv("DIAG_PLAN_LEN")) : 30;
  const bool glpk = std::getenv("DIAG_GLPK") != nullptr;
  const auto colon = cs.find(':');
  app::RuntimeStudyOptions o;
  o.scenario = cs.substr(0, colon);
  o.samples = S;
  o.dt = 1e-3;
  o.umaxGiven = false;
  app::OptionMap extra;
  if (const char* v = std::getenv("DIAG_DTPRED")) extra["prediction-dt"] = v;
  app::RunResult run;
  const app::HorizonTrace tr = app::recordStudyTrace(o, 0, std::stol(cs.substr(colon + 1)), extra, &run);
  lp::HorizonLp lpm(tr.spec, lp::makeSolver("simplex"));
  std::unique_ptr<lp::HorizonLp> ref;
  if (glpk) ref = std::make_unique<lp::HorizonLp>(tr.spec, lp::makeSolver("glpk"));
  auto& simplex = dynamic_cast<lp::Simplex&>(lpm.solver());
  const lp::HorizonLpSpec& sp = lpm.spec();
  lp::detail::HorizonLayout L;
  std::vector<int> bounded;
  for (int i = 0; i < lpm.numStates(); ++i)
    if (std::isfinite(sp.xLower[i]) || std::isfinite(sp.xUpper[i])) bounded.push_back(i);
  L.setUp(lpm.numStates(), lpm.numInputs(), lpm.horizon(), lpm.numConstraints(), bounded, sp.inputWeight > 0.0,
          sp.rateWeight > 0.0, sp.softStateBoundWeight > 0.0, lpm.factoredInputs());
  std::fprintf(stderr, "%s: %d cols %d rows; H=%d n=%d r=%d split=%d\n", cs.c_str(), L.numCols, L.numRows, L.H, L.n,
               L.r, L.splitSteps);
  Eigen::VectorXd u, uref;
  lp::Basis prev;
  std::vector<lp::Basis> hist;
  const int T = std::getenv("DIAG_ANTICIPATE") ? std::atoi(std::getenv("DIAG_ANTICIPATE")) : 0;
  lp::Basis lastCand;
  long nFallback = 0;
  double penalty = 0.0;
  std::unique_ptr<lp::HorizonLp> probe;
  if (std::getenv("DIAG_ORACLE")) {
    probe = std::make_unique<lp::HorizonLp>(tr.spec, lp::makeSolver("simplex"));
    probe->setIterationLimit(0);
  }
  const int maxDist = std::getenv("DIAG_MAXDIST") ? std::atoi(std::getenv("DIAG_MAXDIST")) : 1000000;
  const int maxConf = std::getenv("DIAG_MAXCONF") ? std::atoi(std::getenv("DIAG_MAXCONF")) : 1000000;
  long totPiv = 0, totRef = 0, nAnt = 0, nPiv = 0; int maxPiv = 0;
  std::vector<double> proxy, us;
  const int P = std::getenv("DIAG_P") ? std::atoi(std::getenv("DIAG_P")) : 10;
  const bool distance = std::getenv("DIAG_DISTANCE") != nullptr;
  struct DistRow { int k, piv, dist, refac, flips, primal; };
  std::vector<DistRow> distRows;
  std::vector<int> pivotLog;
  if (distance) simplex.setPivotLog(&pivotLog);
  std::map<std::string, int> transient;  // variable name -> pivots spent entering and leaving again
  for (int k = 0; k < static_cast<int>(tr.x.size()); ++k) {
    app::applyTraceModel(tr, k, &lpm);
    const lp::HorizonSample s = app::traceSample(tr, k);
    int anticipated = 0;
    if (T > 0 && P > 0 && k >= P + 2) {
      const lp::Basis& a = hist[k - P - 1];
      const lp::Basis& b = hist[k - P];
      lp::Basis cand = prev;
      int conf = 0;
      const int N = L.numCols + L.numRows;
      auto ref = [&](lp::Basis& B, int v) -> lp::VarStatus& { return v < L.numCols ? B.colStatus[v] : B.rowStatus[v - L.numCols]; };
      auto get = [&](const lp::Basis& B, int v) { return v < L.numCols ? B.colStatus[v] : B.rowStatus[v - L.numCols]; };
      if (std::getenv("DIAG_FULL")) {
        for (int v = 0; v < N; ++v) {
          const int w = shiftDown(L, v);
          if (w >= 0) ref(cand, w) = get(b, v);
        }
      } else
      for (int v = 0; v < N; ++v) {
        const lp::VarStatus sa = get(a, v), sb = get(b, v);
        if (sa == sb) continue;
        int w = shiftDown(L, v);
        if (w < 0) w = v;
        if (ref(cand, w) != sa) ++conf;
        ref(cand, w) = sb;
      }
      int basics = 0, dist = 0;
      for (int v = 0; v < N; ++v) {
        basics += ref(cand, v) == lp::VarStatus::kBasic;
        dist += (ref(cand, v) == lp::VarStatus::kBasic) != (ref(prev, v) == lp::VarStatus::kBasic);
      }
      if (basics == L.numRows && dist >= T && dist <= maxDist && conf <= maxConf) {
        bool use = true;
        if (probe) {  // would the candidate start primal feasible (or optimal)? (costs 1 refactor)
          app::applyTraceModel(tr, k, probe.get());
          probe->solver().setBasis(cand);
          Eigen::VectorXd pu;
          probe->solve(app::traceSample(tr, k), &pu);
          const auto& pst = dynamic_cast<lp::Simplex&>(probe->solver()).stats();
          use = pst.runsOf(lp::SimplexPhase::kZeroPivot) > 0 || pst.runsOf(lp::SimplexPhase::kPrimal) > 0;
          if (!use) ++nFallback;
        }
        if (use) {
          simplex.setBasis(cand);
          lastCand = cand;
        } else {
          penalty = 20.0;  // the candidate's refactorisation and the held basis's again
        }
        anticipated = use ? dist : 0;
      }
    }
    const lp::HorizonSolution sol = lpm.solve(s, &u);
    const lp::SimplexStats stats = simplex.stats();
    if (k > 0) {
      totPiv += sol.iterations; totRef += stats.refactorizations; nAnt += anticipated > 0;
      proxy.push_back(5.0 * sol.iterations + 10.0 * stats.refactorizations + penalty);
      penalty = 0.0;
      maxPiv = std::max(maxPiv, sol.iterations);
      if (sol.iterations > 0) ++nPiv;
      if (anticipated && k >= from && k <= to) {
        std::printf("ant k=%d dist=%d piv=%d (dual %d primal %d flips %d shifts %d) refac=%d phases:", k, anticipated, sol.iterations, stats.dualIterations, stats.primalIterations, stats.boundFlips, stats.costShifts, stats.refactorizations);
        for (int ph = 0; ph < lp::kNumSimplexPhases; ++ph) if (stats.phaseRuns[ph]) std::printf(" %s:%d", lp::toString(static_cast<lp::SimplexPhase>(ph)), stats.phaseRuns[ph]);
        std::printf("\n");
        if (sol.iterations > 5) {
          const lp::Result res = simplex.solve();
          std::printf("   cand-not-opt:");
          for (int c = 0; c < L.numCols; ++c)
            if ((lastCand.colStatus[c] == lp::VarStatus::kBasic) != (res.basis.colStatus[c] == lp::VarStatus::kBasic))
              std::printf(" %s%s", lastCand.colStatus[c] == lp::VarStatus::kBasic ? "+" : "-", colName(L, c).c_str());
          for (int i = 0; i < L.numRows; ++i)
            if ((lastCand.rowStatus[i] == lp::VarStatus::kBasic) != (res.basis.rowStatus[i] == lp::VarStatus::kBasic))
              std::printf(" %s[%s]", lastCand.rowStatus[i] == lp::VarStatus::kBasic ? "+" : "-", rowName(L, i).c_str());
          std::printf("\n   held-not-opt:");
          for (int c = 0; c < L.numCols; ++c)
            if ((prev.colStatus[c] == lp::VarStatus::kBasic) != (res.basis.colStatus[c] == lp::VarStatus::kBasic))
              std::printf(" %s%s", prev.colStatus[c] == lp::VarStatus::kBasic ? "+" : "-", colName(L, c).c_str());
          std::printf("\n");
        }
      }
      us.push_back(u[0]);
    }
    double refObj = 0;
    if (ref) {
      app::applyTraceModel(tr, k, ref.get());
      refObj = ref->solve(s, &uref).objective;
    }
    std::vector<int> logged;
    logged.swap(pivotLog);  // this sample's (leaving, entering) pairs, N-index
    const lp::Result res = simplex.solve();  // zero pivots: the held basis
    pivotLog.clear();
    if (distance && k > 0 && sol.iterations > 0) {
      auto basic = [&](const lp::Basis& B, int v) {
        return (v < L.numCols ? B.colStatus[v] : B.rowStatus[v - L.numCols]) == lp::VarStatus::kBasic;
      };
      auto name = [&](int v) { return v < L.numCols ? colName(L, v) : "[" + rowName(L, v - L.numCols) + "]"; };
      const int N = L.numCols + L.numRows;
      int dist = 0, flips = 0;
      for (int v = 0; v < N; ++v) {
        if (basic(res.basis, v) && !basic(prev, v)) ++dist;
        if (!basic(res.basis, v) && !basic(prev, v) &&
            (v < L.numCols ? prev.colStatus[v] != res.basis.colStatus[v]
                           : prev.rowStatus[v - L.numCols] != res.basis.rowStatus[v - L.numCols]))
          ++flips;
      }
      distRows.push_back({k, sol.iterations, dist, stats.refactorizations, flips, stats.primalIterations});
      // Variables whose basis membership changed more often than the net change: each such
      // entering (or leaving) and undoing costs two pivots the distance does not count.
      std::map<int, int> moves;
      for (std::size_t t = 0; t < logged.size(); t += 2) {
        ++moves[logged[t]];
        ++moves[logged[t + 1]];
      }
      std::string extra;
      for (const auto& [v, c] : moves) {
        const int net = basic(res.basis, v) != basic(prev, v) ? 1 : 0;
        if (c > net) {
          transient[name(v)] += c - net;
          extra += " " + name(v) + "x" + std::to_string(c);
        }
      }
      if (k >= from && k <= to)
        std::printf("dist k=%d piv=%d (dual %d primal %d, logged %zu) dist=%d excess=%d refac=%d ratio-test flips=%d "
                    "nonbasic status changes=%d; repeated:%s\n",
                    k, sol.iterations, stats.dualIterations, stats.primalIterations, logged.size() / 2, dist,
                    sol.iterations - dist, stats.refactorizations, stats.boundFlips, flips, extra.c_str());
      if (k >= from && k <= to && sol.iterations > dist) {
        std::printf("   path:");
        for (std::size_t t = 0; t < logged.size(); t += 2)
          std::printf(" (-%s +%s)", name(logged[t]).c_str(), name(logged[t + 1]).c_str());
        std::printf("\n");
      }
    }
    if (std::getenv("DIAG_COLDCHECK") && k <= std::atoi(std::getenv("DIAG_COLDCHECK"))) {
      for (const char* name : {"glpk", "clp", "simplex"}) {
        auto sv = lp::makeSolver(name);
        sv->load(lpm.model());
        const lp::Result rc = sv->solve();
        std::printf("cold k=%d %s status=%s obj(with tie)=%.12g x(u0+)=%.9g\n", k, name, lp::toString(rc.status), rc.objective,
                    rc.x.empty() ? 0.0 : rc.x[L.uCol(0, 0)]);
        if (!rc.x.empty()) {
          std::printf("   kkt: %s\n", lp::checkKkt(lpm.model(), rc).summary().c_str());
          const lp::Model& M = lpm.model();
          double minc = 1e300, maxc = -1e300, neg = 0, maxA = 0, minA = 1e300, maxx = 0;
          for (int c = 0; c < M.numCols(); ++c) {
            minc = std::min(minc, M.cost[c]); maxc = std::max(maxc, M.cost[c]);
            if (M.cost[c] * rc.x[c] < 0) neg += M.cost[c] * rc.x[c];
            maxx = std::max(maxx, std::abs(rc.x[c]));
          }
          for (double v : M.A.value) if (v != 0) { maxA = std::max(maxA, std::abs(v)); minA = std::min(minA, std::abs(v)); }
          std::printf("   cost [%g, %g], negative c*x sum %g, |A| in [%g, %g], max|x| %g, offset %g\n", minc, maxc, neg, minA, maxA, maxx, M.objectiveOffset);
        }
      }
      std::printf("cold k=%d held in-house obj(with tie)=%.12g x(u0+)=%.9g\n", k, res.objective, res.x[L.uCol(0, 0)]);
    }
    if (std::getenv("DIAG_TIES") && k >= from && k <= to && sol.iterations > 0 && k > 0) {
      // Primary optimum J* (tie-break costs removed), and J with u(0) fixed at the held bound.
      lp::Model m = lpm.model();
      for (int l = 0; l < L.r; ++l) {
        m.cost[L.uCol(0, l)] = sp.inputWeight;
        m.cost[L.uMinusCol(0, l)] = sp.inputWeight;
      }
      auto solveM = [](const lp::Model& mm) { auto sv = lp::makeSolver("glpk"); sv->load(mm); return sv->solve(); };
      const lp::Result rs = solveM(m);
      lp::Model mf = m;
      const double ub = sp.uUpper[0];
      mf.colLower[L.uCol(0, 0)] = mf.colUpper[L.uCol(0, 0)] = ub;
      mf.colLower[L.uMinusCol(0, 0)] = mf.colUpper[L.uMinusCol(0, 0)] = 0.0;
      const lp::Result rf = solveM(mf);
      std::printf("ties k=%d J_inhouse=%.12g J*=%.12g (u0*=%.9g) J(u0=%g)=%.12g  J(u0=ub)-J*=%.3g\n", k, sol.objective,
                  rs.objective, rs.x[L.uCol(0, 0)] - rs.x[L.uMinusCol(0, 0)], ub, rf.objective, rf.objective - rs.objective);
    }
    if (k >= from && k <= to && (sol.iterations > 0 || stats.refactorizations > 0) && k > 0) {
      std::printf("k=%d t=%.3f piv=%d refac=%d twins=%d obj=%.9g u0=%.6g", k, k * 1e-3, sol.iterations,
                  stats.refactorizations, stats.twinExchanges, sol.objective, u[0]);
      if (ref) std::printf(" glpkObj=%.9g du=%.3g", refObj, (u - uref).cwiseAbs().maxCoeff());
      std::printf("\n   leave:");
      for (int c = 0; c < L.numCols; ++c)
        if (prev.colStatus[c] == lp::VarStatus::kBasic && res.basis.colStatus[c] != lp::VarStatus::kBasic)
          std::printf(" %s>%s", colName(L, c).c_str(), st(res.basis.colStatus[c]));
      for (int i = 0; i < L.numRows; ++i)
        if (prev.rowStatus[i] == lp::VarStatus::kBasic && res.basis.rowStatus[i] != lp::VarStatus::kBasic)
          std::printf(" [%s]>%s", rowName(L, i).c_str(), st(res.basis.rowStatus[i]));
      std::printf("\n   enter:");
      for (int c = 0; c < L.numCols; ++c)
        if (prev.colStatus[c] != lp::VarStatus::kBasic && res.basis.colStatus[c] == lp::VarStatus::kBasic)
          std::printf(" %s", colName(L, c).c_str());
      for (int i = 0; i < L.numRows; ++i)
        if (prev.rowStatus[i] != lp::VarStatus::kBasic && res.basis.rowStatus[i] == lp::VarStatus::kBasic)
          std::printf(" [%s]", rowName(L, i).c_str());
      std::printf("\n   flips:");
      for (int c = 0; c < L.numCols; ++c)
        if (prev.colStatus[c] != lp::VarStatus::kBasic && res.basis.colStatus[c] != lp::VarStatus::kBasic &&
            prev.colStatus[c] != res.basis.colStatus[c])
          std::printf(" %s:%s>%s", colName(L, c).c_str(), st(prev.colStatus[c]), st(res.basis.colStatus[c]));
      std::printf("\n");
    }
    if (k >= planFrom && k <= planTo) {
      Eigen::MatrixXd xs, us;
      lpm.plan(&xs, &us);
      std::printf("plan k=%d piv=%d u:", k, sol.iterations);
      for (int j = 0; j < std::min(L.H, planLen); ++j) std::printf(" %.4f", us(0, j));
      std::printf("\n   e0:");
      for (int j = 0; j < std::min(L.H, planLen); ++j) std::printf(" %.2e", xs(0, j) - tr.targets[k](0, j));
      std::printf("\n   e1:");
      for (int j = 0; j < std::min(L.H, planLen); ++j) std::printf(" %.2e", xs(1, j) - tr.targets[k](1, j));
      std::printf("\n   x=(%.6f, %.6f)\n", tr.x[k][0], tr.x[k][1]);
    }
    hist.push_back(res.basis);
    if (P > 0 && k >= P + 2 && k >= from && k <= to) {
      // Candidate: the held basis with the change of sample k-P applied one stage earlier.
      const lp::Basis& a = hist[k - P - 1];
      const lp::Basis& b = hist[k - P];
      lp::Basis cand = prev;
      int unmapped = 0, conflicts = 0, changes = 0;
      const int N = L.numCols + L.numRows;
      auto get = [](const lp::Basis& B, int v, int nc) { return v < nc ? B.colStatus[v] : B.rowStatus[v - nc]; };
      for (int v = 0; v < N; ++v) {
        const lp::VarStatus sa = get(a, v, L.numCols), sb = get(b, v, L.numCols);
        if (sa == sb) continue;
        ++changes;
        const int w = shiftDown(L, v);
        if (w < 0) { ++unmapped; continue; }
        lp::VarStatus& c = w < L.numCols ? cand.colStatus[w] : cand.rowStatus[w - L.numCols];
        if (c != sa) ++conflicts;
        c = sb;
      }
      int basics = 0, dist = 0, distHeld = 0;
      for (int v = 0; v < N; ++v) {
        basics += get(cand, v, L.numCols) == lp::VarStatus::kBasic;
        dist += (get(cand, v, L.numCols) == lp::VarStatus::kBasic) != (get(res.basis, v, L.numCols) == lp::VarStatus::kBasic);
        distHeld += (get(prev, v, L.numCols) == lp::VarStatus::kBasic) != (get(res.basis, v, L.numCols) == lp::VarStatus::kBasic);
      }
      if (changes > 0 || sol.iterations > 0)
        std::printf("shift k=%d piv=%d changes(k-P)=%d unmapped=%d conflicts=%d basics=%d/%d dist(cand,opt)=%d dist(held,opt)=%d\n", k,
                    sol.iterations, changes, unmapped, conflicts, basics, L.numRows, dist, distHeld);
    }
    prev = res.basis;
  }
  if (distance && !distRows.empty()) {
    auto report = [](const char* what, const std::vector<DistRow>& rows) {
      long piv = 0, dist = 0, flips = 0, primal = 0, exact = 0, refac = 0;
      std::map<int, int> excessHist;
      for (const DistRow& r : rows) {
        piv += r.piv; dist += r.dist; flips += r.flips; primal += r.primal; refac += r.refac;
        exact += r.piv == r.dist;
        ++excessHist[r.piv - r.dist];
      }
      std::printf("DISTANCE %s: %zu samples, pivots %ld, distance %ld (excess %ld), samples with pivots == distance %ld, "
                  "primal pivots %ld, refactorisations %ld, non-basic status changes %ld; excess histogram:",
                  what, rows.size(), piv, dist, piv - dist, exact, primal, refac, flips);
      for (const auto& [e, c] : excessHist) std::printf(" %d:%d", e, c);
      std::printf("\n");
    };
    report("all pivoting", distRows);
    std::vector<DistRow> sorted = distRows;
    std::sort(sorted.begin(), sorted.end(), [](const DistRow& a, const DistRow& b) {
      return a.piv != b.piv ? a.piv > b.piv : a.refac > b.refac;
    });
    const std::size_t n99 = static_cast<std::size_t>(std::ceil(0.01 * proxy.size()));
    std::vector<DistRow> top(sorted.begin(), sorted.begin() + std::min(n99, sorted.size()));
    report("p99 set (the 1 % of samples with most pivots)", top);
    std::printf("   p99 sample (rank %zu): k=%d piv=%d dist=%d\n", n99, top.back().k, top.back().piv, top.back().dist);
    std::vector<DistRow> bursts, small;
    for (const DistRow& r : distRows) (r.piv >= 8 ? bursts : small).push_back(r);
    if (!bursts.empty()) report("bursts (>= 8 pivots)", bursts);
    if (!small.empty()) report("1-7 pivots", small);
    std::printf("DISTANCE repeated variables (pivots beyond their net change):");
    for (const auto& [v, c] : transient) std::printf(" %s:%d", v.c_str(), c);
    std::printf("\n");
  }
  std::sort(proxy.begin(), proxy.end());
  const size_t n99 = static_cast<size_t>(std::ceil(0.99 * proxy.size())) - 1;
  std::printf("SUMMARY %s T=%d P=%d: samples %zu pivots %ld refactors %ld pivoting samples %ld max pivots %d anticipated %ld fallbacks %ld proxy(5us/pivot+10us/refac) p99 %.0f max %.0f\n",
              cs.c_str(), T, P, proxy.size(), totPiv, totRef, nPiv, maxPiv, nAnt, nFallback, proxy[n99], proxy.back());
  if (std::getenv("DIAG_U_OUT")) { FILE* f = std::fopen(std::getenv("DIAG_U_OUT"), "w"); for (double v : us) std::fprintf(f, "%.17g\n", v); std::fclose(f); }
  return 0;
}
