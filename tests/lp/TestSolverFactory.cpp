// lp::makeSolver / availableSolvers / registerSolver (lp/solver/Solver.h): "simplex" is built in
// (lpctl::lp alone can make it), further solvers are reachable by name once registered, and a
// name registered as unavailable says why. The reference solvers are registered by this test
// program's main (tests/TestMain.cpp) as lpctl does; TestReferenceSolvers checks them.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"

namespace {

bool listed(const std::string& name) {
  const auto names = lp::availableSolvers();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string message(const std::string& name) {
  try {
    lp::makeSolver(name);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(SolverFactory, SimplexIsBuiltInAndFirst) {
  const auto names = lp::availableSolvers();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "simplex");
  const auto s = lp::makeSolver("simplex");
  EXPECT_NE(dynamic_cast<lp::Simplex*>(s.get()), nullptr);
  EXPECT_THROW(lp::registerSolver("simplex", [] { return std::unique_ptr<lp::Solver>(); }),
               std::invalid_argument);
  EXPECT_THROW(lp::registerSolver("x", nullptr), std::invalid_argument);
  EXPECT_THROW(lp::registerSolver("", [] { return lp::makeSolver("simplex"); }),
               std::invalid_argument);
}

TEST(SolverFactory, RegisteredNamesAreReachableReplaceableAndCanBeMarkedUnavailable) {
  const std::size_t before = lp::availableSolvers().size();
  lp::registerSolver("test-simplex", [] { return lp::makeSolver("simplex"); });
  ASSERT_TRUE(listed("test-simplex"));
  EXPECT_EQ(lp::availableSolvers().back(), "test-simplex") << "registration order";
  EXPECT_EQ(lp::makeSolver("test-simplex")->name(), "simplex");
  lp::registerSolver("test-simplex", [] { return lp::makeSolver("simplex"); });  // replaces
  EXPECT_EQ(lp::availableSolvers().size(), before + 1);
  // Marked unavailable (also how this test leaves the registry as it found it).
  lp::registerUnavailableSolver("test-simplex", "is only for a test");
  EXPECT_FALSE(listed("test-simplex"));
  EXPECT_EQ(lp::availableSolvers().size(), before);
  EXPECT_EQ(message("test-simplex"), "solver 'test-simplex' is only for a test");
}

TEST(SolverFactory, UnknownNamesListTheAvailableOnes) {
  std::string expected;
  for (const std::string& s : lp::availableSolvers())
    expected += (expected.empty() ? "" : ", ") + s;
  EXPECT_EQ(message("cplex"), "unknown solver 'cplex' (expected one of: " + expected + ")");
}

}  // namespace
