// counterGaussian: a pure function of (seed, stream, index, channel) with the moments, tails and
// independence of a standard normal sequence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "dynamics/CounterGaussian.h"

namespace {

using dynamics::counterGaussian;
using dynamics::kDisturbanceStream;

constexpr int kDraws = 200000;

std::vector<double> draws(std::uint64_t seed, std::uint64_t stream, int channel) {
  std::vector<double> z(kDraws);
  for (int k = 0; k < kDraws; ++k) z[k] = counterGaussian(seed, stream, k, channel);
  return z;
}

double mean(const std::vector<double>& z) {
  double s = 0;
  for (double v : z) s += v;
  return s / static_cast<double>(z.size());
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += a[i] * b[i];
    saa += a[i] * a[i];
    sbb += b[i] * b[i];
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(CounterGaussian, IsAPureFunctionOfItsArguments) {
  const double z = counterGaussian(7, kDisturbanceStream, 123456, 1);
  for (int k = 0; k < 1000; ++k) counterGaussian(7, kDisturbanceStream, k, 0);  // no hidden state
  EXPECT_EQ(counterGaussian(7, kDisturbanceStream, 123456, 1), z);
  EXPECT_NE(counterGaussian(8, kDisturbanceStream, 123456, 1), z);
  EXPECT_NE(counterGaussian(7, kDisturbanceStream + 1, 123456, 1), z);
  EXPECT_NE(counterGaussian(7, kDisturbanceStream, 123457, 1), z);
  EXPECT_NE(counterGaussian(7, kDisturbanceStream, 123456, 0), z);
  EXPECT_TRUE(std::isfinite(counterGaussian(0, 0, -5, 0)));
}

TEST(CounterGaussian, HasTheMomentsAndTailsOfAStandardNormal) {
  const std::vector<double> z = draws(1, kDisturbanceStream, 0);
  // Standard errors over 200 k draws: mean 0.0022, variance 0.0032; bounds are about 4.5 of them.
  const double m = mean(z);
  double var = 0, fourth = 0;
  int beyond2 = 0, beyond3 = 0;
  for (double v : z) {
    var += (v - m) * (v - m);
    fourth += std::pow(v - m, 4);
    beyond2 += std::abs(v) > 2;
    beyond3 += std::abs(v) > 3;
  }
  var /= kDraws;
  fourth /= kDraws;
  EXPECT_LE(std::abs(m), 0.01);
  EXPECT_LE(std::abs(var - 1.0), 0.015);
  EXPECT_LE(std::abs(fourth / (var * var) - 3.0), 0.1);  // kurtosis of a normal
  // P(|Z| > 2) = 4.550 %, P(|Z| > 3) = 0.270 % (binomial standard errors 0.047 %, 0.012 %).
  EXPECT_NEAR(beyond2 / static_cast<double>(kDraws), 0.04550, 0.0025);
  EXPECT_NEAR(beyond3 / static_cast<double>(kDraws), 0.00270, 0.0006);
}

TEST(CounterGaussian, NeighbouringIndicesChannelsAndSeedsAreUncorrelated) {
  const std::vector<double> a = draws(1, kDisturbanceStream, 0);
  const std::vector<double> b = draws(1, kDisturbanceStream, 1);
  const std::vector<double> c = draws(2, kDisturbanceStream, 0);
  const std::vector<double> lagged(a.begin() + 1, a.end());
  const std::vector<double> head(a.begin(), a.end() - 1);
  // Standard error of a correlation over 200 k pairs: 0.0022.
  EXPECT_LE(std::abs(correlation(head, lagged)), 0.01);
  EXPECT_LE(std::abs(correlation(a, b)), 0.01);
  EXPECT_LE(std::abs(correlation(a, c)), 0.01);
}

}  // namespace
