// app::inverse2x2AsPartialPivLu (app/control/SmallInverse.h) against the Eigen path it replaces
// in HorizonController::updateInputMap: PartialPivLU<MatrixXd>(A) and solve(Identity(2, 2)) into
// a held matrix, bit for bit, on random matrices over many magnitudes and signs, on ties of the
// pivot scores (|a00| = |a10|), zero and negative-zero entries, singular matrices (a zero pivot:
// the inverse holds ±inf or NaN in both paths) and the arm's mass matrices' inverses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <Eigen/Dense>

#include "app/control/SmallInverse.h"

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The path replaced: the held LU and the solve into a held matrix (HorizonController's code).
void viaEigen(const Eigen::MatrixXd& A, Eigen::PartialPivLU<Eigen::MatrixXd>* lu, Eigen::MatrixXd* out) {
  lu->compute(A);
  out->noalias() = lu->solve(Eigen::MatrixXd::Identity(2, 2));
}

void expectSame(const Eigen::MatrixXd& A, Eigen::PartialPivLU<Eigen::MatrixXd>* lu, Eigen::MatrixXd* want,
                long long* checked) {
  viaEigen(A, lu, want);
  double got[4];
  app::inverse2x2AsPartialPivLu(A.data(), got);
  for (int k = 0; k < 4; ++k)
    ASSERT_TRUE(sameBits(got[k], want->data()[k]))
        << "entry " << k << " of the inverse of\n" << A << "\n: " << got[k] << " vs " << want->data()[k];
  ++*checked;
}

TEST(SmallInverse, TwoByTwoIsPartialPivLuBitForBit) {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(2);
  Eigen::MatrixXd A(2, 2), want(2, 2);
  long long checked = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    for (int k = 0; k < 4; ++k) A.data()[k] = std::ldexp(unit(rng), exponent(rng) / 3);
    switch (trial % 10) {
      case 0: A(1, 0) = -A(0, 0); break;                          // a tie of the pivot scores
      case 1: A(1, 0) = A(0, 0); break;
      case 2: A(0, 0) = 0.0; break;                               // pivot from row 1
      case 3: A(0, 0) = 0.0; A(1, 0) = -0.0; break;               // zero first column
      case 4: A(1, 1) = A(1, 0) * A(0, 1) / A(0, 0); break;       // (nearly) singular
      case 5: A(0, 1) = -0.0; break;
      case 6: A.col(1) = A.col(0) * 2.0; break;                   // exactly singular
      default: break;
    }
    expectSame(A, &lu, &want, &checked);
    if (HasFatalFailure()) return;
  }
  // The two-link arm's B block M⁻¹ (M = [[a + b cos q2, c + d cos q2], [c + d cos q2, e]]).
  for (int s = 0; s < 2000; ++s) {
    const double q2 = -3.0 + 6.0 * s / 2000.0, cq = std::cos(q2);
    Eigen::Matrix2d M;
    M << 5.0 / 3.0 + cq, 1.0 / 3.0 + 0.5 * cq, 1.0 / 3.0 + 0.5 * cq, 1.0 / 3.0;
    A = M.inverse();
    expectSame(A, &lu, &want, &checked);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(checked, 202000);
}

}  // namespace
