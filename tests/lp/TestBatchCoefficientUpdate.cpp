// Solver::setCoefficients (the batched coefficient setter with position hints) against the single
// setCoefficient calls it replaces in the tracking LP's per-sample update: the same solver state
// (checked through complete, bit-for-bit solve results over sequences of random changes and
// solves, on models with split twins so that twin breaking is exercised, and with right, wrong
// and missing hints), the same error after applying the entries before a bad one, and the base
// class default (a loop over setCoefficient in order). The same for Solver::setCoefficientList
// (the changes as indices into a registered list of entries), across reloads too.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "lp/model/Model.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"
#include "tests/lp/RandomLp.h"
#include "tests/lp/ResultEquality.h"

namespace {

using lp::Model;
using lp::Result;
using lp::Status;
using lp_test::expectSameResult;

// Forwards everything to an inner solver except setCoefficients (the base default runs) and
// records the single setCoefficient calls.
class ForwardingSolver final : public lp::Solver {
 public:
  explicit ForwardingSolver(std::unique_ptr<lp::Solver> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return "forwarding-" + inner_->name(); }
  void load(const Model& model) override { inner_->load(model); }
  void setOptions(const lp::SolverOptions& o) override { inner_->setOptions(o); }
  void setRowBounds(int row, double lo, double up) override { inner_->setRowBounds(row, lo, up); }
  void setColBounds(int col, double lo, double up) override { inner_->setColBounds(col, lo, up); }
  void setCost(int col, double c) override { inner_->setCost(col, c); }
  void setCoefficient(int row, int col, double v) override {
    calls.push_back({row, col});
    inner_->setCoefficient(row, col, v);
  }
  void setBasis(const lp::Basis& b) override { inner_->setBasis(b); }
  Result solve() override { return inner_->solve(); }
  Status solveInPlace(double* objective, int* iterations) override {
    return inner_->solveInPlace(objective, iterations);
  }
  double primalValue(int col) const override { return inner_->primalValue(col); }

  std::vector<std::pair<int, int>> calls;

 private:
  std::unique_ptr<lp::Solver> inner_;
};

// A random optimal LP with negated copies (split twins, as e⁺/e⁻) of its first few columns.
Model modelWithTwins(int index) {
  lp::testlp::RandomLpSpec spec = lp::testlp::specForIndex(index, 20261224);
  spec.kind = lp::testlp::LpKind::kOptimal;
  Model model = lp::testlp::makeRandomLp(spec, 9100 + index).model;
  const int twins = std::min(3, model.numCols());
  for (int j = 0; j < twins; ++j) {
    std::vector<int> rows;
    std::vector<double> values;
    for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p) {
      rows.push_back(model.A.rowIndex[p]);
      values.push_back(-model.A.value[p]);
    }
    model.addColumn(std::fabs(model.cost[j]) + 1.0, 0.0, 10.0, rows, values);
  }
  return model;
}

struct Change {
  int row, col, pos;
  double value;
};

// Random changes in random order: most entries scaled a little (the per-sample kind), some left
// unchanged, some set to the twin's negation of a changed value (a twin that stays a twin).
std::vector<Change> randomChanges(std::mt19937_64& gen, const Model& model) {
  std::vector<Change> out;
  const int nnz = model.A.numNonzeros();
  if (nnz == 0) return out;
  const int count = static_cast<int>(gen() % (nnz + 1));
  std::uniform_real_distribution<double> scale(0.9, 1.1);
  for (int k = 0; k < count; ++k) {
    const int p = static_cast<int>(gen() % nnz);
    int col = 0;
    while (model.A.colStart[col + 1] <= p) ++col;
    double v = model.A.value[p];
    if (gen() % 5 != 0) v *= scale(gen);
    out.push_back({model.A.rowIndex[p], col, p, v});
  }
  return out;
}

// A list of every entry of model's pattern in storage order (entry t is position t), with the
// right hints (wrong ones when `wrongHints`: the solver must resolve them).
int registerAllEntries(lp::Solver& solver, const Model& model, bool wrongHints) {
  std::vector<int> rows, cols, pos;
  for (int j = 0; j < model.numCols(); ++j)
    for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p) {
      rows.push_back(model.A.rowIndex[p]);
      cols.push_back(j);
      pos.push_back(wrongHints ? (p * 7 + 3) % (model.A.numNonzeros() + 1) : p);
    }
  return solver.addCoefficientList(static_cast<int>(rows.size()), rows.data(), cols.data(),
                                   pos.data());
}

