#include "trajectories/ReferenceMemo.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace trajectories {

namespace {

constexpr std::uint64_t kFibonacci = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio
constexpr long long kMaxDoubles = 1ll << 17;

std::uint64_t bitsOf(double t) {
  std::uint64_t b;
  std::memcpy(&b, &t, sizeof b);
  return b;
}

}  // namespace

ReferenceMemo::ReferenceMemo(const Reference& reference, int sets)
    : reference_(&reference), size_(reference.size()) {
  if (size_ < 1) throw std::invalid_argument("ReferenceMemo: the reference has no values");
  while ((1 << setBits_) < sets && setBits_ < 30) ++setBits_;
  const std::size_t slots = std::size_t{2} << setBits_;
  keys_.assign(slots, 0);
  filled_.assign(slots, 0);
  older_.assign(slots / 2, 0);
  values_.assign(slots * static_cast<std::size_t>(size_), 0.0);
  scratch_ = Eigen::VectorXd::Zero(size_);
}

int ReferenceMemo::setsForHorizon(int horizon, int stepsPerPrediction, int referenceSize) {
  const long long want = 2ll * std::max(1, horizon) * std::max(1, stepsPerPrediction);
  const long long cap = std::max(1ll, kMaxDoubles / (2ll * (std::max(1, referenceSize) + 1)));
  long long sets = 1;
  while (sets < std::min(want, cap)) sets *= 2;
  while (sets > cap) sets /= 2;
  return static_cast<int>(sets);
}

const double* ReferenceMemo::value(double t) {
  ++lookups_;
  const std::uint64_t key = bitsOf(t);
  const std::size_t set = setBits_ == 0 ? 0 : static_cast<std::size_t>((key * kFibonacci) >> (64 - setBits_));
  const std::size_t a = 2 * set;
  for (std::size_t slot = a; slot < a + 2; ++slot)
    if (filled_[slot] && keys_[slot] == key) {
      older_[set] = static_cast<char>(slot == a);  // the other slot is now the older one
      return values_.data() + slot * size_;
    }
  const std::size_t slot = a + static_cast<std::size_t>(older_[set]);
  reference_->evaluate(t, &scratch_);
  ++evaluations_;
  if (scratch_.size() != size_)
    throw std::logic_error("ReferenceMemo: the reference's evaluate changed its size");
  double* out = values_.data() + slot * size_;
  std::copy(scratch_.data(), scratch_.data() + size_, out);
  keys_[slot] = key;
  filled_[slot] = 1;
  older_[set] = static_cast<char>(slot == a);
  return out;
}

}  // namespace trajectories
