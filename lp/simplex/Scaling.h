// lp::detail::computeScaling — row and column scale factors for the simplex.
//
// The scaled matrix is A' = R A C (R = diag(rowScale), C = diag(colScale)); a scaled column value is
// x'_j = x_j / C_j and a scaled row activity is (A'x')_i = R_i (Ax)_i. Geometric-mean passes
// (alternating rows and columns, each factor 1/sqrt(min·max) of the entries' magnitudes) are followed
// by an equilibration of the columns to a largest magnitude of one. Every factor is rounded to a
// power of two, so scaling and unscaling are exact in floating point (a bound stays the same bound).
// Empty rows and columns get factor 1. Cost: O(kScalePasses · nnz(A)).
#pragma once

#include <vector>

#include "lp/model/Model.h"

namespace lp::detail {

inline constexpr int kScalePasses = 8;
// Stop the geometric passes when the spread max/min of |A'| improves by less than this factor.
inline constexpr double kScaleImprovement = 0.9;

void computeScaling(const SparseMatrix& A, std::vector<double>& rowScale,
                    std::vector<double>& colScale);

}  // namespace lp::detail
