// LQR baseline: Riccati solution against closed forms, residual and stability on random
// stabilisable systems, rejection of bad input, and the controller's law and clipping.
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "app/control/Lqr.h"
#include "app/control/LqrController.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd m(std::initializer_list<std::initializer_list<double>> rows) {
  MatrixXd M(rows.size(), rows.begin()->size());
  Eigen::Index i = 0;
  for (auto r : rows) {
    Eigen::Index j = 0;
    for (double v : r) M(i, j++) = v;
    ++i;
  }
  return M;
}

double maxRealEig(const MatrixXd& M) {
  return Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().real().maxCoeff();
}

TEST(Lqr, ReportsDoubleIntegratorGain) {
  // Q = diag(10, 1), R = 0.1: K1 = √(q1/r) = 10, K2 = √((q2 + 2√(q1 r))/r) = √30 ≈ 5.477.
  const MatrixXd A = m({{0, 1}, {0, 0}}), B = m({{0}, {1}});
  const MatrixXd Q = m({{10, 0}, {0, 1}}), R = m({{0.1}});
  const MatrixXd K = app::solveContinuousLqr(A, B, Q, R);
  ASSERT_EQ(K.rows(), 1);
  ASSERT_EQ(K.cols(), 2);
  EXPECT_NEAR(K(0, 0), 10.0, 1e-12);
  EXPECT_NEAR(K(0, 1), std::sqrt(30.0), 1e-12);
  EXPECT_NEAR(K(0, 1), 5.48, 5e-3);  // the report's printed figure
}

TEST(Lqr, DoubleIntegratorGeneralWeights) {
  const MatrixXd A = m({{0, 1}, {0, 0}}), B = m({{0}, {1}});
  for (double q1 : {0.01, 1.0, 250.0}) {
    for (double q2 : {0.0, 0.5, 40.0}) {
      for (double r : {1e-3, 0.1, 7.0}) {
        const MatrixXd K = app::solveContinuousLqr(A, B, m({{q1, 0}, {0, q2}}), m({{r}}));
        const double k1 = std::sqrt(q1 / r), k2 = std::sqrt((q2 + 2 * std::sqrt(q1 * r)) / r);
        EXPECT_NEAR(K(0, 0), k1, 1e-10 * k1) << q1 << " " << q2 << " " << r;
        EXPECT_NEAR(K(0, 1), k2, 1e-10 * k2) << q1 << " " << q2 << " " << r;
      }
    }
  }
}

TEST(Lqr, ScalarUnstablePlantClosedForm) {
  // a p·2 − p² b²/r + q = 0  →  p = r (a + √(a² + b² q / r)) / b².
  const double a = 2.0, b = 0.7, q = 3.0, r = 0.5;
  const MatrixXd P = app::solveContinuousRiccati(m({{a}}), m({{b}}), m({{q}}), m({{r}}));
  const double p = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  EXPECT_NEAR(P(0, 0), p, 1e-12 * p);
  EXPECT_LT(app::riccatiResidual(m({{a}}), m({{b}}), m({{q}}), m({{r}}), P), 1e-12 * p);
}

