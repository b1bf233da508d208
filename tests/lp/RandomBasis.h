// Test helpers: a SimplexCore loaded with a model on its slack basis, and random structurals
// swapped into that basis (a start for tests of the factor and of the passes over x_B and d,
// which the caller then repairs and factors with repairAndFactor).
#pragma once

#include <cstdint>
#include <random>

#include "lp/model/Model.h"
#include "lp/simplex/SimplexCore.h"

namespace lp::testlp {

// Loads model into s (scaled LP, work storage, tolerances) on the slack basis.
inline void loadOnSlackBasis(lp::detail::SimplexCore& s, const lp::Model& model) {
  s.lp.load(model);
  s.setup(model);
  s.lp.setTolerances(s.options);
  s.slackBasis();
}

// m tries: a random non-basic structural replaces the basic variable of a random position,
// which goes to its lower bound. The basis may be singular; the caller repairs it.
inline void swapInRandomStructurals(lp::detail::SimplexCore& s, std::mt19937_64& rng) {
  const int m = s.lp.m, n = s.lp.n;
  for (int swap = 0; swap < m; ++swap) {
    const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(n));
    const int k = static_cast<int>(rng() % static_cast<std::uint64_t>(m));
    if (s.basis.isBasic(j)) continue;
    const int old = s.basis.basicVar[k];
    s.basis.basisPos[old] = -1;
    s.basis.status[old] = lp::VarStatus::kAtLower;
    s.placeNonbasic(old);
    s.basis.basicVar[k] = j;
    s.basis.basisPos[j] = k;
    s.basis.status[j] = lp::VarStatus::kBasic;
  }
}

}  // namespace lp::testlp
