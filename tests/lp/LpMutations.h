// LPs for the differential test of the solvers (tests/lp/TestSolverDifferential.cpp) whose answer
// nobody knows in advance, next to RandomLp.h's constructed ones:
//   - mutateLp: 1 to 3 random edits of a given LP (the Netlib fixtures in tests/data): a matrix
//     entry scaled by 1e±3..9 or set to ±1e9 (the mutated stair of issue 14), a column fixed or
//     freed, a row made an equality at one of its bounds or freed, a finite bound pushed out to a
//     huge finite value (1e4 .. 1e6 away, RandomLp.h's kHugeBoundMin/Max), an infinite one written as a magnitude from 1e20 on, a
//     cost negated or zeroed, a row or a column rescaled by 10^k (an equivalent LP). The result is
//     always a valid model; its status may be anything.
//   - randomTrackingLp: the tracking LP of lp::TrackingLp (either formulation) for a random plant
//     (n ≤ 12 states, r ≤ 3 inputs, Δ with entries 1e-4 .. 1), weights (some zero), input bounds
//     within the bound policy (finite up to 1e6 exactly, ±inf, or from 1e20 on), state bounds
//     moderate, huge (up to 1e19), infinite or from 1e20 on, and a random sample (p, x_t).
// Deterministic in the seed (RandomLp.h's Rng). Each returns a one-line description for failure
// messages.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"
#include "lp/tracking/TrackingLp.h"
#include "tests/lp/RandomLp.h"

