// lp::checkKkt on hand-made answers: the scaled primal figure and the primal figure by terms
// (a row's violation over its bound and the magnitude of its terms).
#include <gtest/gtest.h>

#include "lp/model/KktCheck.h"
#include "lp/model/Model.h"

namespace {

// min 0 s.t. x1 − x2 = 1, x free: any x1 = x2 + 1 is optimal with y = 0.
lp::Model differenceRow() {
  lp::Model m;
  m.addRow(1.0, 1.0, "diff");
  m.addColumn(0.0, -lp::kInf, lp::kInf, {0}, {1.0}, "x1");
  m.addColumn(0.0, -lp::kInf, lp::kInf, {0}, {-1.0}, "x2");
  return m;
}

lp::Result answer(double x1, double x2) {
  lp::Result r;
  r.status = lp::Status::kOptimal;
  r.x = {x1, x2};
  r.rowDual = {0.0};
  return r;
}

TEST(KktCheck, RowViolationIsScaledByTheBoundAndByTheTermsSeparately) {
  const lp::Model m = differenceRow();
  // Moderate values: x1 − x2 = 1 + 0.25 (violation 0.25 over a bound of 1).
  lp::KktReport k = lp::checkKkt(m, answer(3.25, 2.0));
  EXPECT_DOUBLE_EQ(k.maxPrimalInfeasibility, 0.25 / 2.0);
  EXPECT_DOUBLE_EQ(k.maxPrimalInfeasibilityByTerms, 0.25 / (1.0 + 1.0 + 5.25));
  EXPECT_EQ(k.worstPrimalIndex, 2);  // row 0 after the two columns
  // Huge values: the same difference error is a rounding-level error of the terms.
  k = lp::checkKkt(m, answer(1e11 + 1.25, 1e11));
  EXPECT_DOUBLE_EQ(k.maxPrimalInfeasibility, 0.25 / 2.0);
  EXPECT_LT(k.maxPrimalInfeasibilityByTerms, 1e-11);
  EXPECT_LT(k.maxViolationByTerms(), 1e-11);
  EXPECT_GT(k.maxViolation(), 0.1);
  // A satisfied row has no violation either way.
  k = lp::checkKkt(m, answer(1e11 + 1.0, 1e11));
  EXPECT_EQ(k.maxPrimalInfeasibility, 0.0);
  EXPECT_EQ(k.maxPrimalInfeasibilityByTerms, 0.0);
}

TEST(KktCheck, ColumnViolationIsTheSameByTerms) {
  lp::Model m = differenceRow();
  m.colLower[0] = 0.0;
  m.colUpper[0] = 4.0;
  const lp::KktReport k = lp::checkKkt(m, answer(5.0, 4.0));  // x1 = 5 > 4
  EXPECT_DOUBLE_EQ(k.maxPrimalInfeasibility, 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(k.maxPrimalInfeasibilityByTerms, 1.0 / 5.0);
}

}  // namespace
