#include "dynamics/CounterGaussian.h"

#include <cmath>

namespace dynamics {

namespace {

// SplitMix64's output function: a bijective avalanche mix of 64 bits.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

constexpr double kTwoPi = 6.283185307179586;
constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;

}  // namespace

double counterGaussian(std::uint64_t seed, std::uint64_t stream, std::int64_t index, int channel) {
  // Chained mixing: every input changes every output bit.
  const std::uint64_t key = mix(mix(seed) ^ stream);
  const std::uint64_t h =
      mix(mix(key ^ static_cast<std::uint64_t>(index)) ^ static_cast<std::uint64_t>(channel));
  const std::uint64_t g = mix(h);
  const double u1 = static_cast<double>((h >> 11) + 1) * kTwoToMinus53;  // (0, 1]: log is finite
  const double u2 = static_cast<double>(g >> 11) * kTwoToMinus53;        // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
}

}  // namespace dynamics
