// main() of the GoogleTest executables of the areas that link lpctl's reference library (lp, app):
// registers GLPK and CLP with lp::makeSolver (an explicit call, lp/reference/ReferenceSolvers.h),
// then runs the tests as GTest::gtest_main would.
#include <gtest/gtest.h>

#include "lp/reference/ReferenceSolvers.h"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  lp::registerReferenceSolvers();
  return RUN_ALL_TESTS();
}
