// SimplexCore::computeDualCounting (issue 20, arm-wall's refactorised samples): the reduced costs
// it stores are bitwise those of computeDual, and its counts are what
// countDualInfeasibilities(false) and (true) return on them, on random LPs, random bases (repaired
// by repairAndFactor) and random non-basic statuses (at lower, at upper, at zero, fixed), with
// costs shifted so that many reduced costs sit near ±tolD.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "lp/simplex/SimplexCore.h"
#include "tests/lp/RandomBasis.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::VarStatus;
using lp::detail::DualInfeasibilities;
using lp::detail::SimplexCore;

TEST(DualCounting, CountsAndReducedCostsAreTheScansAndComputeDuals) {
  int cases = 0, withInfeasible = 0, withUnboxed = 0, withBoxed = 0;
  for (int index = 0; index < 240; ++index) {
    const lp::testlp::RandomLpSpec spec = lp::testlp::specForIndex(index, 0x5eed0020u);
    const lp::testlp::RandomLp instance = lp::testlp::makeRandomLp(spec, 1000u + static_cast<std::uint64_t>(index));
    const lp::Model& model = instance.model;
    SimplexCore s;
    lp::testlp::loadOnSlackBasis(s, model);
    const int m = s.lp.m, N = s.lp.N;
    if (m == 0) continue;
    std::mt19937_64 rng(static_cast<std::uint64_t>(index) * 7919u + 11u);
    // Random structurals replace random logicals in the basis.
    lp::testlp::swapInRandomStructurals(s, rng);
    ASSERT_TRUE(s.repairAndFactor(lp::RebuildReason::kInvalidFactor)) << instance.description;
    for (int round = 0; round < 4; ++round) {
      // Statuses: any non-basic status, whether or not it fits the bounds (the counts read the
      // status alone), and costs moved by a multiple of tolD so that reduced costs land on both
      // sides of the tolerance.
      for (int j = 0; j < N; ++j) {
        if (s.basis.isBasic(j)) continue;
        const int draw = static_cast<int>(rng() % 5u);
        if (draw > 0) s.basis.status[j] = static_cast<VarStatus>(draw);  // kAtLower .. kFixed
        if (rng() % 3u == 0)
          s.workCost[j] += s.lp.tolD[j] * (static_cast<double>(rng() % 5u) - 2.0);
      }
      s.computeDual();
      const std::vector<double> d = s.basis.d;
      const int all = s.countDualInfeasibilities(false);
      const int unboxed = s.countDualInfeasibilities(true);
      std::fill(s.basis.d.begin(), s.basis.d.end(), 12345.0);  // computeDualCounting writes all
      const DualInfeasibilities counts = s.computeDualCounting();
      ASSERT_EQ(0, std::memcmp(d.data(), s.basis.d.data(), sizeof(double) * d.size()))
          << instance.description << " round " << round;
      EXPECT_EQ(counts.all, all) << instance.description << " round " << round;
      EXPECT_EQ(counts.unboxed, unboxed) << instance.description << " round " << round;
      EXPECT_EQ(s.basis.duals, lp::detail::DualKnowledge::kComputed);
      ++cases;
      withInfeasible += all > 0;
      withUnboxed += unboxed > 0;
      withBoxed += all > unboxed;
    }
  }
  // The property is not vacuous: both counts were exercised.
  EXPECT_GT(cases, 500);
  EXPECT_GT(withInfeasible, cases / 2);
  EXPECT_GT(withUnboxed, cases / 4);
  EXPECT_GT(withBoxed, cases / 4);
}

}  // namespace
