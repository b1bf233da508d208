// lp::HorizonLp's G and dynamics rows (issue 20): writeSample forms h − G t(j) and Φ x(k),
// Φ t(j−1) as one pass over the stored entries (one wall row accumulated in a register).
// Property: after every solve the G rows' upper bounds are, bit for bit, h_g minus each
// G_gi t_i(j) in G's storage order (column i outer, its entries inner: the loops the passes
// replaced), and the dynamics rows' right-hand sides (Φ v)_i + c_i − t_i(j) with Φ v summed in
// storage order from 0.0, a zero v_k skipping its column; for one and for three G rows, with
// stored zeros, −0.0 targets and states and magnitudes that cancel (1e16 − 1e16: another order
// of the subtractions gives another result), on random data over many samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "lp/solver/Solver.h"
#include "lp/tracking/HorizonLp.h"
#include "tests/lp/HorizonPlants.h"

namespace {

using horizon_test::ArmLike;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Φ v in storage order, a zero v_k skipping column k (HorizonLp's multiply).
std::vector<double> product(const Eigen::SparseMatrix<double>& M, const double* v) {
  std::vector<double> y(static_cast<std::size_t>(M.rows()), 0.0);
  for (int k = 0; k < M.outerSize(); ++k) {
    if (v[k] == 0.0) continue;
    for (int p = M.outerIndexPtr()[k]; p < M.outerIndexPtr()[k + 1]; ++p)
      y[M.innerIndexPtr()[p]] += M.valuePtr()[p] * v[k];
  }
  return y;
}

// h − G t(j) with the subtractions in G's storage order, per row g.
std::vector<double> reference(const Eigen::SparseMatrix<double>& G, const Eigen::VectorXd& h,
                              const Eigen::MatrixXd& t, int j) {
  std::vector<double> out(h.data(), h.data() + h.size());
  for (int i = 0; i < G.outerSize(); ++i)
    for (int p = G.outerIndexPtr()[i]; p < G.outerIndexPtr()[i + 1]; ++p)
      out[G.innerIndexPtr()[p]] -= G.valuePtr()[p] * t(i, j);
  return out;
}

void runConstraintRows(int mG, unsigned seed) {
  const int H = 6, n = 4, samples = 150;
  const double dtPred = 5e-3;
  Eigen::VectorXd x = ArmLike::reference(0), c;
  Eigen::MatrixXd phi, delta;
  ArmLike::model(x, dtPred, &phi, &delta, &c);
  std::mt19937_64 rng(seed);
  // G's pattern: every state in some row, one stored zero, a row with entries on three states.
  std::vector<Eigen::Triplet<double>> entries;
  for (int g = 0; g < mG; ++g)
    for (int i = 0; i < n; ++i)
      if (g == 0 || (i + g) % 2 == 0) entries.emplace_back(g, i, 1.0 + g + i);
  Eigen::SparseMatrix<double> G(mG, n);
  G.setFromTriplets(entries.begin(), entries.end());
  G.makeCompressed();
  phi(0, 1) = 1e-4;  // stored entries in every column: Φ's values below are drawn
  phi(2, 3) = 1e-4;
  Eigen::MatrixXd wallRow;
  lp::HorizonLpSpec spec =
      horizon_test::armLikeWallSpec(H, dtPred, x, phi, delta, /*factored=*/false, &wallRow);
  spec.constraints = G;  // this test's G rows in place of the one wall row
  lp::HorizonLp lpH(spec, lp::makeSolver("simplex"));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd targets(n, H);
  Eigen::VectorXd h(mG), u;
  std::vector<double> values(static_cast<std::size_t>(G.nonZeros()));
  int orderSensitive = 0;
  for (int k = 0; k < samples; ++k) {
    // Values: ordinary ones, a stored zero, and now and then 1e16 / 1 / −1e16 on row 0.
    for (std::size_t p = 0; p < values.size(); ++p) values[p] = unit(rng);
    if (k % 3 == 0) values[1] = 0.0;
    const bool cancel = k % 4 == 1;
    if (cancel) {  // row 0 holds states 0..3 in storage order: entries 0, then per column
      Eigen::SparseMatrix<double> probe = G;
      std::copy(values.begin(), values.end(), probe.valuePtr());
      int seen = 0;
      for (int i = 0; i < n; ++i)
        for (int p = probe.outerIndexPtr()[i]; p < probe.outerIndexPtr()[i + 1]; ++p)
          if (probe.innerIndexPtr()[p] == 0)
            values[static_cast<std::size_t>(p)] = seen++ == 0 ? 1e16 : seen == 2 ? 1.0 : -1e16;
    }
    lpH.setConstraintValues(values.data());
    // Φ: ordinary values, an exact zero, and 1e16 / −1e16 beside 1 in one row.
    Eigen::SparseMatrix<double> phiNow = lpH.spec().phi;
    for (int p = 0; p < phiNow.nonZeros(); ++p) phiNow.valuePtr()[p] = unit(rng);
    if (k % 3 == 2) phiNow.valuePtr()[0] = 0.0;
    if (cancel) {
      Eigen::SparseMatrix<double> full = phiNow;
      full.coeffRef(0, 0) = 1e16;
      full.coeffRef(0, 1) = 1.0;
      full.coeffRef(0, 3) = -1e16;
      if (full.nonZeros() == phiNow.nonZeros()) phiNow = full;  // only on the pattern
    }
    lpH.setPhiValues(phiNow.valuePtr());
    for (int i = 0; i < n; ++i) x[i] = (k + i) % 5 == 0 ? ((k % 2) ? -0.0 : 0.0) : unit(rng);
    if (cancel) x.setOnes();
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < n; ++i) {
        targets(i, j) = 1e-2 * unit(rng);
        if ((i + j + k) % 7 == 0) targets(i, j) = -0.0;
        if (cancel) targets(i, j) = 1.0;
      }
    for (int g = 0; g < mG; ++g) h[g] = (k % 5 == 0) ? -0.0 : 0.3 + 0.1 * unit(rng);
    lp::HorizonSample sample;
    sample.x = &x;
    sample.targets = &targets;
    sample.c = &c;
    sample.h = &h;
    lpH.solve(sample, &u);
    // The G rows: the only rows without a lower bound, in the order (j, g).
    const lp::Model& model = lpH.model();
    std::vector<int> gRows;
    for (int i = 0; i < static_cast<int>(model.rowLower.size()); ++i)
      if (model.rowLower[i] == -std::numeric_limits<double>::infinity()) gRows.push_back(i);
    ASSERT_EQ(static_cast<int>(gRows.size()), H * mG);
    Eigen::SparseMatrix<double> current = G;
    std::copy(values.begin(), values.end(), current.valuePtr());
    for (int j = 0; j < H; ++j) {
      const std::vector<double> want = reference(current, h, targets, j);
      for (int g = 0; g < mG; ++g) {
        const double got = model.rowUpper[static_cast<std::size_t>(gRows[j * mG + g])];
        ASSERT_TRUE(sameBits(got, want[g]))
            << "sample " << k << " step " << j << " row " << g << ": " << got << " vs " << want[g];
      }
      // The same subtractions in reverse storage order differ somewhere: the data can tell
      // the orders apart.
      std::vector<double> reversed(h.data(), h.data() + h.size());
      for (int p = static_cast<int>(current.nonZeros()) - 1; p >= 0; --p) {
        int i = 0;
        while (current.outerIndexPtr()[i + 1] <= p) ++i;
        reversed[current.innerIndexPtr()[p]] -= current.valuePtr()[p] * targets(i, j);
      }
      for (int g = 0; g < mG; ++g) orderSensitive += !sameBits(reversed[g], want[g]);
    }
    // The dynamics rows: the equality rows, in the order (j, i).
    std::vector<int> dynRows;
    for (int i = 0; i < static_cast<int>(model.rowLower.size()); ++i)
      if (model.rowLower[i] == model.rowUpper[i]) dynRows.push_back(i);
    ASSERT_EQ(static_cast<int>(dynRows.size()), H * n);
    for (int j = 0; j < H; ++j) {
      const std::vector<double> w = product(phiNow, j == 0 ? x.data() : targets.col(j - 1).data());
      for (int i = 0; i < n; ++i) {
        const double want = w[i] + c[i] - targets(i, j);
        const double got = model.rowUpper[static_cast<std::size_t>(dynRows[j * n + i])];
        ASSERT_TRUE(sameBits(got, want))
            << "sample " << k << " step " << j << " state " << i << ": " << got << " vs " << want;
      }
    }
  }
  EXPECT_GT(orderSensitive, 0);  // the data can tell the order apart
}

TEST(HorizonLpConstraintRows, OneGRowAndTheDynamicsRowsAreStorageOrderSums) { runConstraintRows(1, 21); }
TEST(HorizonLpConstraintRows, ThreeGRowsAndTheDynamicsRowsAreStorageOrderSums) { runConstraintRows(3, 22); }

}  // namespace