TEST(Lqr, RandomStabilisableSystemsSolveTheRiccatiEquation) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto randn = [&](Eigen::Index r, Eigen::Index c) {
    MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < M.size(); ++i) M.data()[i] = normal(rng);
    return M;
  };
  // Spectra of A of order 1 (A = N(0,1)/√n) with a mix of stable and unstable modes. Accuracy of
  // the sign-function + Newton solution degrades with the problem's conditioning, for which |P|
  // is a proxy (a nearly uncontrollable mode makes P large): measured relative residuals are
  // ≤ 2e-13 for |P|_F < 1e4 and up to ~3e-9 at |P|_F ~ 3e7 (single-input n = 12, n = 20 with
  // r = 2). Single-input systems with n = 20 drawn this way reach |P| ~ 1e9 and more (numerically
  // nearly uncontrollable), so n = 20 is drawn with r ≥ 2 only.
  int cases = 0;
  double worstWellConditioned = 0.0, worst = 0.0;
  for (int n : {1, 2, 3, 5, 8, 12, 20}) {
    for (int r : {1, 2, 3}) {
      if (r > n || (n > 12 && r < 2)) continue;
      for (int rep = 0; rep < 5; ++rep) {
        const MatrixXd A = randn(n, n) / std::sqrt(double(n)), B = randn(n, r);
        const MatrixXd C = randn(n, n), D = randn(r, r);
        const MatrixXd Q = C.transpose() * C;
        const MatrixXd R = D.transpose() * D + MatrixXd::Identity(r, r);
        const MatrixXd P = app::solveContinuousRiccati(A, B, Q, R);
        const double rel = app::relativeRiccatiResidual(A, B, Q, R, P);
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-8) << "n " << n << " r " << r << " |P| " << P.norm();
        if (P.norm() < 1e4) {
          worstWellConditioned = std::max(worstWellConditioned, rel);
          EXPECT_LT(rel, 1e-12) << "n " << n << " r " << r << " |P| " << P.norm();
        }
        EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + P.norm()));
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(P).eigenvalues().minCoeff(),
                  -1e-10 * (1.0 + P.norm()));
        const MatrixXd K = app::solveContinuousLqr(A, B, Q, R);
        EXPECT_LT(maxRealEig(A - B * K), 0.0) << "closed loop not Hurwitz, n " << n;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 5 * (1 + 2 + 3 + 3 + 3 + 3 + 2));
  std::ostringstream measured;
  measured << std::scientific << worst << " (all), " << worstWellConditioned << " (|P| < 1e4)";
  RecordProperty("worst_relative_residual", measured.str());
}

TEST(Lqr, IntegratorChainOfOrderTwenty) {
  // x^(20) = u: marginally stable, badly scaled Hamiltonian; stabilising gain must still come out.
  const int n = 20;
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, 1);
  for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1.0;
  B(n - 1, 0) = 1.0;
  const MatrixXd Q = MatrixXd::Identity(n, n), R = MatrixXd::Identity(1, 1);
  const MatrixXd P = app::solveContinuousRiccati(A, B, Q, R);
  EXPECT_LT(app::relativeRiccatiResidual(A, B, Q, R, P), 1e-12);
  EXPECT_LT(maxRealEig(A - B * app::solveContinuousLqr(A, B, Q, R)), 0.0);
}

TEST(Lqr, LyapunovSolver) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n : {1, 4, 15}) {
    MatrixXd F(n, n), C(n, n);
    for (Eigen::Index i = 0; i < F.size(); ++i) F.data()[i] = normal(rng);
    for (Eigen::Index i = 0; i < C.size(); ++i) C.data()[i] = normal(rng);
    F -= (maxRealEig(F) + 0.5) * MatrixXd::Identity(n, n);  // shift to Hurwitz
    const MatrixXd X = app::solveContinuousLyapunov(F, C);
    EXPECT_LT((F.transpose() * X + X * F + C).cwiseAbs().maxCoeff(), 1e-11 * (1 + X.norm()));
  }
  // F = 0 makes the operator singular.
  EXPECT_THROW(app::solveContinuousLyapunov(MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2)),
               std::invalid_argument);
}

TEST(Lqr, RejectsBadInput) {
  const MatrixXd A = m({{0, 1}, {0, 0}}), B = m({{0}, {1}});
  const MatrixXd Q = m({{10, 0}, {0, 1}}), R = m({{0.1}});
  EXPECT_THROW(app::solveContinuousLqr(m({{0, 1, 0}, {0, 0, 1}}), B, Q, R), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, m({{0}, {1}, {2}}), Q, R), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, B, m({{1}}), R), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, B, Q, m({{1, 0}, {0, 1}})), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, B, Q, m({{0.0}})), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, B, Q, m({{-1.0}})), std::invalid_argument);
  EXPECT_THROW(app::solveContinuousLqr(A, B, m({{10, 2}, {0, 1}}), R), std::invalid_argument);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(app::solveContinuousLqr(m({{0, nan}, {0, 0}}), B, Q, R), std::invalid_argument);
  try {
    app::solveContinuousLqr(A, m({{0}, {1}, {2}}), Q, R);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3x1"), std::string::npos) << e.what();
  }
}

