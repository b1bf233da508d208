// The objective's basic sum after a pivoting or exchanging solve (lp/simplex/SimplexDriver.cpp,
// Simplex::Impl::objectiveValue): the branch-free loop over every basic (a logical's term is ±0
// and leaves the sum unchanged) against the reference loop over the basic structurals
// (lp::Simplex::setPivotSampleShortcuts(false)). Warm solves of random LPs with range rows (many
// basic logicals, some with large values), zero and negative costs, and split-error LPs whose
// samples end on a twin exchange: the objective is bitwise the same in every solve, within
// rounding of Σ c_j x_j from the returned x, and a zero-cost LP reports +0. Also the exchange's
// candidate scan over computePrimal's list of infeasible positions against the full scan.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Simplex;
using lp::Status;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double modelObjective(const Model& m, const std::vector<double>& x) {
  double obj = m.objectiveOffset;
  for (int j = 0; j < static_cast<int>(x.size()); ++j) obj += m.cost[j] * x[j];
  return obj;
}

// rows range rows over random sparse columns, boxed or one-sided; costs of both signs, a fifth
// of them zero.
Model randomRangeModel(std::mt19937& gen, int rows, int cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution present(0.25), zeroCost(0.2), boxed(0.6);
  Model m;
  for (int i = 0; i < rows; ++i) m.addRow(-1.0 - std::fabs(u(gen)), 1.0 + std::fabs(u(gen)));
  std::vector<int> ri;
  std::vector<double> rv;
  for (int j = 0; j < cols; ++j) {
    ri.clear();
    rv.clear();
    for (int i = 0; i < rows; ++i)
      if (present(gen)) {
        ri.push_back(i);
        rv.push_back(u(gen));
      }
    if (ri.empty()) {
      ri.push_back(static_cast<int>(gen() % rows));
      rv.push_back(1.0);
    }
    const double c = zeroCost(gen) ? 0.0 : 3.0 * u(gen);
    if (boxed(gen)) m.addColumn(c, -1.0 - std::fabs(u(gen)), 1.0 + std::fabs(u(gen)), ri, rv);
    else m.addColumn(std::fabs(c), 0.0, kInf, ri, rv);
  }
  return m;
}

// e⁺_i − e⁻_i − Δ_i u = b_i with w_i (e⁺_i + e⁻_i): the twins' exchange ends the samples whose
// b changes sign.
Model splitErrorModel(int n, const std::vector<double>& b) {
  Model m;
  for (int i = 0; i < n; ++i) m.addRow(b[i], b[i]);
  for (int i = 0; i < n; ++i) m.addColumn(1.0 + 0.1 * i, 0.0, kInf, {i}, {1.0});
  for (int i = 0; i < n; ++i) m.addColumn(1.0 + 0.1 * i, 0.0, kInf, {i}, {-1.0});
  m.addColumn(0.0, -1.0, 1.0, {n - 1}, {-1e-3});
  return m;
}

struct Counts {
  int solves = 0, pivoting = 0, exchanging = 0;
};

// Both simplexes on the same warm sequence; setBounds(k, fast, reference, model) moves sample k's
// bounds in both and in the model copy.
template <class SetBounds>
void compareRuns(Model m, int samples, SetBounds setBounds, const std::string& name,
                 Counts* counts) {
  Simplex fast, reference;
  reference.setPivotSampleShortcuts(false);
  fast.load(m);
  reference.load(m);
  for (int k = 0; k <= samples; ++k) {
    if (k > 0) setBounds(k, fast, reference, m);
    const Result a = fast.solve();
    const Result r = reference.solve();
    const std::string where = name + " sample " + std::to_string(k);
    ASSERT_EQ(a.status, r.status) << where;
    if (a.status != Status::kOptimal) continue;
    ASSERT_TRUE(sameBits(a.objective, r.objective))
        << where << ": " << a.objective << " vs " << r.objective;
    ASSERT_EQ(a.iterations, r.iterations) << where;
    const double check = modelObjective(m, a.x);
    EXPECT_NEAR(a.objective, check, 1e-9 * (1.0 + std::fabs(check))) << where;
    ++counts->solves;
    counts->pivoting += a.iterations > 0;
    counts->exchanging += fast.stats().twinExchanges > 0;
  }
}

