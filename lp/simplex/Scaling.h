// lp::detail::computeScaling — row and column scale factors for the simplex.
//
// The scaled matrix is A' = R A C (R = diag(rowScale), C = diag(colScale)); a scaled column value is
// x'_j = x_j / C_j and a scaled row activity is (A'x')_i = R_i (Ax)_i. Geometric-mean passes
// (alternating rows and columns, each factor 1/sqrt(min·max) of the entries' magnitudes) are followed
// by an equilibration of the columns to a largest magnitude of one. Every factor is rounded to a
// power of two, so scaling and unscaling are exact in floating point (a bound stays the same bound).
// Empty rows and columns get factor 1; negligible entries (kScalingNegligibleEntry) take no part.
// Cost: O(kScalePasses · nnz(A)).
#pragma once

#include <vector>

#include "lp/model/Model.h"

namespace lp::detail {

inline constexpr int kScalePasses = 8;
// The geometric passes ignore an entry with |a_ij| < kScalingNegligibleEntry · P_ij, P_ij =
// max_k |a_ik| · max_k |a_kj| / max |A| (it stays in the matrix and is scaled like the others).
// P_ij is the entry a rank-one matrix r_i c_j with the same row and column maxima would have, so
// a badly scaled matrix R A₀ C keeps every entry (|a_ij| / P_ij >= 1 / spread(A₀)² for a dense
// A₀), while rounding noise where the true value is 0 is ignored (seen: Φ(2,1) = 6.7e-17 beside
// entries of 1 in the Φ of a Taylor-linearised arm, lpctl robot --linearization taylor). Counted,
// such an entry pulls its row's factor 1/sqrt(min·max) up by ~2^26, the scaled row bounds grow
// to ~1e3, and the primal simplex cycled between a phase-2 step of 2.4e3 scaled units (pushing
// basics whose |α| < kPivotTolerance the ratio test skips out of bounds) and the phase-1 repair
// (HorizonLpTaylorArmSample test). HiGHS drops entries below small_matrix_value = 1e-9 from the
// model itself; here the LP stays the user's and only the factors ignore them.
inline constexpr double kScalingNegligibleEntry = 1e-9;
// Stop the geometric passes when the spread max/min of |A'| improves by less than this factor.
inline constexpr double kScaleImprovement = 0.9;

void computeScaling(const SparseMatrix& A, std::vector<double>& rowScale,
                    std::vector<double>& colScale);

}  // namespace lp::detail
