// Solver::setRowBoundsRange / setColBoundsRange (the batched bound setters) against the single
// setters they replace in the control loop: the same solver state (checked through complete,
// bit-for-bit solve results over sequences of changes), the same errors naming the same row or
// column, and TrackingLp's per-sample update through them against the documented bounds and
// against the same TrackingLp driven through the single setters.
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "tests/lp/RandomLp.h"
#include "tests/lp/ResultEquality.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Status;
using lp_test::expectSameResult;

// Forwards everything to an inner solver but does not override the batched setters, so that
// they run the base class default (the loop over the single setters); counts the single calls.
class ForwardingSolver final : public lp::Solver {
 public:
  explicit ForwardingSolver(std::unique_ptr<lp::Solver> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return "forwarding-" + inner_->name(); }
  void load(const Model& model) override { inner_->load(model); }
  void setOptions(const lp::SolverOptions& o) override { inner_->setOptions(o); }
  void setRowBounds(int row, double lo, double up) override {
    rowCalls.push_back(row);
    inner_->setRowBounds(row, lo, up);
  }
  void setColBounds(int col, double lo, double up) override {
    colCalls.push_back(col);
    inner_->setColBounds(col, lo, up);
  }
  void setCost(int col, double c) override { inner_->setCost(col, c); }
  void setCoefficient(int row, int col, double v) override { inner_->setCoefficient(row, col, v); }
  void setBasis(const lp::Basis& b) override { inner_->setBasis(b); }
  Result solve() override { return inner_->solve(); }
  Status solveInPlace(double* objective, int* iterations) override {
    return inner_->solveInPlace(objective, iterations);
  }
  double primalValue(int col) const override { return inner_->primalValue(col); }

  std::vector<int> rowCalls, colCalls;  // indices passed to the single setters, in call order

 private:
  std::unique_ptr<lp::Solver> inner_;
};

// A new bound pair of every kind the setters must handle: shifted box, equality, free, one-sided
// each way, and the old pair unchanged (a status that fits vs one that must be normalised).
// keepKind = true only moves finite bounds a little or leaves them (the per-sample kind of change):
// CLP 1.17 can loop for ever (in ClpSimplexPrimal, called from its dual) on random LPs whose
// rows and columns change type at random, so the reference solvers get only such moves.
void randomBounds(std::mt19937_64& gen, double lo, double up, bool keepKind, double* newLo,
                  double* newUp) {
  std::uniform_real_distribution<double> shift(-1.0, 1.0);
  const double mid = std::isfinite(lo) ? lo : (std::isfinite(up) ? up : 0.0);
  const double v = mid + shift(gen);
  const unsigned kind = keepKind ? 5 + gen() % 2 : gen() % 7;
  switch (kind) {
    case 0: *newLo = v; *newUp = v + 0.5 + std::fabs(shift(gen)); break;  // box
    case 1: *newLo = *newUp = v; break;                                   // equality
    case 2: *newLo = -kInf; *newUp = kInf; break;                         // free
    case 3: *newLo = v; *newUp = kInf; break;                             // >= only
    case 4: *newLo = -kInf; *newUp = v; break;                            // <= only
    case 5: *newLo = lo; *newUp = up; break;                              // unchanged
    default:                                                              // small move
      *newLo = std::isfinite(lo) ? lo + 1e-3 * shift(gen) : lo;
      *newUp = std::isfinite(up) ? std::max(*newLo, up + 1e-3 * shift(gen)) : up;
      break;
  }
}

// Applies the same random bound changes to `single` (one setter call per entry) and `batch` (one
// range call) on a random range of rows and one of columns.
void applyRandomRound(std::mt19937_64& gen, Model& model, lp::Solver& single, lp::Solver& batch,
                      bool keepKind = false) {
  const int m = model.numRows(), n = model.numCols();
  if (m > 0) {
    const int first = static_cast<int>(gen() % m);
    const int count = static_cast<int>(gen() % (m - first + 1));  // 0 .. m − first
    std::vector<double> lo(count), up(count);
    for (int k = 0; k < count; ++k) {
      randomBounds(gen, model.rowLower[first + k], model.rowUpper[first + k], keepKind, &lo[k],
                   &up[k]);
      model.rowLower[first + k] = lo[k];
      model.rowUpper[first + k] = up[k];
      single.setRowBounds(first + k, lo[k], up[k]);
    }
    batch.setRowBoundsRange(first, count, lo.data(), up.data());
  }
  if (n > 0) {
    const int first = static_cast<int>(gen() % n);
    const int count = static_cast<int>(gen() % (n - first + 1));
    std::vector<double> lo(count), up(count);
    for (int k = 0; k < count; ++k) {
      randomBounds(gen, model.colLower[first + k], model.colUpper[first + k], keepKind, &lo[k],
                   &up[k]);
      model.colLower[first + k] = lo[k];
      model.colUpper[first + k] = up[k];
      single.setColBounds(first + k, lo[k], up[k]);
    }
    batch.setColBoundsRange(first, count, lo.data(), up.data());
  }
}

