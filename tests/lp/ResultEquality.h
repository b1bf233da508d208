// lp_test::expectSameResult — bit-for-bit equality of two complete lp::Results (status,
// iterations, objective when optimal, x, row activities, duals, reduced costs and basis), the
// solver state that matters to a caller; `what` names the case in a failure.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "lp/solver/Solver.h"

namespace lp_test {

inline void expectSameResult(const lp::Result& a, const lp::Result& b, const std::string& what) {
  ASSERT_EQ(a.status, b.status) << what;
  EXPECT_EQ(a.iterations, b.iterations) << what;
  if (a.status == lp::Status::kOptimal) {
    EXPECT_EQ(a.objective, b.objective) << what;
  }
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.rowActivity, b.rowActivity) << what;
  EXPECT_EQ(a.rowDual, b.rowDual) << what;
  EXPECT_EQ(a.reducedCost, b.reducedCost) << what;
  EXPECT_EQ(a.basis.colStatus, b.basis.colStatus) << what;
  EXPECT_EQ(a.basis.rowStatus, b.basis.rowStatus) << what;
}

}  // namespace lp_test