TEST(ObjectiveValue, BranchFreeBasicSumMatchesTheReferenceLoopBitForBit) {
  std::mt19937 gen(20);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Counts counts;
  // m = 13..37 (every remainder of the four-way loop), random walks of the row ranges.
  for (int instance = 0; instance < 16; ++instance) {
    const int rows = 13 + instance + (instance % 3) * 3;
    const Model m = randomRangeModel(gen, rows, rows + 5 + instance % 7);
    compareRuns(
        m, 40,
        [&](int, Simplex& fast, Simplex& reference, Model& model) {
          for (int i = 0; i < rows; ++i) {
            if (gen() % 3 != 0) continue;
            const double lo = model.rowLower[i] + 0.4 * u(gen);
            const double hi = std::max(lo, model.rowUpper[i] + 0.4 * u(gen));
            model.rowLower[i] = lo;
            model.rowUpper[i] = hi;
            fast.setRowBounds(i, lo, hi);
            reference.setRowBounds(i, lo, hi);
          }
        },
        "range LP " + std::to_string(instance), &counts);
  }
  // Split-error LPs: sign flips end the sample on the twin exchange (objectiveValue's loop
  // then runs over m positions of e± basics); odd and even m.
  for (int n : {41, 122}) {
    std::vector<double> b(n);
    for (int i = 0; i < n; ++i) b[i] = (i % 2 ? 1.0 : -1.0) * (0.5 + 0.001 * i);
    std::bernoulli_distribution flip(0.5);
    compareRuns(
        splitErrorModel(n, b), 40,
        [&](int k, Simplex& fast, Simplex& reference, Model& model) {
          for (int i = 0; i < n; ++i) {
            b[i] = k % 2 == 0 ? (flip(gen) ? -b[i] : b[i]) : b[i] + 0.05 * u(gen);
            model.rowLower[i] = model.rowUpper[i] = b[i];
            fast.setRowBounds(i, b[i], b[i]);
            reference.setRowBounds(i, b[i], b[i]);
          }
        },
        "split LP n = " + std::to_string(n), &counts);
  }
  EXPECT_GE(counts.pivoting, 200) << "of " << counts.solves << " solves";
  EXPECT_GE(counts.exchanging, 30) << "of " << counts.solves << " solves";
}

TEST(ObjectiveValue, ZeroCostsGivePositiveZeroOnBothPaths) {
  // Every term ±0 (negative x_B included): the sum is +0.0 in both loops.
  Model m;
  for (int i = 0; i < 7; ++i) m.addRow(-1.0 - i, -0.5 - i);
  for (int j = 0; j < 9; ++j) m.addColumn(0.0, -100.0, 100.0, {j % 7, (j + 3) % 7}, {1.0, -0.5});
  Simplex fast, reference;
  reference.setPivotSampleShortcuts(false);
  fast.load(m);
  reference.load(m);
  for (int k = 0; k < 6; ++k) {
    if (k > 0)
      for (int i = 0; i < 7; ++i) {
        fast.setRowBounds(i, -2.0 * k - i, -k - 0.5 * i);
        reference.setRowBounds(i, -2.0 * k - i, -k - 0.5 * i);
      }
    const Result a = fast.solve();
    const Result r = reference.solve();
    ASSERT_EQ(a.status, Status::kOptimal) << "sample " << k;
    EXPECT_TRUE(sameBits(a.objective, 0.0)) << "sample " << k << ": " << a.objective;
    EXPECT_TRUE(sameBits(r.objective, 0.0)) << "sample " << k << ": " << r.objective;
  }
}