// Replays random bound changes on two solvers of the same kind, one through the single setters
// and one through the range setters, comparing complete results after every round.
void replayAndCompare(const std::string& solverName, int instances, int rounds) {
  for (int index = 0; index < instances; ++index) {
    lp::testlp::RandomLpSpec spec = lp::testlp::specForIndex(index, 20261213);
    if (spec.kind == lp::testlp::LpKind::kInfeasible || spec.kind == lp::testlp::LpKind::kUnbounded)
      spec.kind = lp::testlp::LpKind::kOptimal;
    const lp::testlp::RandomLp inst = lp::testlp::makeRandomLp(spec, 7000 + index);
    Model model = inst.model;
    auto single = lp::makeSolver(solverName);
    auto batch = lp::makeSolver(solverName);
    // Random bounds make some degenerate instances cycle in a reference solver; a limit keeps the
    // run short, and both copies must then stop identically as well.
    lp::SolverOptions options;
    options.iterationLimit = 5000;
    single->setOptions(options);
    batch->setOptions(options);
    single->load(model);
    batch->load(model);
    expectSameResult(single->solve(), batch->solve(), inst.description + " first solve");
    std::mt19937_64 gen(index);
    for (int round = 0; round < rounds; ++round) {
      applyRandomRound(gen, model, *single, *batch, solverName != "simplex");
      expectSameResult(single->solve(), batch->solve(),
                       solverName + " " + inst.description + " round " + std::to_string(round));
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(BatchBoundUpdate, SimplexRangeSettersLeaveTheSameStateAsTheSingleSetters) {
  replayAndCompare("simplex", 60, 25);
}

TEST(BatchBoundUpdate, ReferenceSolverRangeSettersMatchTheirSingleSetters) {
  for (const std::string& name : lp::availableSolvers())
    if (name != "simplex") replayAndCompare(name, 20, 10);
}

// The zero-pivot fast path and the in-place statistics see the same state too (solveInPlace is
// what the controller calls).
TEST(BatchBoundUpdate, SimplexSolveInPlaceAndStatsAgree) {
  const lp::testlp::RandomLp inst =
      lp::testlp::makeRandomLp(lp::testlp::specForIndex(9, 11), 4242);
  Model model = inst.model;
  lp::Simplex single, batch;
  single.load(model);
  batch.load(model);
  std::mt19937_64 gen(5);
  for (int round = 0; round < 40; ++round) {
    double objA = 0, objB = 0;
    int itA = -1, itB = -1;
    ASSERT_EQ(single.solveInPlace(&objA, &itA), batch.solveInPlace(&objB, &itB)) << round;
    EXPECT_EQ(objA, objB) << round;
    EXPECT_EQ(itA, itB) << round;
    EXPECT_EQ(single.stats().zeroPivotPath, batch.stats().zeroPivotPath) << round;
    EXPECT_EQ(single.stats().dualIterations, batch.stats().dualIterations) << round;
    EXPECT_EQ(single.stats().primalIterations, batch.stats().primalIterations) << round;
    for (int j = 0; j < model.numCols(); ++j)
      ASSERT_EQ(single.primalValue(j), batch.primalValue(j)) << "round " << round << " col " << j;
    // Small moves of equality and box rows (the per-sample kind of change) on every other round.
    if (round % 2 == 0) {
      std::vector<double> lo(model.numRows()), up(model.numRows());
      for (int i = 0; i < model.numRows(); ++i) {
        const double d = 1e-4 * static_cast<double>(static_cast<int>(gen() % 201) - 100);
        lo[i] = std::isfinite(model.rowLower[i]) ? model.rowLower[i] + d : model.rowLower[i];
        up[i] = std::isfinite(model.rowUpper[i]) ? std::max(lo[i], model.rowUpper[i] + d)
                                                 : model.rowUpper[i];
        if (model.rowLower[i] == model.rowUpper[i]) up[i] = lo[i];
        single.setRowBounds(i, lo[i], up[i]);
      }
      batch.setRowBoundsRange(0, model.numRows(), lo.data(), up.data());
      model.rowLower = lo;
      model.rowUpper = up;
    } else {
      applyRandomRound(gen, model, single, batch);
    }
  }
}

// Message of the exception f throws (fails the test when it throws none or another type).
template <class F>
std::string invalidArgumentMessage(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return {};
}

Model smallModel() {
  Model m;
  for (int i = 0; i < 5; ++i) m.addRow(-1.0 - i, 2.0 + i, "row" + std::to_string(i));
  for (int j = 0; j < 4; ++j)
    m.addColumn(1.0 + j, -3.0, 3.0, {j, j + 1}, {1.0, -0.5 - j}, "col" + std::to_string(j));
  return m;
}

// A bad entry in the middle: the same message as the single setter for that row (naming it), the
// entries before it applied, the ones after it not, for every solver and for the default loop.
TEST(BatchBoundUpdate, BadEntryThrowsTheSingleSettersErrorAfterApplyingTheEntriesBefore) {
  const double nan = std::nan("");
  // Every way a pair can be bad (the batched setters test it differently from the single ones).
  const std::vector<std::pair<double, double>> badPairs = {
      {nan, 1.0}, {0.0, nan},   {nan, nan},      {2.0, 1.0},     {kInf, kInf},
      {-kInf, -kInf}, {kInf, 1.0}, {1.0, -kInf}, {1e308, -1e308}, {kInf, -kInf},
      // Magnitudes from 1e20 on are infinite (lp::solverBound): a lower bound there is +inf.
      {1e20, kInf}, {-kInf, -1e20}, {1e308, 1e308}, {-1e300, -1e25}};
  std::vector<std::string> names = lp::availableSolvers();
  names.push_back("default");  // the base class loop, through ForwardingSolver
  for (const std::string& name : names)
    for (const auto& [badLo, badUp] : badPairs) {
      auto make = [&]() -> std::unique_ptr<lp::Solver> {
        if (name == "default") return std::make_unique<ForwardingSolver>(lp::makeSolver("simplex"));
        return lp::makeSolver(name);
      };
      const Model model = smallModel();
      auto single = make();
      auto batch = make();
      single->load(model);
      batch->load(model);
      single->solve();
      batch->solve();
      // Rows 1..4 get new bounds, row 3 is bad.
      const std::vector<double> lo = {-0.5, -0.25, badLo, -1.0};
      const std::vector<double> up = {0.5, 0.25, badUp, 1.0};
      single->setRowBounds(1, lo[0], up[0]);
      single->setRowBounds(2, lo[1], up[1]);
      const std::string expected =
          invalidArgumentMessage([&] { single->setRowBounds(3, lo[2], up[2]); });
      const std::string got =
          invalidArgumentMessage([&] { batch->setRowBoundsRange(1, 4, lo.data(), up.data()); });
      EXPECT_EQ(got, expected) << name;
      EXPECT_NE(got.find("row3"), std::string::npos) << name << ": " << got;
      expectSameResult(single->solve(), batch->solve(), name + " after a bad row entry");

      // Same for columns: columns 0..2, column 1 bad.
      const std::vector<double> clo = {-1.0, badLo, -2.0};
      const std::vector<double> cup = {1.0, badUp, 2.0};
      single->setColBounds(0, clo[0], cup[0]);
      const std::string cexpected =
          invalidArgumentMessage([&] { single->setColBounds(1, clo[1], cup[1]); });
      const std::string cgot =
          invalidArgumentMessage([&] { batch->setColBoundsRange(0, 3, clo.data(), cup.data()); });
      EXPECT_EQ(cgot, cexpected) << name;
      EXPECT_NE(cgot.find("col1"), std::string::npos) << name << ": " << cgot;
      expectSameResult(single->solve(), batch->solve(), name + " after a bad column entry");
    }
}

// The simplex's range setters take two entries at a time in SSE2 lanes and the rest one by one
// (lp/simplex/SimplexBatchUpdate.cpp): a bad pair in either lane of a pair, at an even or odd
// offset from `first`, after a pair with an infinite bound (which the column setter sends
// through its one-column path) or in the last, unpaired entry stops where the single setters'
// loop stops, with its message and the entries before it applied.
Model wideModel() {
  Model m;
  for (int i = 0; i < 9; ++i) m.addRow(-1.0 - i, 2.0 + i, "row" + std::to_string(i));
  for (int j = 0; j < 8; ++j)
    m.addColumn(1.0 + j, -3.0, 3.0, {j, j + 1}, {1.0, -0.5 - j}, "col" + std::to_string(j));
  return m;
}

TEST(BatchBoundUpdate, SimplexPairedEntriesStopAtTheBadPairLikeTheSingleSetters) {
  const double nan = std::nan("");
  const std::vector<std::pair<double, double>> badPairs = {
      {nan, 1.0}, {2.0, 1.0}, {kInf, kInf}, {1e20, 5.0}, {-1e300, -1e25}};
  const Model model = wideModel();
  for (const int first : {0, 1})
    for (int bad = -1; bad < 7; ++bad)  // -1: none
      for (const auto& [badLo, badUp] : badPairs) {
        lp::Simplex single, batch;
        single.load(model);
        batch.load(model);
        single.solve();
        batch.solve();
        const std::string what = "first " + std::to_string(first) + " bad " + std::to_string(bad);
        // Seven entries from `first`: moved boxes, one free and one one-sided pair, the bad one.
        std::vector<double> lo, up;
        for (int k = 0; k < 7; ++k) {
          lo.push_back(-0.5 - 0.125 * k);
          up.push_back(0.25 + 0.0625 * k);
        }
        lo[2] = -kInf;
        up[3] = kInf;
        up[2] = kInf;
        if (bad >= 0) {
          lo[bad] = badLo;
          up[bad] = badUp;
        }
        const int stop = bad >= 0 ? bad : 7;
        for (int k = 0; k < stop; ++k) single.setRowBounds(first + k, lo[k], up[k]);
        if (bad >= 0) {
          const std::string expected =
              invalidArgumentMessage([&] { single.setRowBounds(first + bad, lo[bad], up[bad]); });
          EXPECT_EQ(invalidArgumentMessage(
                        [&] { batch.setRowBoundsRange(first, 7, lo.data(), up.data()); }),
                    expected)
              << what;
        } else {
          EXPECT_NO_THROW(batch.setRowBoundsRange(first, 7, lo.data(), up.data())) << what;
        }
        expectSameResult(single.solve(), batch.solve(), what + " rows");
        for (int k = 0; k < stop; ++k) single.setColBounds(first + k, lo[k], up[k]);
        if (bad >= 0) {
          const std::string expected =
              invalidArgumentMessage([&] { single.setColBounds(first + bad, lo[bad], up[bad]); });
          EXPECT_EQ(invalidArgumentMessage(
                        [&] { batch.setColBoundsRange(first, 7, lo.data(), up.data()); }),
                    expected)
              << what;
        } else {
          EXPECT_NO_THROW(batch.setColBoundsRange(first, 7, lo.data(), up.data())) << what;
        }
        expectSameResult(single.solve(), batch.solve(), what + " columns");
        if (::testing::Test::HasFailure()) return;
      }
}

// Valid pairs at the edges of the test (infinite, huge, read as infinite from 1e20 on, signed
// zeros, subnormal) are accepted by both paths with the same effect.
TEST(BatchBoundUpdate, EdgeValidPairsAreAcceptedLikeTheSingleSetter) {
  const std::vector<std::pair<double, double>> pairs = {
      {-kInf, kInf}, {-kInf, 9.99e19}, {-9.99e19, kInf}, {-0.0, 0.0}, {0.0, -0.0},
      {5.0, 5.0},    {-1e308, 1e308},  {4.9e-324, 4.9e-324}, {-1e20, 0.0}, {0.0, 1e20}};
  const Model model = smallModel();
  lp::Simplex single, batch;
  single.load(model);
  batch.load(model);
  std::vector<double> lo, up;
  for (const auto& [l, u] : pairs) {
    lo.push_back(l);
    up.push_back(u);
  }
  for (std::size_t k = 0; k + 5 <= pairs.size(); k += 5) {
    for (int i = 0; i < 5; ++i) single.setRowBounds(i, lo[k + i], up[k + i]);
    EXPECT_NO_THROW(batch.setRowBoundsRange(0, 5, lo.data() + k, up.data() + k));
    for (int j = 0; j < 4; ++j) single.setColBounds(j, lo[k + j], up[k + j]);
    EXPECT_NO_THROW(batch.setColBoundsRange(0, 4, lo.data() + k, up.data() + k));
    expectSameResult(single.solve(), batch.solve(), "edge pairs from " + std::to_string(k));
  }
}

// Index ranges that leave the model fail like the single setter at the first index outside it
// (after the entries inside, as the loop would); count < 0 and null arrays are rejected.
TEST(BatchBoundUpdate, RangesOutsideTheModelFailLikeTheSingleSetter) {
  std::vector<std::string> names = lp::availableSolvers();
  names.push_back("default");
  for (const std::string& name : names) {
    auto make = [&]() -> std::unique_ptr<lp::Solver> {
      if (name == "default") return std::make_unique<ForwardingSolver>(lp::makeSolver("simplex"));
      return lp::makeSolver(name);
    };
    const Model model = smallModel();  // 5 rows, 4 columns
    auto single = make();
    auto batch = make();
    single->load(model);
    batch->load(model);
    const std::vector<double> lo(8, -0.5), up(8, 0.5);
    // Rows 3, 4 exist, row 5 does not.
    single->setRowBounds(3, lo[0], up[0]);
    single->setRowBounds(4, lo[1], up[1]);
    EXPECT_EQ(invalidArgumentMessage([&] { batch->setRowBoundsRange(3, 3, lo.data(), up.data()); }),
              invalidArgumentMessage([&] { single->setRowBounds(5, lo[2], up[2]); }))
        << name;
    expectSameResult(single->solve(), batch->solve(), name + " after a range past the last row");
    EXPECT_EQ(invalidArgumentMessage([&] { batch->setRowBoundsRange(-1, 2, lo.data(), up.data()); }),
              invalidArgumentMessage([&] { single->setRowBounds(-1, lo[0], up[0]); }))
        << name;
    EXPECT_EQ(invalidArgumentMessage([&] { batch->setColBoundsRange(4, 1, lo.data(), up.data()); }),
              invalidArgumentMessage([&] { single->setColBounds(4, lo[0], up[0]); }))
        << name;
    const std::string negative =
        invalidArgumentMessage([&] { batch->setRowBoundsRange(0, -1, lo.data(), up.data()); });
    EXPECT_NE(negative.find("count -1"), std::string::npos) << name << ": " << negative;
    const std::string null =
        invalidArgumentMessage([&] { batch->setColBoundsRange(0, 2, nullptr, up.data()); });
    EXPECT_NE(null.find("null"), std::string::npos) << name << ": " << null;
    batch->setRowBoundsRange(2, 0, nullptr, nullptr);  // empty range: nothing to do, no error
    expectSameResult(single->solve(), batch->solve(), name + " after rejected ranges");
  }
}

// The default implementation is exactly the loop: one single-setter call per entry, in order.
TEST(BatchBoundUpdate, DefaultImplementationCallsTheSingleSetterPerEntryInOrder) {
  ForwardingSolver s(lp::makeSolver("simplex"));
  s.load(smallModel());
  const std::vector<double> lo = {-1, -2, -3}, up = {1, 2, 3};
  s.setRowBoundsRange(1, 3, lo.data(), up.data());
  s.setColBoundsRange(0, 2, lo.data(), up.data());
  EXPECT_EQ(s.rowCalls, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(s.colCalls, (std::vector<int>{0, 1}));
}

// ---- TrackingLp through the batched setters ------------------------------------------------

constexpr double kDt = 1e-3;

// n-th order integrator chain (Δ = e_n dt) with some finite and some infinite state bounds and a
// tight bound on state 1 (untouched by Δ), so that state boxes open and close during the run.
lp::TrackingLpSpec chainSpec(lp::TrackingFormulation f, int n) {  // n >= 4
  lp::TrackingLpSpec s;
  s.formulation = f;
  s.delta.resize(n, 1);
  s.delta.insert(n - 1, 0) = kDt;
  s.delta.makeCompressed();
  s.weights = Eigen::VectorXd::Ones(n);
  s.uLower = Eigen::VectorXd::Constant(1, -10.0);
  s.uUpper = Eigen::VectorXd::Constant(1, 10.0);
  s.xLower = Eigen::VectorXd::Constant(n, -1e6);
  s.xUpper = Eigen::VectorXd::Constant(n, 1e6);
  s.xLower[0] = -4.0;  // violated by p_1 when |5 sin t| > 4 (LP infeasible there)
  s.xUpper[0] = 4.5;
  s.xLower[2] = -kInf;  // free below
  s.xUpper[3] = kInf;   // free above
  return s;
}

// Chain data of sample k (p = Φ x_d(k) with the exact zero-order hold, x_t = x_d(k)); every
// fifth sample repeats the previous one (no row changes at all).
void chainSample(int n, int k, Eigen::VectorXd* p, Eigen::VectorXd* target) {
  const int kk = k % 5 == 4 ? k - 1 : k;
  const double t = 0.05 * kk;
  Eigen::VectorXd xd(n);
  for (int i = 0; i < n; ++i) xd[i] = 5.0 * std::sin(t + i * M_PI / 2);
  p->resize(n);
  for (int i = 0; i < n; ++i) {
    double s = 0.0, c = 1.0;
    for (int m = 0; i + m < n; ++m) {
      s += c * xd[i + m];
      c *= kDt / (m + 1);
    }
    (*p)[i] = s;
  }
  *target = xd;
}

// The documented compact-form data of a sample (lp/tracking/TrackingLp.h), computed here independently.
void expectCompactBounds(const lp::TrackingLpSpec& spec, const Eigen::VectorXd& p,
                         const Eigen::VectorXd& target, const Model& model, int k) {
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(model.rowLower[i], p[i] - target[i]) << "sample " << k << " row " << i;
    ASSERT_EQ(model.rowUpper[i], p[i] - target[i]) << "sample " << k << " row " << i;
    const double th = spec.xLower[i], la = spec.xUpper[i], xt = target[i];
    const bool untouched = i != n - 1;
    double ePlusLo = 0, ePlusUp = kInf, eMinusLo = 0, eMinusUp = kInf;
    if (!(untouched && th <= p[i] && p[i] <= la)) {
      ePlusLo = std::max(0.0, th - xt);
      ePlusUp = std::max(0.0, la - xt);
      eMinusLo = std::max(0.0, xt - la);
      eMinusUp = std::max(0.0, xt - th);
    }
    ASSERT_EQ(model.colLower[i], ePlusLo) << "sample " << k << " e+ " << i;
    ASSERT_EQ(model.colUpper[i], ePlusUp) << "sample " << k << " e+ " << i;
    ASSERT_EQ(model.colLower[n + i], eMinusLo) << "sample " << k << " e- " << i;
    ASSERT_EQ(model.colUpper[n + i], eMinusUp) << "sample " << k << " e- " << i;
  }
}

// Batched (lp::Simplex's override) vs single setters (the default loop into lp::Simplex): the
// same u, objective, status and pivots on every sample, both forms; the compact model holds the
// documented bounds; only changed rows are sent; the solver's answer is that of a cold solve of
// TrackingLp::model() (so solver and model never drift apart).
TEST(BatchBoundUpdate, TrackingLpThroughTheBatchedSettersMatchesTheSingleSetters) {
  const int n = 6;
  for (auto f : {lp::TrackingFormulation::kCompact, lp::TrackingFormulation::kStandard}) {
    const lp::TrackingLpSpec spec = chainSpec(f, n);
    lp::TrackingLp batched(spec, lp::makeSolver("simplex"));
    auto forwarding = std::make_unique<ForwardingSolver>(lp::makeSolver("simplex"));
    ForwardingSolver* calls = forwarding.get();
    lp::TrackingLp single(spec, std::move(forwarding));
    Eigen::VectorXd p, target, uBatched(1), uSingle(1), pPrev, targetPrev;
    int infeasible = 0, feasible = 0;
    for (int k = 0; k < 130; ++k) {
      chainSample(n, k, &p, &target);
      calls->rowCalls.clear();
      const lp::TrackingSolution a = batched.solve(p, target, &uBatched);
      const lp::TrackingSolution b = single.solve(p, target, &uSingle);
      const std::string what = std::string(lp::toString(f)) + " sample " + std::to_string(k);
      ASSERT_EQ(a.status, b.status) << what;
      EXPECT_EQ(a.iterations, b.iterations) << what;
      EXPECT_EQ(a.objective, b.objective) << what;
      EXPECT_EQ(uBatched[0], uSingle[0]) << what;
      (a.status == Status::kOptimal ? feasible : infeasible) += 1;
      if (k > 0 && p == pPrev && target == targetPrev) {
        EXPECT_TRUE(calls->rowCalls.empty()) << what << ": unchanged rows were sent";
      }
      if (f == lp::TrackingFormulation::kCompact) {
        expectCompactBounds(spec, p, target, batched.model(), k);
      }
      lp::Simplex cold;
      cold.load(batched.model());
      const Result r = cold.solve();
      ASSERT_EQ(r.status, a.status) << what;
      if (r.status == Status::kOptimal) {
        EXPECT_NEAR(r.objective, a.objective, 1e-9 * (1 + std::fabs(r.objective))) << what;
      }
      pPrev = p;
      targetPrev = target;
    }
    EXPECT_GT(infeasible, 5) << "the run must close and reopen state 1's boxes";
    EXPECT_GT(feasible, 50);
  }
}

// A setter that throws mid-run (p − x_t overflows to +inf in row 1) leaves the solver with the
// rows before it only; the next sample must resend everything. The sample after the bad one
// repeats the bad sample's data in every other row, which an update of only the "changed" rows
// would skip: its answer must still be the cold solve's.
TEST(BatchBoundUpdate, TrackingLpResendsAllDataAfterASetterThrew) {
  const int n = 5;
  for (auto f : {lp::TrackingFormulation::kCompact, lp::TrackingFormulation::kStandard}) {
    lp::TrackingLpSpec spec = chainSpec(f, n);
    spec.xLower = Eigen::VectorXd::Constant(n, -kInf);
    spec.xUpper = Eigen::VectorXd::Constant(n, kInf);
    lp::TrackingLp lpm(spec, lp::makeSolver("simplex"));
    Eigen::VectorXd p, target, u(1);
    chainSample(n, 0, &p, &target);
    ASSERT_EQ(lpm.solve(p, target, &u).status, Status::kOptimal);
    Eigen::VectorXd pBad, targetBad;
    chainSample(n, 7, &pBad, &targetBad);
    pBad[1] = 1e308;
    targetBad[1] = -1e308;
    const std::string message =
        invalidArgumentMessage([&] { lpm.solve(pBad, targetBad, &u); });
    EXPECT_NE(message.find("R1"), std::string::npos) << message;  // the row is named
    Eigen::VectorXd pNext = pBad, targetNext = targetBad;
    chainSample(n, 0, &p, &target);
    pNext[1] = p[1];
    targetNext[1] = target[1];
    const lp::TrackingSolution s = lpm.solve(pNext, targetNext, &u);
    lp::TrackingLp fresh(spec, lp::makeSolver("simplex"));
    Eigen::VectorXd uFresh(1);
    const lp::TrackingSolution expected = fresh.solve(pNext, targetNext, &uFresh);
    ASSERT_EQ(s.status, expected.status) << lp::toString(f);
    EXPECT_NEAR(s.objective, expected.objective, 1e-9 * (1 + std::fabs(expected.objective)))
        << lp::toString(f);
    EXPECT_NEAR(u[0], uFresh[0], 1e-9) << lp::toString(f);
  }
}

// Non-finite sample data is rejected before anything is written (the check runs branch-free over
// both vectors): every position, in p and in x_t, even and odd n (the pairwise loop and its
// tail), naming the state; the model keeps the previous sample's data.
TEST(BatchBoundUpdate, TrackingLpRejectsNonFiniteSampleDataBeforeAnyUpdate) {
  for (int n : {4, 5})  // chainSpec needs n >= 4
    for (auto f : {lp::TrackingFormulation::kCompact, lp::TrackingFormulation::kStandard}) {
      lp::TrackingLp lpm(chainSpec(f, n), lp::makeSolver("simplex"));
      Eigen::VectorXd p, target, u(1);
      chainSample(n, 3, &p, &target);
      ASSERT_EQ(lpm.solve(p, target, &u).status, Status::kOptimal);
      const Model before = lpm.model();
      for (int i = 0; i < n; ++i)
        for (double bad : {kInf, -kInf, std::nan("")})
          for (bool inTarget : {false, true}) {
            Eigen::VectorXd pb = p, tb = target;
            (inTarget ? tb : pb)[i] = bad;
            const std::string message = invalidArgumentMessage([&] { lpm.solve(pb, tb, &u); });
            EXPECT_NE(message.find("state " + std::to_string(i)), std::string::npos) << message;
            EXPECT_EQ(lpm.model().rowLower, before.rowLower);
            EXPECT_EQ(lpm.model().colLower, before.colLower);
          }
    }
}

}  // namespace
