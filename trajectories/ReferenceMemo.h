// trajectories::ReferenceMemo — a fixed-size memo of Reference::evaluate keyed by the exact time.
//
// Why (issue 20): a receding-horizon controller evaluates the reference at H prediction times
// every sample, t_k + (j + δ)·Δt_pred, and most of them are, bit for bit, times it evaluated at an
// earlier sample (Δt_pred a multiple of dt: the sample k + Δt_pred/dt asks for the same nodes one
// step on). Measured on the default runs (dt = 1 ms, H = 50): arm-offset (Δt_pred = 10 ms) asks
// for 2.2 new times per sample, arm-wall (5 ms) for 2.0; the rest were already evaluated (an
// exact repeat in 96 % of the cases, the others one ulp away, which is a new time here). The
// arm's inverse kinematics costs ~2.1 k instructions per evaluation (callgrind): 105 k of the
// 300 k instructions of arm-offset's controller per sample went there.
//
// Contract: value(t) is, bitwise, reference.evaluate(t) — Reference::evaluate must depend on t
// alone (trajectories/Reference.h). A hit needs the same bit pattern of t (so 0.0 and −0.0 are
// different times). Storage: a 2-way set-associative table of `sets` sets (a power of two),
// each slot a time and size() values; a miss evaluates into the set's older slot. No heap
// allocation after the constructor; a lookup is one hash and at most two compares.
// Not thread-safe (value() writes the table).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "trajectories/Reference.h"

namespace trajectories {

class ReferenceMemo {
 public:
  // `reference` must outlive the memo. sets is rounded up to a power of two (at least 1).
  ReferenceMemo(const Reference& reference, int sets);

  // The sets a horizon controller needs so that its repeats stay in the table: the live times
  // span H prediction steps, each holding up to stepsPerPrediction = ⌈Δt_pred / dt⌉ distinct
  // sample grids, and twice that many sets (of two slots) keeps conflict evictions rare
  // (measured on arm-offset: 2.2 new evaluations per sample at 1024 sets, 6.5 at 512). Capped so
  // that the table holds at most ~2^17 doubles (1 MiB).
  static int setsForHorizon(int horizon, int stepsPerPrediction, int referenceSize);

  // x_d(t) (size() values; valid until the next call of value()).
  const double* value(double t);

  int size() const { return size_; }
  long long evaluations() const { return evaluations_; }  // misses so far
  long long lookups() const { return lookups_; }

 private:
  const Reference* reference_;
  int size_ = 0;
  int setBits_ = 0;                  // sets = 2^setBits_
  std::vector<std::uint64_t> keys_;  // 2 per set: the time's bit pattern
  std::vector<char> filled_;         // 2 per set
  std::vector<char> older_;          // per set: the slot (0 / 1) to replace next
  std::vector<double> values_;       // 2 · size_ per set
  Eigen::VectorXd scratch_;          // evaluate's output (size_; no allocation: evaluate keeps it)
  long long evaluations_ = 0, lookups_ = 0;
};

}  // namespace trajectories
