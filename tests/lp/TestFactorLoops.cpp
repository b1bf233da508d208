// lp/factor/FactorLoops.h: subtractScaledPairs<2> and <4> (two entries a register in SSE2 lanes,
// gathered and scattered; 2 or 4 pairs a round) against the plain loop v[idx[t]] -= val[t]·x, bit for bit, on random distinct
// index sets of every length 0..41 (odd and even, so the pair and the single tail both run),
// ranges starting at odd and even offsets (unaligned pairs of val), and values and multipliers
// that include ±0, ±inf, NaN and subnormals, where the lanes must do exactly what the scalar
// operations do (the sign of a zero difference, NaN propagation); and subtractScaledFourARound
// against the same loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "lp/factor/FactorLoops.h"

namespace {

using lp::detail::subtractScaledFourARound;
using lp::detail::subtractScaledPairs;

// The reference: the plain loop of the dense ftran before issue 20's kernels.
void plainLoop(double* v, const int* idx, const double* val, int begin, int end, double x) {
  for (int t = begin; t < end; ++t) v[idx[t]] -= val[t] * x;
}

std::uint64_t bitsOf(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

// A value that is special one time in `specialEvery` (±0, ±inf, NaN, subnormal, huge).
double randomValue(std::mt19937& gen, int specialEvery) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  if (static_cast<int>(gen() % specialEvery) != 0) return u(gen);
  const double inf = std::numeric_limits<double>::infinity();
  const double specials[] = {0.0,
                             -0.0,
                             inf,
                             -inf,
                             std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::denorm_min(),
                             -3.0 * std::numeric_limits<double>::denorm_min(),
                             1e300,
                             -1e-300};
  return specials[gen() % (sizeof specials / sizeof specials[0])];
}

void expectSameBits(const std::vector<double>& a, const std::vector<double>& b, int len,
                    int begin, double x) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(bitsOf(a[i]), bitsOf(b[i]))
        << "entry " << i << ": " << a[i] << " vs " << b[i] << " (length " << len << ", begin "
        << begin << ", x " << x << ")";
  }
}

TEST(FactorLoops, PairsAndFourARoundReproduceThePlainLoopBitForBit) {
  std::mt19937 gen(20);
  const double xs[] = {0.75, -1.5, 0.0, -0.0, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN(), 1e-310, -3e200};
  int cases = 0, specialsSeen = 0;
  for (int round = 0; round < 40; ++round) {
    for (int len = 0; len <= 41; ++len) {
      const int m = len + static_cast<int>(gen() % 30);
      const int begin = static_cast<int>(gen() % 3);  // odd and even starts
      // Distinct positions of v, in random order (a column of L or U, an eta).
      std::vector<int> perm(m);
      std::iota(perm.begin(), perm.end(), 0);
      std::shuffle(perm.begin(), perm.end(), gen);
      std::vector<int> idx(begin + len + 2, -1);
      std::vector<double> val(begin + len + 2, std::numeric_limits<double>::quiet_NaN());
      for (int t = 0; t < len; ++t) {
        idx[begin + t] = perm[t];
        val[begin + t] = randomValue(gen, round < 10 ? 1000000 : 6);
      }
      std::vector<double> v(m);
      for (double& d : v) {
        d = randomValue(gen, round < 10 ? 1000000 : 5);
        specialsSeen += !(std::fabs(d) > 0.0 && std::fabs(d) < 1e300) || d == 0.0;
      }
      const double x = round % 2 == 0 ? randomValue(gen, 1000000) : xs[gen() % 8];
      std::vector<double> want = v, pairs = v, pairs4 = v, four = v;
      plainLoop(want.data(), idx.data(), val.data(), begin, begin + len, x);
      subtractScaledPairs<2>(pairs.data(), idx.data(), val.data(), begin, begin + len, x);
      subtractScaledPairs<4>(pairs4.data(), idx.data(), val.data(), begin, begin + len, x);
      subtractScaledFourARound(four.data(), idx.data(), val.data(), begin, begin + len, x);
      expectSameBits(want, pairs, len, begin, x);
      expectSameBits(want, pairs4, len, begin, x);
      expectSameBits(want, four, len, begin, x);
      if (HasFailure()) return;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 40 * 42);
  EXPECT_GT(specialsSeen, 1000);
}

// The signs of zero differences: v = −0 minus a product +0 stays −0, minus −0 becomes +0
// (round to nearest), for each lane of a pair and for the single tail.
TEST(FactorLoops, PairsKeepTheSignOfZeroDifferences) {
  const int idx[] = {0, 1, 2, 3, 4};
  const double val[] = {0.0, -0.0, 0.0, -0.0, 0.0};
  for (const double x : {1.0, -1.0}) {
    std::vector<double> want(5, -0.0), got(5, -0.0), got4(5, -0.0);
    plainLoop(want.data(), idx, val, 0, 5, x);
    subtractScaledPairs<2>(got.data(), idx, val, 0, 5, x);
    subtractScaledPairs<4>(got4.data(), idx, val, 0, 5, x);
    for (int i = 0; i < 5; ++i) {
      EXPECT_EQ(bitsOf(want[i]), bitsOf(got[i])) << i;
      EXPECT_EQ(bitsOf(want[i]), bitsOf(got4[i])) << i;
    }
    EXPECT_TRUE(std::signbit(got[0]) == (x > 0));  // −0 − (+0·x)
  }
}

}  // namespace
