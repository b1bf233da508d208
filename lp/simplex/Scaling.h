// lp::detail::computeScaling — row and column scale factors for the simplex.
//
// The scaled matrix is A' = R A C (R = diag(rowScale), C = diag(colScale)); a scaled column value is
// x'_j = x_j / C_j and a scaled row activity is (A'x')_i = R_i (Ax)_i. Geometric-mean passes
// (alternating rows and columns, each factor 1/sqrt(min·max) of the entries' magnitudes) are followed
// by an equilibration of the columns to a largest magnitude of one. Every factor is rounded to a
// power of two, so scaling and unscaling are exact in floating point (a bound stays the same bound).
// Empty rows and columns get factor 1; negligible entries (kScalingNegligibleGap) take no part.
// Cost: O(kScalePasses · nnz(A)) plus sorting each row and column once (O(nnz log nnz)).
#pragma once

#include <vector>

#include "lp/model/Model.h"

namespace lp::detail {

inline constexpr int kScalePasses = 8;
// The geometric passes ignore an entry (it stays in the matrix and is scaled like the others)
// that lies below a gap of kScalingNegligibleGap or more in the sorted magnitudes of its row and
// below such a gap in those of its column: rounding noise where the true value is 0 (seen:
// Φ(2..4, 1) = 6.7e-17, -3.3e-15, 1.3e-14 beside entries >= 4e-8 of their rows and 1 of their
// columns, in the Φ of a Taylor-linearised arm, lpctl robot --linearization taylor). Counted,
// such an entry pulls its row's factor 1/sqrt(min·max) up by ~2^26, the scaled row bounds grow
// to ~1e3, and the primal simplex cycled between a phase-2 step of 2.4e3 scaled units (pushing
// basics whose |α| < kPivotTolerance the ratio test skips out of bounds) and the phase-1 repair
// (HorizonLpTaylorArmSample test). Genuine small entries come in graded magnitudes and are kept:
// the zoh Φ of an integrator chain holds Δt^k/k! down to 3e-20 with neighbour ratios <= 2e2
// (chain-long), a badly scaled R A₀ C keeps A₀'s own gaps. HiGHS drops entries below
// small_matrix_value = 1e-9 from the model itself; here the LP stays the user's.
inline constexpr double kScalingNegligibleGap = 1e6;
// Per entry of A (by columns): 1 when it takes part in the factors (non-zero, not below a gap).
std::vector<char> scalingEntries(const SparseMatrix& A);
// Stop the geometric passes when the spread max/min of |A'| improves by less than this factor.
inline constexpr double kScaleImprovement = 0.9;

void computeScaling(const SparseMatrix& A, std::vector<double>& rowScale,
                    std::vector<double>& colScale);

}  // namespace lp::detail
