// Warm-start replay tests for lp::Simplex: the per-sample use of the controller (RHS changes in
// sequence on one solver object), checked answer by answer with the independent KKT check and
// against cold solves and brute-force minimisers; plus the zero-pivot and no-allocation contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "lp/model/KktCheck.h"
#include "lp/simplex/Simplex.h"
#include "tests/lp/AllocationCounter.h"

namespace {

using lptest::gAllocations;
using lptest::gCountAllocations;
using lp::kInf;
using lp::Model;
using lp::Result;
using lp::Simplex;
using lp::Status;

constexpr double kKktTol = 1e-9;

// Random LP with boxed columns; rows: equalities, ranges and one-sided rows centred on A x0.
struct RandomLp {
  Model model;
  std::vector<double> center;     // A x0 for the current x0
  std::vector<int> kind;          // 0 equality, 1 range, 2 ≤, 3 ≥
  std::vector<double> halfWidth;
};

RandomLp makeRandomLp(int rows, int cols, std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution present(0.25);
  RandomLp lp;
  for (int i = 0; i < rows; ++i) {
    lp.model.addRow(-kInf, kInf);
    lp.kind.push_back(i % 4);
    lp.halfWidth.push_back(0.1 + std::fabs(u(gen)));
  }
  for (int j = 0; j < cols; ++j) {
    std::vector<int> ri;
    std::vector<double> rv;
    for (int i = 0; i < rows; ++i)
      if (present(gen)) {
        ri.push_back(i);
        rv.push_back(u(gen));
      }
    lp.model.addColumn(u(gen), -2.0, 2.0, ri, rv);
  }
  return lp;
}

void setCenter(RandomLp& lp, const std::vector<double>& x0) {
  const lp::SparseMatrix& A = lp.model.A;
  lp.center.assign(lp.model.numRows(), 0.0);
  for (int j = 0; j < lp.model.numCols(); ++j)
    for (int p = A.colStart[j]; p < A.colStart[j + 1]; ++p)
      lp.center[A.rowIndex[p]] += A.value[p] * x0[j];
  for (int i = 0; i < lp.model.numRows(); ++i) {
    const double c = lp.center[i], h = lp.halfWidth[i];
    switch (lp.kind[i]) {
      case 0: lp.model.rowLower[i] = lp.model.rowUpper[i] = c; break;
      case 1: lp.model.rowLower[i] = c - h; lp.model.rowUpper[i] = c + h; break;
      case 2: lp.model.rowLower[i] = -kInf; lp.model.rowUpper[i] = c + h; break;
      default: lp.model.rowLower[i] = c - h; lp.model.rowUpper[i] = kInf; break;
    }
  }
}

// The RHS moves along a random walk of the interior point x0; each of the many solves is warm
// from the previous basis. Every answer must satisfy the KKT conditions and agree with a cold solve.
TEST(SimplexWarm, RhsReplayKeepsEveryAnswerOptimal) {
  std::mt19937 gen(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomLp lp = makeRandomLp(40, 60, gen);
  std::vector<double> x0(60);
  for (double& v : x0) v = 0.5 * u(gen);
  setCenter(lp, x0);
  Simplex warm;
  warm.load(lp.model);
  ASSERT_EQ(warm.solve().status, Status::kOptimal);
  long warmIterations = 0, primalIterations = 0;
  const int samples = 300;
  for (int k = 0; k < samples; ++k) {
    for (double& v : x0) v = std::clamp(v + 0.05 * u(gen), -1.5, 1.5);
    setCenter(lp, x0);
    for (int i = 0; i < lp.model.numRows(); ++i)
      warm.setRowBounds(i, lp.model.rowLower[i], lp.model.rowUpper[i]);
    const Result r = warm.solve();
    ASSERT_EQ(r.status, Status::kOptimal) << "sample " << k << ": " << r.message;
    const lp::KktReport kkt = lp::checkKkt(lp.model, r);
    ASSERT_LE(kkt.maxViolation(), kKktTol) << "sample " << k << ": " << kkt.summary();
    Simplex cold;
    cold.load(lp.model);
    const Result rc = cold.solve();
    ASSERT_EQ(rc.status, Status::kOptimal);
    EXPECT_NEAR(r.objective, rc.objective, 1e-9 * (1.0 + std::fabs(rc.objective))) << "sample " << k;
    warmIterations += r.iterations;
    primalIterations += warm.stats().primalIterations;
  }
  // Only the RHS changes: the basis stays dual feasible, so the dual simplex does the work.
  EXPECT_EQ(primalIterations, 0);
  std::printf("[warm replay] %d samples, %.2f iterations per warm solve\n", samples,
              static_cast<double>(warmIterations) / samples);
}

// A tracking-like LP: inputs u ∈ [−1, 1]² (columns with entries Δ ~ 1e-3), errors e⁺, e⁻ ≥ 0, rows
// e⁺_i − e⁻_i − Δ_i u = b_i. Minimising Σ w_i (e⁺_i + e⁻_i) is min_u Σ w_i |b_i + Δ_i u|, whose
// minimiser is a vertex of the line arrangement b_i + Δ_i u = 0 clipped to the box: brute force.
struct Tracking {
  int n = 12;
  std::vector<double> w, delta;  // delta: n × 2 row-major
};

double trackingCost(const Tracking& t, const std::vector<double>& b, double u0, double u1) {
  double f = 0.0;
  for (int i = 0; i < t.n; ++i)
    f += t.w[i] * std::fabs(b[i] + t.delta[2 * i] * u0 + t.delta[2 * i + 1] * u1);
  return f;
}

void bruteForceMinimiser(const Tracking& t, const std::vector<double>& b, double* u0, double* u1,
                         double* fBest, double* fSecond) {
  // Lines a·u = c: the n breakpoint lines and the four box edges.
  std::vector<std::array<double, 3>> lines;
  for (int i = 0; i < t.n; ++i) lines.push_back({t.delta[2 * i], t.delta[2 * i + 1], -b[i]});
  lines.push_back({1, 0, 1});
  lines.push_back({1, 0, -1});
  lines.push_back({0, 1, 1});
  lines.push_back({0, 1, -1});
  *fBest = 1e300;
  *fSecond = 1e300;
  for (std::size_t a = 0; a < lines.size(); ++a)
    for (std::size_t c = a + 1; c < lines.size(); ++c) {
      const double det = lines[a][0] * lines[c][1] - lines[a][1] * lines[c][0];
      if (std::fabs(det) < 1e-15) continue;
      const double v0 = (lines[a][2] * lines[c][1] - lines[a][1] * lines[c][2]) / det;
      const double v1 = (lines[a][0] * lines[c][2] - lines[a][2] * lines[c][0]) / det;
      if (v0 < -1.0 - 1e-12 || v0 > 1.0 + 1e-12 || v1 < -1.0 - 1e-12 || v1 > 1.0 + 1e-12) continue;
      const double f = trackingCost(t, b, v0, v1);
      if (f < *fBest - 1e-15) {
        if (std::hypot(v0 - *u0, v1 - *u1) > 1e-9) *fSecond = *fBest;
        *fBest = f;
        *u0 = std::clamp(v0, -1.0, 1.0);
        *u1 = std::clamp(v1, -1.0, 1.0);
      } else if (f < *fSecond && std::hypot(v0 - *u0, v1 - *u1) > 1e-9) {
        *fSecond = f;
      }
    }
}

TEST(SimplexWarm, TrackingLpInputsAreExactAndWithinBounds) {
  std::mt19937 gen(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Tracking t;
  for (int i = 0; i < t.n; ++i) {
    t.w.push_back(1.0 + std::fabs(u(gen)));
    t.delta.push_back(1e-3 * u(gen));
    t.delta.push_back(1e-3 * u(gen));
  }
  Model m;
  std::vector<double> b(t.n);
  for (int i = 0; i < t.n; ++i) {
    b[i] = 1e-3 * u(gen);
    m.addRow(b[i], b[i]);
  }
  for (int k = 0; k < 2; ++k) {
    std::vector<int> ri;
    std::vector<double> rv;
    for (int i = 0; i < t.n; ++i) {
      ri.push_back(i);
      rv.push_back(-t.delta[2 * i + k]);
    }
    m.addColumn(0.0, -1.0, 1.0, ri, rv);
  }
  for (int i = 0; i < t.n; ++i) m.addColumn(t.w[i], 0.0, kInf, {i}, {1.0});   // e⁺
  for (int i = 0; i < t.n; ++i) m.addColumn(t.w[i], 0.0, kInf, {i}, {-1.0});  // e⁻
  Simplex s;
  s.load(m);
  int checked = 0, zeroPivot = 0, saturated = 0;
  for (int k = 0; k < 400; ++k) {
    for (int i = 0; i < t.n; ++i) {
      b[i] = std::clamp(b[i] + 2e-4 * u(gen), -3e-3, 3e-3);
      s.setRowBounds(i, b[i], b[i]);
      m.rowLower[i] = m.rowUpper[i] = b[i];
    }
    double objective = 0.0;
    int iterations = -1;
    ASSERT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal) << "sample " << k;
    const double u0 = s.primalValue(0), u1 = s.primalValue(1);
    saturated += std::fabs(u0) == 1.0 || std::fabs(u1) == 1.0;
    EXPECT_GE(u0, -1.0);
    EXPECT_LE(u0, 1.0);
    EXPECT_GE(u1, -1.0);
    EXPECT_LE(u1, 1.0);
    double e0 = 0.0, e1 = 0.0, fBest, fSecond;
    bruteForceMinimiser(t, b, &e0, &e1, &fBest, &fSecond);
    EXPECT_NEAR(objective, fBest, 1e-12) << "sample " << k;
    // The minimiser is unique when the runner-up vertex is clearly worse.
    if (fSecond - fBest > 1e-9) {
      EXPECT_NEAR(u0, e0, 1e-9) << "sample " << k;
      EXPECT_NEAR(u1, e1, 1e-9) << "sample " << k;
      ++checked;
    }
    // Solving again with unchanged data: zero pivots, held factors.
    ASSERT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal);
    EXPECT_EQ(iterations, 0);
    zeroPivot += s.stats().zeroPivotPath;
  }
  EXPECT_GT(checked, 300);
  EXPECT_EQ(zeroPivot, 400);
  // Both regimes occur: an input on its bound (exactly) and both inputs strictly inside.
  EXPECT_GT(saturated, 20);
  EXPECT_LT(saturated, 380);
  std::printf("[tracking] %d of 400 samples with an input exactly on its bound\n", saturated);
  const Result r = s.solve();
  const lp::KktReport kkt = lp::checkKkt(m, r);
  EXPECT_LE(kkt.maxViolation(), kKktTol) << kkt.summary();
}

// The per-sample fast path (RHS change, basis still optimal) allocates nothing.
TEST(SimplexWarm, ZeroPivotSolveDoesNotAllocate) {
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomLp lp = makeRandomLp(30, 50, gen);
  std::vector<double> x0(50, 0.0);
  setCenter(lp, x0);
  Simplex s;
  s.load(lp.model);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  // Tiny RHS changes of the range rows' inactive side keep the basis optimal.
  double objective;
  int iterations;
  ASSERT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal);
  gAllocations = 0;
  gCountAllocations = true;
  long pivots = 0;
  for (int k = 0; k < 100; ++k) {
    for (int i = 0; i < lp.model.numRows(); ++i)
      if (lp.kind[i] == 3) s.setRowBounds(i, lp.model.rowLower[i] - 1e-9 * k, kInf);
    s.solveInPlace(&objective, &iterations);
    pivots += iterations;
    (void)s.primalValue(0);
  }
  gCountAllocations = false;
  EXPECT_EQ(gAllocations.load(), 0);
  std::printf("[no-alloc] 100 warm solves, %ld pivots, %ld allocations\n", pivots,
              gAllocations.load());
}

