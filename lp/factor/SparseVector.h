// lp::detail::SparseVector — a vector of fixed size m together with the list of its non-zero
// positions: the operand of BasisFactor's sparse solves (ftranSparse, btranSparse, update) and of
// the simplex's row pricing, in place of raw (double*, int*, count) triples. HiGHS calls the same
// thing HVector (array, index, count).
//
// Invariant, relied on by clear() and by the hypersparse solves: when count ≥ 0, every entry at a
// position not listed in index[0..count) is exactly 0 (listed entries may be 0 after
// cancellation, and a position is listed at most once). count = kUnknownPattern says that the
// entries were written without listing them (a dense right-hand side, a scatter): the solves then
// treat the vector as dense, return the pattern of their result, and clear() zeroes all of it.
//
// Memory: setup() allocates; nothing else does (index has capacity size from the start).
#pragma once

#include <algorithm>
#include <vector>

namespace lp::detail {

struct SparseVector {
  static constexpr int kUnknownPattern = -1;
  // clear() zeroes only the listed positions below this fraction of the size (cheaper than a
  // dense fill; above it a fill is as fast and touches memory in order).
  static constexpr double kSparseClearDensity = 0.3;

  std::vector<double> value;  // size entries, indexed by row or basis position
  std::vector<int> index;     // index[0..count): the non-zero positions (any order)
  int count = 0;

  // size zeros, empty pattern.
  void setup(int size) {
    value.assign(size, 0.0);
    index.assign(size, 0);
    count = 0;
  }
  int size() const { return static_cast<int>(value.size()); }

  // All entries zero, empty pattern: O(count) for a sparse vector, O(size) otherwise.
  void clear() {
    if (count >= 0 && count < kSparseClearDensity * size()) {
      double* val = value.data();
      const int* idx = index.data();
      for (int t = 0; t < count; ++t) val[idx[t]] = 0.0;
    } else {
      std::fill(value.begin(), value.end(), 0.0);
    }
    count = 0;
  }

  // Appends entry i (which must be zero and unlisted) with value v.
  void push(int i, double v) {
    value[i] = v;
    index[count++] = i;
  }

  // This vector becomes a copy of other (same size): same values, same pattern.
  void copyFrom(const SparseVector& other) {
    clear();
    if (other.count < 0) {
      value = other.value;
      count = kUnknownPattern;
      return;
    }
    const int* from = other.index.data();
    const double* fromValue = other.value.data();
    int* to = index.data();
    double* toValue = value.data();
    const int n = other.count;
    for (int t = 0; t < n; ++t) {
      const int i = from[t];
      toValue[i] = fromValue[i];
      to[t] = i;
    }
    count = n;
  }

  // Σ v_i² over the pattern, in pattern order (count ≥ 0).
  double squaredNorm() const {
    const double* val = value.data();
    const int* idx = index.data();
    double sum = 0.0;
    for (int t = 0; t < count; ++t) sum += val[idx[t]] * val[idx[t]];
    return sum;
  }

  // Rebuilds the pattern from the values (after dense writes): O(size), ascending positions.
  void pack() {
    const int n = size();
    count = 0;
    for (int i = 0; i < n; ++i) {
      index[count] = i;
      count += value[i] != 0.0;  // branch-free
    }
  }
};

}  // namespace lp::detail
