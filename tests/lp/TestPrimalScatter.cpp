// SimplexCore::computePrimal's final pass (issue 20, the horizon LP's zero-pivot sample): the
// packed SSE2 pass (two basics a round, the infeasible positions listed from the lanes' mask)
// against the scalar reference (packedScatter = false), on random LPs, random bases (repaired by
// repairAndFactor) and random non-basic values (±0, ±inf, at bounds, anywhere), with the basics'
// bounds then moved to within a few tolerances of x_B (both sides of lower − tolP and
// upper + tolP, exactly on them, odd and even m). x, the returned count, the list of infeasible
// positions (SimplexCore::infeasiblePos, in order) and the bits of the clipped objective sum must
// be the same.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "lp/simplex/SimplexCore.h"
#include "tests/lp/RandomBasis.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::VarStatus;
using lp::detail::SimplexCore;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(PrimalScatter, PackedPassReproducesTheScalarPassBitForBit) {
  int cases = 0, withInfeasible = 0, withMany = 0, oddM = 0, withSpecial = 0;
  const double inf = std::numeric_limits<double>::infinity();
  for (int index = 0; index < 200; ++index) {
    const lp::testlp::RandomLpSpec spec = lp::testlp::specForIndex(index, 0x5ca77e20u);
    const lp::testlp::RandomLp instance =
        lp::testlp::makeRandomLp(spec, 3000u + static_cast<std::uint64_t>(index));
    const lp::Model& model = instance.model;
    SimplexCore s;
    lp::testlp::loadOnSlackBasis(s, model);
    const int m = s.lp.m, N = s.lp.N;
    if (m == 0) continue;
    std::mt19937_64 rng(static_cast<std::uint64_t>(index) * 104729u + 7u);
    lp::testlp::swapInRandomStructurals(s, rng);
    ASSERT_TRUE(s.repairAndFactor(lp::RebuildReason::kInvalidFactor)) << instance.description;
    for (int round = 0; round < 6; ++round) {
      bool special = false;
      for (int j = 0; j < N; ++j) {
        if (s.basis.isBasic(j)) continue;
        const int draw = static_cast<int>(rng() % 12u);
        double xj = s.basis.x[j];
        if (draw == 0) xj = 0.0;
        else if (draw == 1) xj = -0.0;
        else if (draw < 6) xj = std::ldexp(static_cast<double>(rng() % 2001u) - 1000.0, -6);
        else if (draw == 6 && round == 5) xj = (rng() % 2u) ? inf : -inf;
        special |= std::isinf(xj);
        s.basis.x[j] = xj;
      }
      s.basis.nonzeroNonbasicValid = false;
      // A first solve gives x_B; the basics' bounds are then put a few tolerances around it (and
      // some x_B exactly on lower − tolP or upper + tolP), so that both comparisons go both ways.
      s.packedScatter = false;
      s.computePrimal();
      if (round > 0) {
        for (int k = 0; k < m; ++k) {
          const int v = s.basis.basicVar[k];
          const double xb = s.basis.x[v], tol = s.lp.tolP[v];
          if (!std::isfinite(xb)) continue;
          const double shift = tol * (static_cast<double>(rng() % 7u) - 3.0);
          switch (rng() % 4u) {
            case 0: s.lp.lower[v] = xb + tol + shift; s.lp.upper[v] = s.lp.lower[v] + 1.0; break;
            case 1: s.lp.upper[v] = xb - tol + shift; s.lp.lower[v] = s.lp.upper[v] - 1.0; break;
            case 2: s.lp.lower[v] = -inf; s.lp.upper[v] = inf; break;
            default: s.lp.lower[v] = xb - 1.0; s.lp.upper[v] = xb + 1.0; break;
          }
        }
      }
      std::vector<double> x0 = s.basis.x;
      s.packedScatter = false;
      const int scalarCount = s.computePrimal();
      const double scalarObj = s.lastBasicObjective;
      const std::vector<double> scalarX = s.basis.x;
      const std::vector<int> scalarList(s.infeasiblePos.begin(),
                                        s.infeasiblePos.begin() + scalarCount);
      s.basis.x = x0;
      s.packedScatter = true;
      const int packedCount = s.computePrimal();
      ASSERT_EQ(packedCount, scalarCount) << instance.description << " round " << round;
      ASSERT_TRUE(sameBits(s.lastBasicObjective, scalarObj))
          << instance.description << " round " << round << ": " << s.lastBasicObjective << " vs "
          << scalarObj;
      for (int t = 0; t < scalarCount; ++t)
        ASSERT_EQ(s.infeasiblePos[t], scalarList[t]) << instance.description << " round " << round;
      for (int j = 0; j < N; ++j)
        ASSERT_TRUE(sameBits(s.basis.x[j], scalarX[j]))
            << instance.description << " round " << round << " column " << j;
      ++cases;
      withInfeasible += scalarCount > 0;
      withMany += scalarCount > 2 && scalarCount < m;
      oddM += m % 2;
      withSpecial += special;
    }
  }
  // Not vacuous: counts of several sizes, odd m (the scalar tail), infinite non-basic values.
  EXPECT_GT(cases, 600);
  EXPECT_GT(withInfeasible, cases / 2);
  EXPECT_GT(withMany, cases / 4);
  EXPECT_GT(oddM, cases / 5);
  EXPECT_GT(withSpecial, cases / 10);
}

}  // namespace
