// Netlib instances (tests/data/*.mps, optima from ../shared/lp-instances/README.md, agreed by
// GLPK 5.0 and CLP 1.17): cold solves, warm solves from the basis of a perturbed problem (in a
// fresh solver via setBasis and in place via the setters), and an infeasible variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "lp/model/KktCheck.h"
#include "lp/model/MpsReader.h"
#include "lp/simplex/Simplex.h"

namespace {

struct Instance {
  const char* file;
  double optimum;
};

// Values as printed in the instance README (ten significant digits or fewer).
const Instance kInstances[] = {
    {"smalllp.mps", 54.0},           {"afiro.mps", -464.7531429},
    {"adlittle.mps", 225494.9632},   {"israel.mps", -896644.8219},
    {"standata.mps", 1257.6995},     {"scrs8.mps", 904.2969538},
    {"stair.mps", -251.2669512},     {"etamacro.mps", -755.7152333},
    {"25fv47.mps", 5501.845888},
};

constexpr double kRelTol = 1e-6;
constexpr double kKktTol = 1e-9;

std::string path(const char* file) { return std::string(LPCTL_TEST_DATA_DIR) + "/" + file; }

double relError(double value, double reference) {
  return std::fabs(value - reference) / std::max(1.0, std::fabs(reference));
}

void expectOptimal(const lp::Model& model, const lp::Result& r, double optimum,
                   const std::string& what) {
  ASSERT_EQ(r.status, lp::Status::kOptimal) << what << ": " << r.message;
  EXPECT_LE(relError(r.objective, optimum), kRelTol)
      << what << ": objective " << r.objective << " vs " << optimum;
  const lp::KktReport k = lp::checkKkt(model, r);
  EXPECT_LE(k.maxViolation(), kKktTol) << what << ": " << k.summary();
}

class Netlib : public ::testing::TestWithParam<Instance> {};

TEST_P(Netlib, ColdSolveReachesTheKnownOptimum) {
  const Instance inst = GetParam();
  const lp::Model model = lp::readMps(path(inst.file));
  lp::Simplex s;
  s.load(model);
  const auto t0 = std::chrono::steady_clock::now();
  const lp::Result r = s.solve();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[netlib] %-13s %4d x %-5d cold: %5d iterations (dual %d, primal %d), %8.2f ms\n",
              inst.file, model.numRows(), model.numCols(), r.iterations, s.stats().dualIterations,
              s.stats().primalIterations, ms);
  expectOptimal(model, r, inst.optimum, std::string(inst.file) + " cold");
  // A second solve from the optimal basis needs no pivot.
  const lp::Result again = s.solve();
  expectOptimal(model, again, inst.optimum, std::string(inst.file) + " re-solve");
  EXPECT_EQ(again.iterations, 0);
}

// Perturb the non-zero costs by up to 1e-3 relative (an additive change can open an unbounded ray:
// scrs8 and stair then become unbounded, in GLPK and CLP too), solve, then start the original problem from that
// basis — in a fresh solver (setBasis) and in place (setCost back on the same solver).
TEST_P(Netlib, WarmStartFromPerturbedCostBasis) {
  const Instance inst = GetParam();
  const lp::Model model = lp::readMps(path(inst.file));
  lp::Model perturbed = model;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& c : perturbed.cost) c = c * (1.0 + 1e-3 * u(gen));
  lp::Simplex s;
  s.load(perturbed);
  const lp::Result rp = s.solve();
  ASSERT_EQ(rp.status, lp::Status::kOptimal) << rp.message;

  lp::Simplex fresh;
  fresh.load(model);
  fresh.setBasis(rp.basis);
  const lp::Result rw = fresh.solve();
  std::printf("[netlib] %-13s warm from perturbed costs: %d iterations\n", inst.file, rw.iterations);
  expectOptimal(model, rw, inst.optimum, std::string(inst.file) + " warm (setBasis)");

  for (int j = 0; j < model.numCols(); ++j) s.setCost(j, model.cost[j]);
  const lp::Result ri = s.solve();
  expectOptimal(model, ri, inst.optimum, std::string(inst.file) + " warm (in place)");
}

// Loosen the inequality rows' bounds by a small random amount (a relaxation: stays feasible and
// bounded), solve, then restore the bounds in place: the dual simplex path of the controller.
TEST_P(Netlib, WarmStartFromPerturbedBoundsBasis) {
  const Instance inst = GetParam();
  const lp::Model model = lp::readMps(path(inst.file));
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  lp::Simplex s;
  s.load(model);
  for (int i = 0; i < model.numRows(); ++i) {
    const double lo = model.rowLower[i], hi = model.rowUpper[i];
    if (lo == hi) continue;
    const double lo2 = std::isfinite(lo) ? lo - 2e-2 * (1.0 + std::fabs(lo)) * u(gen) : lo;
    const double hi2 = std::isfinite(hi) ? hi + 2e-2 * (1.0 + std::fabs(hi)) * u(gen) : hi;
    s.setRowBounds(i, lo2, hi2);
  }
  const lp::Result rp = s.solve();
  ASSERT_EQ(rp.status, lp::Status::kOptimal) << rp.message;
  for (int i = 0; i < model.numRows(); ++i) s.setRowBounds(i, model.rowLower[i], model.rowUpper[i]);
  const lp::Result rw = s.solve();
  std::printf("[netlib] %-13s warm from relaxed bounds: %d iterations (dual %d, primal %d)\n",
              inst.file, rw.iterations, s.stats().dualIterations, s.stats().primalIterations);
  expectOptimal(model, rw, inst.optimum, std::string(inst.file) + " warm (bounds)");

  lp::Simplex fresh;
  fresh.load(model);
  fresh.setBasis(rp.basis);
  expectOptimal(model, fresh.solve(), inst.optimum, std::string(inst.file) + " warm (setBasis)");
}

INSTANTIATE_TEST_SUITE_P(Instances, Netlib, ::testing::ValuesIn(kInstances),
                         [](const ::testing::TestParamInfo<Instance>& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return "n" + name;
                         });

// afiro plus a copy of one of its rows with bounds disjoint from the original's: infeasible, and
// reported so (not as a point).
TEST(NetlibInfeasible, AfiroWithContradictoryRowCopy) {
  lp::Model model = lp::readMps(path("afiro.mps"));
  lp::Simplex s;
  s.load(model);
  ASSERT_EQ(s.solve().status, lp::Status::kOptimal);
  int copied = 0;
  for (int r = 0; r < model.numRows() && copied < 3; ++r) {
    const double lo = model.rowLower[r], hi = model.rowUpper[r];
    const int i = std::isfinite(hi) ? model.addRow(hi + 1.0, lp::kInf) : model.addRow(-lp::kInf, lo - 1.0);
    for (int j = 0; j < model.numCols(); ++j) {
      const int p = model.A.find(r, j);
      if (p >= 0) model.setCoefficient(i, j, model.A.value[p]);
    }
    ++copied;
  }
  lp::Simplex cold;
  cold.load(model);
  const lp::Result r = cold.solve();
  EXPECT_EQ(r.status, lp::Status::kInfeasible) << r.message;
  EXPECT_TRUE(r.x.empty());
}

}  // namespace