namespace lp::testlp {

inline Model mutateLp(const Model& base, std::uint64_t seed, std::string* what) {
  detail::Rng rng(seed * 0xD1B54A32D192ED03ull + 7);
  Model m = base;
  const int n = m.numCols(), rows = m.numRows(), nnz = m.A.numNonzeros();
  std::string edits;
  auto note = [&](const std::string& s) { edits += (edits.empty() ? "" : ", ") + s; };
  auto pow10 = [&](int lo, int hi) { return std::pow(10.0, rng.integer(lo, hi)); };
  const int count = rng.integer(1, 3);
  for (int e = 0; e < count; ++e) {
    const int kind = rng.integer(0, 10);
    const int j = rng.integer(0, n - 1);
    const int i = rows > 0 ? rng.integer(0, rows - 1) : -1;
    switch (kind) {
      case 0:
      case 1: {
        if (nnz == 0) break;
        const int p = rng.integer(0, nnz - 1);
        if (kind == 0) {
          const double f = pow10(3, 9) * (rng.chance(0.5) ? 1.0 : 1e-12);  // 1e3..1e9 or 1e-9..1e-3
          m.A.value[p] *= f;
          note("entry " + std::to_string(p) + " *= " + std::to_string(f));
        } else {
          m.A.value[p] = rng.chance(0.5) ? -1e9 : 1e9;
          note("entry " + std::to_string(p) + " = " + std::to_string(m.A.value[p]));
        }
        break;
      }
      case 2: {  // fix column j inside its box (at a finite bound when there is one)
        double v = std::isfinite(m.colLower[j]) ? m.colLower[j]
                   : std::isfinite(m.colUpper[j]) ? m.colUpper[j] : 0.0;
        if (std::isfinite(m.colLower[j]) && std::isfinite(m.colUpper[j]) && rng.chance(0.5))
          v = m.colLower[j] + rng.uniform() * (m.colUpper[j] - m.colLower[j]);
        m.colLower[j] = m.colUpper[j] = v;
        note("column " + std::to_string(j) + " fixed");
        break;
      }
      case 3:
        m.colLower[j] = -kInf;
        m.colUpper[j] = kInf;
        note("column " + std::to_string(j) + " free");
        break;
      case 4: {  // row i an equality at one of its finite bounds
        if (i < 0) break;
        const bool lo = std::isfinite(m.rowLower[i]), up = std::isfinite(m.rowUpper[i]);
        if (!lo && !up) break;
        const double v = lo && (!up || rng.chance(0.5)) ? m.rowLower[i] : m.rowUpper[i];
        m.rowLower[i] = m.rowUpper[i] = v;
        note("row " + std::to_string(i) + " equality");
        break;
      }
      case 5:
        if (i < 0) break;
        m.rowLower[i] = -kInf;
        m.rowUpper[i] = kInf;
        note("row " + std::to_string(i) + " free");
        break;
      case 6: {  // a finite bound pushed out to a huge finite value
        const bool col = rows == 0 || rng.chance(0.5);
        double& lo = col ? m.colLower[j] : m.rowLower[i];
        double& up = col ? m.colUpper[j] : m.rowUpper[i];
        const double far = rng.logUniform(kHugeBoundMin, kHugeBoundMax);  // see RandomLp.h
        if (std::isfinite(up) && (rng.chance(0.5) || !std::isfinite(lo))) up += far;
        else if (std::isfinite(lo)) lo -= far;
        note(std::string(col ? "column " : "row ") + std::to_string(col ? j : i) + " huge bound");
        break;
      }
      case 7: {  // an infinite bound written as a magnitude from 1e20 on
        const bool col = rows == 0 || rng.chance(0.5);
        double& lo = col ? m.colLower[j] : m.rowLower[i];
        double& up = col ? m.colUpper[j] : m.rowUpper[i];
        const double big = rng.chance(0.1) ? DBL_MAX : rng.logUniform(1e20, 1e300);
        if (up == kInf) up = big;
        else if (lo == -kInf) lo = -big;
        note(std::string(col ? "column " : "row ") + std::to_string(col ? j : i) + " 1e20+ bound");
        break;
      }
      case 8:
        m.cost[j] = rng.chance(0.5) ? -m.cost[j] : 0.0;
        note("cost " + std::to_string(j) + " changed");
        break;
      case 9: {  // row i scaled by 10^k: the same LP
        if (i < 0) break;
        const double s = pow10(-6, 6);
        for (int q = 0; q < n; ++q)
          for (int p = m.A.colStart[q]; p < m.A.colStart[q + 1]; ++p)
            if (m.A.rowIndex[p] == i) m.A.value[p] *= s;
        m.rowLower[i] *= s;
        m.rowUpper[i] *= s;
        note("row " + std::to_string(i) + " scaled by " + std::to_string(s));
        break;
      }
      case 10: {  // column j scaled: x_j = s x'_j, the same LP in x'
        const double s = pow10(-6, 6);
        for (int p = m.A.colStart[j]; p < m.A.colStart[j + 1]; ++p) m.A.value[p] *= s;
        m.cost[j] *= s;
        m.colLower[j] /= s;
        m.colUpper[j] /= s;
        note("column " + std::to_string(j) + " scaled by " + std::to_string(s));
        break;
      }
    }
  }
  if (what) *what = "seed " + std::to_string(seed) + " mutation of " + base.name + ": " + edits;
  return m;
}

inline Model randomTrackingLp(std::uint64_t seed, std::string* what) {
  detail::Rng rng(seed * 0x9E3779B97F4A7C15ull + 99);
  const int n = rng.integer(1, 12), r = rng.integer(1, std::min(3, n));
  TrackingLpSpec spec;
  spec.formulation = rng.chance(0.5) ? TrackingFormulation::kStandard : TrackingFormulation::kCompact;
  std::vector<Eigen::Triplet<double>> entries;
  for (int j = 0; j < r; ++j) {
    const int touched = rng.integer(0, n - 1);  // every input touches some state
    for (int i = 0; i < n; ++i)
      if (i == touched || rng.chance(0.3))
        entries.emplace_back(i, j, (rng.chance(0.5) ? 1.0 : -1.0) * rng.logUniform(1e-4, 1.0));
  }
  spec.delta.resize(n, r);
  spec.delta.setFromTriplets(entries.begin(), entries.end());
  spec.delta.makeCompressed();
  spec.weights.resize(n);
  for (int i = 0; i < n; ++i) spec.weights[i] = rng.chance(0.2) ? 0.0 : rng.logUniform(0.1, 10.0);
  auto inputBound = [&]() {
    const double u = rng.uniform();
    if (u < 0.5) return rng.logUniform(0.1, 100.0);
    if (u < 0.7) return rng.logUniform(100.0, kMaxFiniteInputBound);
    if (u < 0.8) return kMaxFiniteInputBound;
    if (u < 0.9) return kInf;
    return rng.chance(0.2) ? DBL_MAX : rng.logUniform(1e20, 1e300);
  };
  spec.uLower.resize(r);
  spec.uUpper.resize(r);
  for (int j = 0; j < r; ++j) {
    spec.uLower[j] = -inputBound();
    spec.uUpper[j] = inputBound();
  }
  auto stateBound = [&]() {
    const double u = rng.uniform();
    if (u < 0.5) return rng.logUniform(0.5, 50.0);
    if (u < 0.7) return rng.logUniform(1e6, 1e19);
    if (u < 0.85) return kInf;
    return rng.logUniform(1e20, 1e300);
  };
  spec.xLower.resize(n);
  spec.xUpper.resize(n);
  for (int i = 0; i < n; ++i) {
    spec.xLower[i] = -stateBound();
    spec.xUpper[i] = stateBound();
  }
  Eigen::VectorXd p(n), target(n), u;
  for (int i = 0; i < n; ++i) {
    p[i] = rng.uniform(-5.0, 5.0);
    target[i] = p[i] + (rng.chance(0.2) ? 0.0 : rng.uniform(-1.0, 1.0));
  }
  // The model holds a sample's data once solve() wrote it (the in-house answer is not used).
  TrackingLp tracking(spec, makeSolver("simplex"));
  tracking.solve(p, target, &u);
  if (what)
    *what = "seed " + std::to_string(seed) + " tracking LP " + toString(spec.formulation) +
            " n " + std::to_string(n) + " r " + std::to_string(r);
  return tracking.model();
}

}  // namespace lp::testlp