// solveInPlace without an objective pointer skips computePrimal's sum of the basics' objective
// (SimplexCore::sumBasicObjective): against a simplex that reports J* on every solve (solve()),
// the same status, pivots and primal values bit for bit on every sample, and the same J* bits
// on the samples whose solveInPlace asks for it, among them zero-pivot samples right after a
// solve that did not ask (the samples whose J* is computePrimal's sum).
TEST(ObjectiveValue, SolvesWithoutTheObjectiveChangeNothingElse) {
  std::mt19937 gen(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int zeroPivotAsked = 0, skipped = 0;
  auto run = [&](const Model& model, auto moveBounds, const std::string& name) {
    Simplex asking, mixed;
    asking.load(model);
    mixed.load(model);
    const int cols = static_cast<int>(model.cost.size());
    for (int k = 0; k <= 60; ++k) {
      if (k > 0) moveBounds(k, asking, mixed);
      const bool ask = k % 3 == 2;  // (k % 3 == 1 did not ask)
      double b = 0.0;
      int ib = 0;
      const Result r = asking.solve();
      const Status sb = mixed.solveInPlace(ask ? &b : nullptr, &ib);
      const std::string where = name + " sample " + std::to_string(k);
      ASSERT_EQ(r.status, sb) << where;
      ASSERT_EQ(r.iterations, ib) << where;
      for (int j = 0; j < cols; ++j)
        ASSERT_TRUE(sameBits(r.x[j], mixed.primalValue(j))) << where << " x" << j;
      if (ask) {
        ASSERT_TRUE(sameBits(r.objective, b)) << where << ": " << r.objective << " vs " << b;
        zeroPivotAsked += mixed.stats().zeroPivotPath;
      } else {
        ++skipped;
      }
    }
  };
  for (int instance = 0; instance < 6; ++instance) {
    const int rows = 15 + 4 * instance;
    const Model m = randomRangeModel(gen, rows, rows + 6);
    run(
        m,
        [&](int k, Simplex& s1, Simplex& s2) {
          if (k % 4 == 3) return;  // unchanged bounds: a zero-pivot sample
          for (int i = 0; i < rows; ++i) {
            if (gen() % 4 != 0) continue;
            const double lo = m.rowLower[i] + 0.3 * u(gen);
            const double hi = std::max(lo, m.rowUpper[i] + 0.3 * u(gen));
            s1.setRowBounds(i, lo, hi);
            s2.setRowBounds(i, lo, hi);
          }
        },
        "range LP " + std::to_string(instance));
  }
  const int n = 60;
  std::vector<double> b(n);
  for (int i = 0; i < n; ++i) b[i] = (i % 2 ? 1.0 : -1.0) * (0.5 + 0.001 * i);
  run(
      splitErrorModel(n, b),
      [&](int k, Simplex& s1, Simplex& s2) {
        for (int i = 0; i < n; ++i) {
          b[i] = k % 5 == 0 ? -b[i] : b[i] + 1e-4 * u(gen);
          s1.setRowBounds(i, b[i], b[i]);
          s2.setRowBounds(i, b[i], b[i]);
        }
      },
      "split LP");
  EXPECT_GE(zeroPivotAsked, 10);
  EXPECT_GE(skipped, 100);
}

// e± per row and q inputs on blocks of rows (the chain's compact shape): sign flips exchange many
// twins per solve; a block whose flips push d_u across zero refuses and retries.
Model blockInputModel(std::mt19937& gen, int n, int q) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Model m;
  for (int i = 0; i < n; ++i) m.addRow(0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    const double w = 1.0 + 0.5 * std::fabs(u(gen));
    m.addColumn(w, 0.0, kInf, {i}, {1.0});
    m.addColumn(w, 0.0, kInf, {i}, {-1.0});
  }
  for (int p = 0; p < q; ++p) {
    std::vector<int> ri;
    std::vector<double> rv;
    for (int i = p * n / q; i < (p + 1) * n / q; ++i) {
      ri.push_back(i);
      rv.push_back(0.05 * u(gen));
    }
    m.addColumn((p % 2 ? 1.0 : -1.0) * (0.02 + 0.1 * std::fabs(u(gen))), -1.0, 1.0, ri, rv);
  }
  return m;
}

// The warm dual's exchange scans computePrimal's list of infeasible positions (SplitTwins::
// findCandidates<true>, the list from the packed and from the scalar final pass) against the
// full scan (setTwinExchangeShortcuts(false)): the same exchanges and bits in every solve.
TEST(SplitTwinsListedScan, MatchesTheFullScan) {
  std::mt19937 gen(1571);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int exchanges = 0, refusals = 0;
  for (int instance = 0; instance < 8; ++instance) {
    const int n = 31 + 17 * instance;
    Model m = blockInputModel(gen, n, 1 + instance % 4);
    std::vector<double> b(n);
    for (double& v : b) v = u(gen);
    for (int i = 0; i < n; ++i) m.rowLower[i] = m.rowUpper[i] = b[i];
    Simplex listed, scalarList, full;
    scalarList.setZeroPivotShortcuts(false);
    full.setTwinExchangeShortcuts(false);
    for (Simplex* s : {&listed, &scalarList, &full}) s->load(m);
    std::bernoulli_distribution flip(0.5);
    for (int k = 0; k < 30; ++k) {
      if (k > 0)
        for (int i = 0; i < n; ++i) {
          b[i] = k % 2 == 0 ? (flip(gen) ? -b[i] : b[i]) : b[i] + 0.05 * u(gen);
          for (Simplex* s : {&listed, &scalarList, &full}) s->setRowBounds(i, b[i], b[i]);
        }
      const Result a = listed.solve();
      const Result c = scalarList.solve();
      const Result r = full.solve();
      const std::string where = "instance " + std::to_string(instance) + " sample " + std::to_string(k);
      ASSERT_EQ(a.status, Status::kOptimal) << where;
      for (const Result* o : {&c, &r}) {
        ASSERT_EQ(o->status, a.status) << where;
        ASSERT_EQ(o->iterations, a.iterations) << where;
        ASSERT_TRUE(sameBits(o->objective, a.objective)) << where;
        for (int j = 0; j < static_cast<int>(a.x.size()); ++j)
          ASSERT_TRUE(sameBits(o->x[j], a.x[j])) << where << ", column " << j;
      }
      ASSERT_EQ(listed.stats().twinExchanges, full.stats().twinExchanges) << where;
      ASSERT_EQ(scalarList.stats().twinExchanges, full.stats().twinExchanges) << where;
      exchanges += listed.stats().twinExchanges > 0;
      refusals += listed.stats().twinFoldedRefusals;
    }
  }
  EXPECT_GE(exchanges, 60);
  EXPECT_GE(refusals, 5);
}

}  // namespace
