// Internal: two small loops shared by lp/factor's files (BasisFactor.cpp, BasisFactorize.cpp,
// BasisReplay.cpp). Not part of the public API.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The same as subtractScaledFourARound for *distinct* idx[begin..end) (a column of L or U, a
// pivot eta: each row or position once), two entries in the lanes of one SSE2 register:
// v[idx[t]] and v[idx[t + 1]] are gathered into a register (movsd + movhpd), the pair of values
// val[t..t+1] is multiplied by x in one mulpd and subtracted in one subpd, and the lanes are
// stored back. Each lane is the scalar loop's val[t]·x and v − (val[t]·x) (IEEE per lane under
// the same MXCSR, NaN, ±inf and ±0 included), so the same bits; the entries of a round are
// loaded before any is stored, which is why the indices must be distinct. kPairs pairs a round
// (2 or 4), then single pairs, then the odd entry. Issue 20, the horizon LP's zero-pivot sample
// (BasisFactor.h has the measurements): the dense ftran's pivot etas (57-290 entries at
// mass-offset) take 4 pairs a round (-7 % instructions against 2). On L's and U's columns
// (chain-long) it cut instructions but not wall-clock time, so they keep the scalar loops.
// Without SSE2 it is subtractScaledFourARound.
template <int kPairs>
inline void subtractScaledPairs(double* v, const int* idx, const double* val, int begin, int end,
                                double x) {
  static_assert(kPairs == 2 || kPairs == 4, "2 or 4 pairs a round");
#if defined(__SSE2__)
  const __m128d x2 = _mm_set1_pd(x);
  auto pair = [&](int t) {  // entries t and t + 1
    const int i0 = idx[t], i1 = idx[t + 1];
    const __m128d r =
        _mm_sub_pd(_mm_loadh_pd(_mm_load_sd(v + i0), v + i1), _mm_mul_pd(_mm_loadu_pd(val + t), x2));
    _mm_storel_pd(v + i0, r);
    _mm_storeh_pd(v + i1, r);
  };
  int t = begin;
  for (; t + 2 * kPairs <= end; t += 2 * kPairs) {
    int i[2 * kPairs];
    __m128d r[kPairs];
    for (int k = 0; k < 2 * kPairs; ++k) i[k] = idx[t + k];
    for (int k = 0; k < kPairs; ++k) {
      const __m128d p = _mm_mul_pd(_mm_loadu_pd(val + t + 2 * k), x2);
      r[k] = _mm_sub_pd(_mm_loadh_pd(_mm_load_sd(v + i[2 * k]), v + i[2 * k + 1]), p);
    }
    for (int k = 0; k < kPairs; ++k) {
      _mm_storel_pd(v + i[2 * k], r[k]);
      _mm_storeh_pd(v + i[2 * k + 1], r[k]);
    }
  }
  if constexpr (kPairs == 4) {
    for (; t + 2 <= end; t += 2) pair(t);
  } else {
    if (t + 2 <= end) {
      pair(t);
      t += 2;
    }
  }
  if (t < end) v[idx[t]] -= val[t] * x;
#else
  subtractScaledFourARound(v, idx, val, begin, end, x);
#endif
}

}  // namespace lp::detail