// Samples with pivots (and refactorisations) reuse the capacity of earlier ones: after a warm-up
// the per-sample loop allocates nothing either.
TEST(SimplexWarm, PivotingSolvesDoNotAllocateAfterWarmUp) {
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomLp lp = makeRandomLp(60, 90, gen);
  std::vector<double> x0(90, 0.0);
  setCenter(lp, x0);
  Simplex s;
  s.load(lp.model);
  ASSERT_EQ(s.solve().status, Status::kOptimal);
  double objective;
  int iterations;
  long pivots = 0, refactorizations = 0, allocations = 0;
  for (int k = 0; k < 600; ++k) {
    for (double& v : x0) v = std::clamp(v + 0.05 * u(gen), -1.5, 1.5);
    setCenter(lp, x0);
    for (int i = 0; i < lp.model.numRows(); ++i)
      s.setRowBounds(i, lp.model.rowLower[i], lp.model.rowUpper[i]);
    const bool counting = k >= 200;
    gAllocations = 0;
    gCountAllocations = counting;
    ASSERT_EQ(s.solveInPlace(&objective, &iterations), Status::kOptimal);
    gCountAllocations = false;
    if (counting) {
      allocations += gAllocations.load();
      pivots += iterations;
      refactorizations += s.stats().refactorizations;
    }
  }
  std::printf("[no-alloc] 400 pivoting warm solves: %ld pivots, %ld refactorisations, %ld allocations\n",
              pivots, refactorizations, allocations);
  EXPECT_GT(pivots, 100);
  EXPECT_EQ(allocations, 0);
}

}  // namespace