TEST(Lqr, RejectsSystemsWithoutAStabilisingSolution) {
  // Uncontrollable unstable mode (x1' = x1, untouched by u).
  EXPECT_THROW(app::solveContinuousLqr(m({{1, 0}, {0, -1}}), m({{0}, {1}}), m({{1, 0}, {0, 1}}),
                                       m({{1}})),
               std::invalid_argument);
  // Uncontrollable unstable oscillation.
  EXPECT_THROW(app::solveContinuousLqr(m({{0.1, 1, 0}, {-1, 0.1, 0}, {0, 0, -1}}),
                                       m({{0}, {0}, {1}}), MatrixXd::Identity(3, 3), m({{1}})),
               std::invalid_argument);
  // Double integrator with Q = 0: the modes at 0 are unobservable, no stabilising solution.
  EXPECT_THROW(app::solveContinuousLqr(m({{0, 1}, {0, 0}}), m({{0}, {1}}), MatrixXd::Zero(2, 2),
                                       m({{1}})),
               std::invalid_argument);
  // But an uncontrollable *stable* mode is fine (stabilisable).
  const MatrixXd K = app::solveContinuousLqr(m({{-1, 0}, {0, 1}}), m({{0}, {1}}),
                                             MatrixXd::Identity(2, 2), m({{1}}));
  EXPECT_LT(maxRealEig(m({{-1, 0}, {0, 1}}) - m({{0}, {1}}) * K), 0.0);
}

TEST(LqrController, FeedbackLawClippingAndStats) {
  const MatrixXd K = m({{10.0, std::sqrt(30.0)}});
  VectorXd lo(1), hi(1);
  lo << -4.5;
  hi << 4.5;
  VectorXd x(2), xd(2), u;
  app::ControlInput in;
  in.x = &x;
  in.xd = &xd;
  in.dt = 1e-3;

  app::LqrController clipped(K, lo, hi, true), free(K, lo, hi, false);
  EXPECT_EQ(clipped.name(), "lqr");
  // Small error: inside the bounds, identical with and without clipping.
  x << 0.1, -0.05;
  xd << 0.0, 0.0;
  const double expect = -(10.0 * 0.1 + std::sqrt(30.0) * -0.05);
  app::ControlStats stats = clipped.control(in, &u);
  EXPECT_FALSE(stats.hasLp);
  ASSERT_EQ(u.size(), 1);
  EXPECT_NEAR(u[0], expect, 1e-15);
  free.control(in, &u);
  EXPECT_NEAR(u[0], expect, 1e-15);
  // Large error in both directions: clipped to the bound, unclipped left alone.
  for (double sign : {1.0, -1.0}) {
    x << 5.0 * sign, 0.0;
    xd << 4.0 * sign, 0.0;  // u = −10·sign
    clipped.control(in, &u);
    EXPECT_EQ(u[0], -4.5 * sign);
    free.control(in, &u);
    EXPECT_NEAR(u[0], -10.0 * sign, 1e-14);
  }
}

TEST(LqrController, MultiInputWithInfiniteBounds) {
  const MatrixXd K = m({{1, 0, 2}, {0, 3, 0}});
  const double inf = std::numeric_limits<double>::infinity();
  VectorXd lo(2), hi(2), x(3), xd(3), u;
  lo << -1.0, -inf;
  hi << inf, 0.5;
  x << 1.0, -1.0, 2.0;
  xd << 0.0, 0.0, 0.0;
  app::ControlInput in;
  in.x = &x;
  in.xd = &xd;
  app::LqrController c(K, lo, hi);
  c.control(in, &u);
  EXPECT_EQ(u[0], -1.0);  // −5 clipped at −1
  EXPECT_EQ(u[1], 0.5);   // +3 clipped at 0.5
}

TEST(LqrController, RejectsBadInput) {
  const MatrixXd K = m({{10.0, 5.0}});
  VectorXd lo(1), hi(1);
  const VectorXd two = VectorXd::Zero(2);
  lo << 1.0;
  hi << -1.0;
  EXPECT_THROW(app::LqrController(K, lo, hi), std::invalid_argument);  // lower > upper
  EXPECT_THROW(app::LqrController(K, two, two), std::invalid_argument);  // wrong size
  EXPECT_THROW(app::LqrController(MatrixXd(0, 0), VectorXd(0), VectorXd(0)), std::invalid_argument);
  lo << -1.0;
  hi << 1.0;
  app::LqrController c(K, lo, hi);
  VectorXd x(3), xd(2), u;
  x.setZero();
  xd.setZero();
  app::ControlInput in;
  in.x = &x;
  in.xd = &xd;
  EXPECT_THROW(c.control(in, &u), std::invalid_argument);
  in.x = nullptr;
  EXPECT_THROW(c.control(in, &u), std::invalid_argument);
}

}  // namespace
