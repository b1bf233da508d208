// dynamics::counterGaussian — reproducible standard-normal numbers without generator state.
//
// counterGaussian(seed, stream, index, channel) is a pure function: the same four integers give
// the same number on every call, in any order, from any thread, with no allocation. A run that
// needs "sample k, channel i" of a seeded random signal asks for exactly that entry instead of
// drawing a sequence, so a signal can be evaluated ahead of time, re-evaluated after reset(), or
// skipped ahead, and stays the same. `stream` separates independent signals that share one seed
// (the input disturbance uses kDisturbanceStream; measurement noise should use its own value).
//
// Method: the four integers are mixed with SplitMix64's finalizer (Steele, Lea, Flood 2014) into
// two 53-bit uniforms u1 ∈ (0, 1], u2 ∈ [0, 1), turned into one normal by Box–Muller,
// sqrt(−2 ln u1) cos(2π u2). Tested for mean, variance, tail frequencies and independence of
// neighbouring indices and channels (tests/dynamics/TestCounterGaussian.cpp). Cost: about 40 ns
// (two hashes, one log, one sqrt, one cos).
#pragma once

#include <cstdint>

namespace dynamics {

// Stream of the Simbody-applied input disturbance (InputDisturbance's `random:STD`).
inline constexpr std::uint64_t kDisturbanceStream = 0x64697374;  // "dist"
// Stream of the measurement noise (app's --noise-std): independent of the disturbance's.
inline constexpr std::uint64_t kMeasurementStream = 0x6d656173;  // "meas"

// A standard normal number (mean 0, variance 1), a pure function of its arguments.
double counterGaussian(std::uint64_t seed, std::uint64_t stream, std::int64_t index, int channel);

}  // namespace dynamics