// useList: the batch solver gets each round's changes through setCoefficientList (entry indices
// = storage positions) instead of setCoefficients, and both solvers are reloaded now and then
// (the list must be re-resolved by load()).
void replay(int instances, int rounds, bool useList = false) {
  for (int index = 0; index < instances; ++index) {
    Model model = modelWithTwins(index);
    lp::Simplex single, batch;
    lp::SolverOptions options;
    options.iterationLimit = 5000;
    single.setOptions(options);
    batch.setOptions(options);
    single.load(model);
    batch.load(model);
    const int list = useList ? registerAllEntries(batch, model, index % 2 == 1) : -1;
    expectSameResult(single.solve(), batch.solve(), "first solve " + std::to_string(index));
    std::mt19937_64 gen(index);
    for (int round = 0; round < rounds; ++round) {
      std::vector<Change> changes = randomChanges(gen, model);
      std::vector<int> rows, cols, pos;
      std::vector<double> values;
      const unsigned hints = gen() % 4;  // 0, 1: right hints; 2: some wrong; 3: none
      for (const Change& c : changes) {
        single.setCoefficient(c.row, c.col, c.value);
        model.A.value[c.pos] = c.value;
        rows.push_back(c.row);
        cols.push_back(c.col);
        int p = c.pos;
        if (hints == 2 && gen() % 2) p = static_cast<int>(gen() % (model.A.numNonzeros() + 2)) - 1;
        pos.push_back(p);
        values.push_back(c.value);
      }
      if (useList) {
        std::vector<int> entries;
        for (const Change& c : changes) entries.push_back(c.pos);
        batch.setCoefficientList(list, static_cast<int>(changes.size()), entries.data(),
                                 values.data());
      } else {
        batch.setCoefficients(static_cast<int>(changes.size()), rows.data(), cols.data(),
                              hints == 3 ? nullptr : pos.data(), values.data());
      }
      // Bound moves too, so that the bases (and the factor-update paths) vary.
      if (gen() % 2 && model.numRows() > 0) {
        const int i = static_cast<int>(gen() % model.numRows());
        const double lo = model.rowLower[i], up = model.rowUpper[i];
        if (std::isfinite(lo) && std::isfinite(up)) {
          const double s = 0.25 * (up - lo);
          single.setRowBounds(i, lo + s, up);
          batch.setRowBounds(i, lo + s, up);
          model.rowLower[i] = lo + s;
        }
      }
      if (useList && round % 10 == 9) {  // a reload (the cold mode's call): same model in both
        single.load(model);
        batch.load(model);
      }
      const std::string what = "instance " + std::to_string(index) + " round " +
                               std::to_string(round);
      if (round % 3 == 2) {  // the controller's call: solveInPlace, values read one by one
        double oa = 0.0, ob = 0.0;
        int ia = 0, ib = 0;
        ASSERT_EQ(single.solveInPlace(&oa, &ia), batch.solveInPlace(&ob, &ib)) << what;
        EXPECT_EQ(oa, ob) << what;
        EXPECT_EQ(ia, ib) << what;
        for (int j = 0; j < model.numCols(); ++j)
          EXPECT_EQ(single.primalValue(j), batch.primalValue(j)) << what;
        EXPECT_EQ(single.stats().twinExchanges, batch.stats().twinExchanges) << what;
        EXPECT_EQ(single.stats().refactorizations, batch.stats().refactorizations) << what;
      } else {
        expectSameResult(single.solve(), batch.solve(), what);
      }
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(BatchCoefficientUpdate, SimplexBatchLeavesTheSameStateAsTheSingleSetter) { replay(60, 30); }

TEST(BatchCoefficientUpdate, SimplexListLeavesTheSameStateAsTheSingleSetter) {
  replay(60, 30, /*useList=*/true);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(BatchCoefficientUpdate, BadEntryThrowsTheSingleSettersErrorAfterApplyingTheEntriesBefore) {
  const Model model = modelWithTwins(3);
  ASSERT_GE(model.A.numNonzeros(), 2);
  int col1 = 0;
  while (model.A.colStart[col1 + 1] <= 1) ++col1;
  const int rows0 = model.A.rowIndex[0], rows1 = model.A.rowIndex[1];
  // A missing entry: the row that column 0 does not hold, if any; and out-of-range / NaN.
  int missingRow = -1;
  for (int i = 0; i < model.numRows() && missingRow < 0; ++i)
    if (model.A.find(i, 0) < 0) missingRow = i;
  struct Bad {
    int row, col;
    double value;
  };
  std::vector<Bad> bads = {{model.numRows(), 0, 1.0}, {0, -1, 1.0}, {rows0, 0, std::nan("")}};
  if (missingRow >= 0) bads.push_back({missingRow, 0, 1.0});
  for (const Bad& bad : bads) {
    lp::Simplex single, batch;
    single.load(model);
    batch.load(model);
    single.solve();
    batch.solve();
    const double v0 = model.A.value[0] * 1.05, v1 = model.A.value[1] * 0.95;
    single.setCoefficient(rows0, 0, v0);
    single.setCoefficient(rows1, col1, v1);
    const std::string expected = errorOf([&] { single.setCoefficient(bad.row, bad.col, bad.value); });
    ASSERT_NE(expected, "no error");
    const int rows[] = {rows0, rows1, bad.row, rows0};
    const int cols[] = {0, col1, bad.col, 0};
    const int pos[] = {0, 1, 0, 0};
    const double values[] = {v0, v1, bad.value, 2.0 * v0};
    EXPECT_EQ(errorOf([&] { batch.setCoefficients(4, rows, cols, pos, values); }), expected);
    expectSameResult(single.solve(), batch.solve(), expected);
  }
  lp::Simplex s;
  s.load(model);
  const int r = 0, c = 0;
  const double v = 1.0;
  EXPECT_NE(errorOf([&] { s.setCoefficients(-1, &r, &c, nullptr, &v); }), "no error");
  EXPECT_NE(errorOf([&] { s.setCoefficients(1, nullptr, &c, nullptr, &v); }), "no error");
  EXPECT_EQ(errorOf([&] { s.setCoefficients(0, nullptr, nullptr, nullptr, nullptr); }), "no error");
}

TEST(BatchCoefficientUpdate, ListErrorsAreTheSingleSettersAfterApplyingTheEntriesBefore) {
  const Model model = modelWithTwins(3);
  ASSERT_GE(model.A.numNonzeros(), 2);
  int col1 = 0;
  while (model.A.colStart[col1 + 1] <= 1) ++col1;
  const int rows0 = model.A.rowIndex[0], rows1 = model.A.rowIndex[1];
  const double v0 = model.A.value[0] * 1.05, v1 = model.A.value[1] * 0.95;
  for (const bool viaDefault : {false, true}) {
    const std::string label = viaDefault ? "default" : "simplex";
    // A NaN value: the single setter's message, the entries before it set.
    lp::Simplex single;
    single.load(model);
    single.solve();
    single.setCoefficient(rows0, 0, v0);
    single.setCoefficient(rows1, col1, v1);
    const std::string expected = errorOf([&] { single.setCoefficient(rows0, 0, std::nan("")); });
    std::unique_ptr<lp::Solver> listed =
        viaDefault ? std::unique_ptr<lp::Solver>(std::make_unique<ForwardingSolver>(std::make_unique<lp::Simplex>()))
                   : std::make_unique<lp::Simplex>();
    listed->load(model);
    listed->solve();
    const int id = registerAllEntries(*listed, model, false);
    const int entries[] = {0, 1, 0, 1};
    const double values[] = {v0, v1, std::nan(""), 2.0 * v1};
    EXPECT_EQ(errorOf([&] { listed->setCoefficientList(id, 4, entries, values); }), expected) << label;
    expectSameResult(single.solve(), listed->solve(), label);
    // Unknown ids, entry indices outside the list, negative counts and null arrays.
    const int bad[] = {model.A.numNonzeros()};
    const int negative[] = {-1};
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(id + 1, 1, entries, values); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(-1, 1, entries, values); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(id, 1, bad, values); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(id, 1, negative, values); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(id, -1, entries, values); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->setCoefficientList(id, 1, nullptr, values); }), "no error") << label;
    EXPECT_EQ(errorOf([&] { listed->setCoefficientList(id, 0, nullptr, nullptr); }), "no error") << label;
    EXPECT_NE(errorOf([&] { listed->addCoefficientList(-1, nullptr, nullptr, nullptr); }), "no error") << label;
  }
  // The in-house simplex refuses an entry outside the pattern when the list is registered, and a
  // list whose entries a reloaded model lacks when it is used.
  int missingRow = -1;
  for (int i = 0; i < model.numRows() && missingRow < 0; ++i)
    if (model.A.find(i, 0) < 0) missingRow = i;
  if (missingRow >= 0) {
    lp::Simplex s;
    s.load(model);
    const int col = 0;
    EXPECT_NE(errorOf([&] { s.addCoefficientList(1, &missingRow, &col, nullptr); }), "no error");
    const int id = registerAllEntries(s, model, false);
    Model other = model;
    std::vector<int> rows;
    std::vector<double> values;
    other.addColumn(1.0, 0.0, 1.0, rows, values);  // same rows, one more column
    s.load(other);
    const int entry = 0;
    const double v = v0;
    EXPECT_EQ(errorOf([&] { s.setCoefficientList(id, 1, &entry, &v); }), "no error");
    Model fewer = modelWithTwins(4);  // another pattern: some listed entries are missing
    s.load(fewer);
    bool allThere = true;
    for (int j = 0; j < model.numCols() && allThere; ++j)
      for (int p = model.A.colStart[j]; p < model.A.colStart[j + 1]; ++p)
        if (j >= fewer.numCols() || model.A.rowIndex[p] >= fewer.numRows() ||
            fewer.A.find(model.A.rowIndex[p], j) < 0)
          allThere = false;
    if (!allThere) {
      EXPECT_NE(errorOf([&] { s.setCoefficientList(id, 1, &entry, &v); }), "no error");
    }
  }
}

TEST(BatchCoefficientUpdate, DefaultListCallsTheSingleSetterPerSentEntryInOrder) {
  const Model model = modelWithTwins(5);
  ForwardingSolver forwarding(std::make_unique<lp::Simplex>());
  lp::Simplex direct;
  forwarding.load(model);
  direct.load(model);
  const int id = registerAllEntries(forwarding, model, true);
  std::mt19937_64 gen(43);
  Model work = model;
  for (int round = 0; round < 10; ++round) {
    const std::vector<Change> changes = randomChanges(gen, work);
    std::vector<int> entries;
    std::vector<double> values;
    for (const Change& c : changes) {
      entries.push_back(c.pos);
      values.push_back(c.value);
      direct.setCoefficient(c.row, c.col, c.value);
      work.A.value[c.pos] = c.value;
    }
    forwarding.calls.clear();
    forwarding.setCoefficientList(id, static_cast<int>(changes.size()), entries.data(),
                                  values.data());
    ASSERT_EQ(forwarding.calls.size(), changes.size());
    for (std::size_t k = 0; k < changes.size(); ++k) {
      EXPECT_EQ(forwarding.calls[k].first, changes[k].row);
      EXPECT_EQ(forwarding.calls[k].second, changes[k].col);
    }
    expectSameResult(forwarding.solve(), direct.solve(), "round " + std::to_string(round));
  }
}

TEST(BatchCoefficientUpdate, DefaultImplementationCallsTheSingleSetterPerEntryInOrder) {
  const Model model = modelWithTwins(5);
  ForwardingSolver forwarding(std::make_unique<lp::Simplex>());
  lp::Simplex direct;
  forwarding.load(model);
  direct.load(model);
  std::mt19937_64 gen(42);
  Model work = model;
  for (int round = 0; round < 10; ++round) {
    const std::vector<Change> changes = randomChanges(gen, work);
    std::vector<int> rows, cols, pos;
    std::vector<double> values;
    for (const Change& c : changes) {
      rows.push_back(c.row);
      cols.push_back(c.col);
      pos.push_back(c.pos);
      values.push_back(c.value);
      work.A.value[c.pos] = c.value;
    }
    forwarding.calls.clear();
    forwarding.setCoefficients(static_cast<int>(changes.size()), rows.data(), cols.data(),
                               pos.data(), values.data());
    direct.setCoefficients(static_cast<int>(changes.size()), rows.data(), cols.data(), pos.data(),
                           values.data());
    ASSERT_EQ(forwarding.calls.size(), changes.size());
    for (std::size_t k = 0; k < changes.size(); ++k) {
      EXPECT_EQ(forwarding.calls[k].first, rows[k]);
      EXPECT_EQ(forwarding.calls[k].second, cols[k]);
    }
    expectSameResult(forwarding.solve(), direct.solve(), "round " + std::to_string(round));
  }
}

TEST(BatchCoefficientUpdate, ReferenceSolversTakeTheDefaultPath) {
  const Model model = modelWithTwins(7);
  for (const std::string& name : lp::availableSolvers()) {
    auto single = lp::makeSolver(name);
    auto batch = lp::makeSolver(name);
    single->load(model);
    batch->load(model);
    std::mt19937_64 gen(7);
    Model work = model;
    for (int round = 0; round < 5; ++round) {
      const std::vector<Change> changes = randomChanges(gen, work);
      std::vector<int> rows, cols, pos;
      std::vector<double> values;
      for (const Change& c : changes) {
        single->setCoefficient(c.row, c.col, c.value);
        rows.push_back(c.row);
        cols.push_back(c.col);
        pos.push_back(c.pos);
        values.push_back(c.value);
        work.A.value[c.pos] = c.value;
      }
      batch->setCoefficients(static_cast<int>(changes.size()), rows.data(), cols.data(),
                             pos.data(), values.data());
      expectSameResult(single->solve(), batch->solve(), name + " round " + std::to_string(round));
    }
  }
}

// The tracking LP's use: the arm-like plant with factored inputs (K changes every sample, split
// e⁺/e⁻ columns, wall row), one HorizonLp on the in-house simplex (the batched setter) and one
// on the same simplex behind ForwardingSolver (the default: one setCoefficient per entry), over
// a closed-loop run. Every sample's status, objective, iterations and u agree bit for bit.
TEST(BatchCoefficientUpdate, HorizonLpThroughTheBatchedSetterMatchesTheSingleSetter) {
  using horizon_test::ArmLike;
  using horizon_test::sparse;
  const int H = 8, samples = 300;
  const double dtPred = 5e-3;
  Eigen::VectorXd x = ArmLike::reference(0), c, ua, ub;
  Eigen::MatrixXd phi, delta;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  Eigen::MatrixXd G;
  const lp::HorizonLpSpec spec =
      horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, /*factored=*/true, &G);
  lp::HorizonLp batch(spec, std::make_unique<lp::Simplex>());
  lp::HorizonLp single(spec, std::make_unique<ForwardingSolver>(std::make_unique<lp::Simplex>()));
  Eigen::MatrixXd targets(4, H);
  Eigen::VectorXd h(1);
  int pivoting = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * horizon_test::kDt;
    Eigen::MatrixXd p1, d1;
    Eigen::VectorXd c1;
    ArmLike::model(x, dtPred, &p1, &delta, &c);
    batch.setInputMap(ArmLike::massMatrix(x[1]));
    single.setInputMap(ArmLike::massMatrix(x[1]));
    if (k % 2 == 0) {
      G.leftCols(2) = ArmLike::endEffectorYGradient(x);
      batch.setConstraintMatrix(G);
      single.setConstraintMatrix(G);
    }
    const lp::HorizonSample sm = horizon_test::armLikeWallSample(x, G, t, dtPred, c, &targets, &h);
    const lp::HorizonSolution a = batch.solve(sm, &ua);
    const lp::HorizonSolution b = single.solve(sm, &ub);
    ASSERT_EQ(a.status, b.status) << "sample " << k;
    ASSERT_EQ(a.objective, b.objective) << "sample " << k;
    ASSERT_EQ(a.iterations, b.iterations) << "sample " << k;
    ASSERT_EQ(ua[0], ub[0]) << "sample " << k;
    ASSERT_EQ(ua[1], ub[1]) << "sample " << k;
    if (a.iterations > 0) ++pivoting;
    ArmLike::model(x, horizon_test::kDt, &p1, &d1, &c1);
    x = p1 * x + d1 * ua + c1;
  }
  EXPECT_GT(pivoting, 0) << "some samples pivot (the factor and twin paths are exercised)";
}

}  // namespace
