// app::inverse2x2AsPartialPivLu — the inverse of a 2 × 2 matrix with exactly the operations of
// Eigen 3.4's PartialPivLU<MatrixXd>(A).solve(Identity(2, 2)), so bit for bit its result, without
// its dynamic-size machinery (issue 20: HorizonController::updateInputMap's K = (B's lower r × r
// block)⁻¹ every sample for the arm, ~1.8 k instructions through Eigen's blocked LU and its
// triangular_solve_matrix, packing included; this is ~40).
// The operations, in Eigen's order (PartialPivLU.h unblocked_lu, TriangularSolverMatrix.h's
// column-major kernel; no FMA on the baseline x86-64 target, so a product and a difference round
// separately here as there):
//   pivot: rows swapped iff |a10| > |a00| (maxCoeff keeps the first of equal scores);
//   l10 = r10 / u00 when max(|a00|, |a10|) != 0 (else left as is); u11 = r11 − l10·u01;
//   each column x of P·I: x1 −= x0·l10 (the unit lower solve, x0 ·= 1 is exact);
//   x1 ·= (1 / u11); x0 −= x1·u01; x0 ·= (1 / u00).
// tests/app/TestSmallInverse.cpp compares it with Eigen bitwise on random, tied, zero-pivot and
// badly scaled matrices; a change of Eigen's kernels would show there.
#pragma once

#include <cmath>

namespace app {

// a, out: column-major 2 × 2 (a[0] = a00, a[1] = a10, a[2] = a01, a[3] = a11).
inline void inverse2x2AsPartialPivLu(const double* a, double* out) {
  const bool swap = std::abs(a[1]) > std::abs(a[0]);
  const double u00 = swap ? a[1] : a[0], u01 = swap ? a[3] : a[2];
  double l10 = swap ? a[0] : a[1];
  const double r11 = swap ? a[2] : a[3];
  if (std::abs(u00) != 0.0) l10 /= u00;  // the biggest score of column 0 is |u00|
  const double u11 = r11 - l10 * u01;
  const double inv11 = 1.0 / u11, inv00 = 1.0 / u00;
  for (int j = 0; j < 2; ++j) {
    // Column j of P·I: e_j with rows 0 and 1 exchanged when swapped.
    double x0 = (j == 0) != swap ? 1.0 : 0.0;
    double x1 = (j == 1) != swap ? 1.0 : 0.0;
    x0 *= 1.0;
    x1 -= x0 * l10;
    x1 *= inv11;
    x0 -= x1 * u01;
    x0 *= inv00;
    out[2 * j] = x0;
    out[2 * j + 1] = x1;
  }
}

}  // namespace app
