// Internal: two small loops shared by lp/factor's files (BasisFactor.cpp, BasisFactorize.cpp,
// BasisReplay.cpp). Not part of the public API.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace lp::detail {

// reserve() that also writes the reserved storage once: the pages are then mapped at set-up
// rather than on first use, where a page fault (several µs on a virtual machine) would land in
// whichever control sample first grows the vector that far.
template <class T>
inline void reserveTouched(std::vector<T>& v, std::size_t capacity) {
  v.assign(std::max(capacity, v.size()), T{});
  v.clear();
}

// v[idx[t]] -= val[t]·x for t in [begin, end), four entries a round with the four products
// first: before any store to v the compiler may load and multiply the four values together (v
// may alias val as far as it knows). Each entry's product and subtraction are the plain loop's,
// in the same order, so the same bits (issue 20: the eta sweep and long U columns of the dense
// ftran; BasisFactor.h has the numbers).
inline void subtractScaledFourARound(double* v, const int* idx, const double* val, int begin,
                                     int end, double x) {
  int t = begin;
  for (; t + 4 <= end; t += 4) {
    const double p0 = val[t] * x, p1 = val[t + 1] * x;
    const double p2 = val[t + 2] * x, p3 = val[t + 3] * x;
    const int i0 = idx[t], i1 = idx[t + 1], i2 = idx[t + 2], i3 = idx[t + 3];
    v[i0] -= p0;
    v[i1] -= p1;
    v[i2] -= p2;
    v[i3] -= p3;
  }
  for (; t < end; ++t) v[idx[t]] -= val[t] * x;
}

// s − Σ val[t]·v[idx[t]] for t in [begin, end), subtracted one entry after the other in t order
// (the btran's eta rows), four entries a round with the four products first: the plain loop's
// products and subtractions in the same order, so the same bits, with a quarter of the loop
// overhead (issue 20: the dual pivots' btran eta rows, ~7 instructions an entry).
inline double subtractDotFourARound(double s, const double* v, const int* idx, const double* val,
                                    int begin, int end) {
  int t = begin;
  for (; t + 4 <= end; t += 4) {
    const double p0 = val[t] * v[idx[t]], p1 = val[t + 1] * v[idx[t + 1]];
    const double p2 = val[t + 2] * v[idx[t + 2]], p3 = val[t + 3] * v[idx[t + 3]];
    s -= p0;
    s -= p1;
    s -= p2;
    s -= p3;
  }
  for (; t < end; ++t) s -= val[t] * v[idx[t]];
  return s;
}

}  // namespace lp::detail
