// Random LP generator for property tests: every instance carries its true status, and optimal ones
// their true optimum, known by construction (not by any solver).
//
// Construction (minimise cᵀx, rl ≤ Ax ≤ ru, l ≤ x ≤ u):
//   - Optimal: pick x0 and, per column, a place (at lower, at upper, fixed, interior, free); the row
//     activities a = A x0 and, per row, a type (equality, range, ≤, ≥, free row) with a chosen active
//     bound or slack. Pick duals y (sign allowed by the active bound, 0 for inactive rows) and
//     reduced costs d (sign allowed by the column's place, 0 for interior/free columns) and set
//     c = Aᵀy + d. Then x0 is feasible, (y, d) is dual feasible and complementary: x0 is optimal with
//     objective cᵀx0 + offset. "Degenerate" instances use small integers, most y and d zero at
//     active bounds, duplicated columns and rows: many optimal bases and ties.
//   - Infeasible: an optimal instance (so the dual stays feasible: the problem is plainly primal
//     infeasible, not also dual infeasible) plus rows that contradict: a row that is the sum of two
//     rows with a lower bound above the sum of their upper bounds, an equality out of reach of the
//     column boxes, or a pair a·x ≤ t, a·x ≥ t + δ.
//   - Unbounded: an optimal instance (so x0 stays feasible) plus a ray: a column with negative cost
//     whose entries only loosen rows (positive in ≥-only rows, negative in ≤-only rows), or a pair of
//     columns p, q ≥ 0 with a_q = −a_p anywhere and c_p + c_q < 0.
//   - "Badly scaled": rows and columns scaled by log-uniform factors in [1e-3, 1e3] (the controller's
//     u columns are ~1e-3).
//   - Huge bounds (RandomLpSpec::hugeBoundShare, any kind): inactive bounds moved to huge finite
//     values, infinite ones written as magnitudes from 1e20 on.
// Deterministic: everything comes from std::mt19937_64 seeded by the instance seed; draws go through
// our own uniform helpers (not std::*_distribution, whose output differs between standard libraries).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "lp/model/Model.h"
#include "lp/solver/Solver.h"

namespace lp::testlp {

enum class LpKind { kOptimal, kDegenerate, kBadlyScaled, kInfeasible, kUnbounded };

inline const char* toString(LpKind k) {
  switch (k) {
    case LpKind::kOptimal: return "optimal";
    case LpKind::kDegenerate: return "degenerate";
    case LpKind::kBadlyScaled: return "badly-scaled";
    case LpKind::kInfeasible: return "infeasible";
    case LpKind::kUnbounded: return "unbounded";
  }
  return "?";
}

// Huge finite bounds lie 1e4 .. 1e6 away from the optimum (data and solutions are O(10)). Not
// further: with the solvers' tolerances of 1e-9 a double-precision simplex cannot promise 1e-7 on
// the objective and the KKT figures beyond that. Measured over 1,500 random LPs of the property
// mix, half their inactive bounds moved, failures (status, objective 1e-7 or KKT 1e-7 against
// the construction = the exact answer) of the in-house simplex / GLPK / CLP:
//   1e2 .. 1e4: 0 / 0 / 0     1e4 .. 1e6: 0 / 7 / 0      1e6 .. 1e9: 19 / 158 / 5
//   1e9 .. 1e12: 141 / 513 / 131      1e12 .. 1e15: 202 / 597 / 184
// (a vertex on the far side of a degenerate optimal face, basic values off by |bound| · 1e-16,
// a bound violation of 5e-9 from rounding taken for infeasibility). Magnitudes from 1e20 on are
// infinite for every solver (lp::solverBound) and are drawn separately (0 failures).
inline constexpr double kHugeBoundMin = 1e4, kHugeBoundMax = 1e6;

struct RandomLpSpec {
  LpKind kind = LpKind::kOptimal;
  int rows = 10;
  int cols = 10;
  int entriesPerColumn = 3;       // expected nonzeros per column (at least 1 unless rows == 0)
  double freeColumnShare = 0.1;   // share of free columns
  double equalityRowShare = 0.2;  // share of equality rows
  double rangeRowShare = 0.2;     // share of range rows
  // Huge bounds (issue 14): this share of the bounds no optimum touches (the far side of a box
  // whose column sits at the other bound or inside, the slack side of a row; optimal kinds only)
  // moves to a huge finite distance (log-uniform kHugeBoundMin .. kHugeBoundMax), and this share of the infinite
  // bounds is written as a magnitude from 1e20 on (log-uniform 1e20 .. 1e300, or DBL_MAX), which
  // every solver reads as infinite (lp::solverBound). The true status and optimum stay those of
  // the construction. 0 draws nothing (instances of the other kinds are unchanged).
  double hugeBoundShare = 0.0;
  // Exact data: every drawn number is rounded to a multiple of 1/64 and the scale factors to
  // powers of two, so that A x0, the row bounds made from it and c = Aᵀy + d are exact in
  // double: the constructed answer is then the exact answer of the stored LP (what exact GLPK
  // computes), not one within rounding of it (a degenerate vertex whose equalities are off by
  // 1e-16 is exactly infeasible; a free column with d = 1e-16 is exactly unbounded). Same draws,
  // so off by default keeps the instances of the other tests.
  bool exactData = false;
};

struct RandomLp {
  Model model;
  Status expectedStatus = Status::kOptimal;
  double expectedObjective = 0.0;  // valid when expectedStatus == kOptimal
  std::vector<double> x0;          // an optimal point (optimal kinds), a feasible point (unbounded)
  std::string description;         // seed, kind and size, for failure messages
};

namespace detail {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int integer(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  double logUniform(double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }

 private:
  std::mt19937_64 engine_;
};

// Place of a column relative to its bounds at x0.
enum class ColPlace { kAtLower, kAtUpper, kFixed, kInterior, kFree };
// Row type and where the activity sits.
enum class RowPlace { kEquality, kRangeAtLower, kRangeAtUpper, kRangeInside, kGeActive, kGeSlack,
                      kLeActive, kLeSlack, kFreeRow };

}  // namespace detail

// Generates one instance. Cost: O(rows·cols) worst case (dense rows in degenerate duplication),
// typically O(nnz).
inline RandomLp makeRandomLp(const RandomLpSpec& spec, std::uint64_t seed) {
  using detail::ColPlace;
  using detail::RowPlace;
  detail::Rng rng(seed * 0x9E3779B97F4A7C15ull + 12345);
  // RandomLpSpec::exactData: q rounds a drawn value to the 1/64 grid (positive ones stay > 0),
  // pow2 a scale factor to a power of two.
  const auto q = [&](double v) {
    if (!spec.exactData) return v;
    const double r = std::ldexp(std::round(std::ldexp(v, 6)), -6);
    return v > 0 && r <= 0 ? 0x1.0p-6 : r;
  };
  const auto pow2 = [&](double s) { return spec.exactData ? std::exp2(std::round(std::log2(s))) : s; };
  const bool degenerate = spec.kind == LpKind::kDegenerate;
  const bool scaled = spec.kind == LpKind::kBadlyScaled;
  const int m = spec.rows, n = spec.cols;

  auto value = [&]() {  // a matrix/bound magnitude
    if (degenerate) return static_cast<double>(rng.integer(-3, 3));
    return q(rng.uniform(-10, 10));
  };

  // --- matrix (dense scratch for simplicity: sizes are at most a few hundred) ---
  std::vector<std::vector<double>> A(m, std::vector<double>(n, 0.0));
  const double density = m > 0 ? std::min(1.0, static_cast<double>(spec.entriesPerColumn) / m) : 0;
  for (int j = 0; j < n; ++j) {
    if (m == 0) break;
    bool any = false;
    for (int i = 0; i < m; ++i)
      if (rng.chance(density)) {
        double v = value();
        if (v == 0) v = 1;
        A[i][j] = v;
        any = true;
      }
    if (!any && !rng.chance(0.05)) A[rng.integer(0, m - 1)][j] = degenerate ? 1.0 : q(rng.uniform(0.5, 5));
  }
  if (degenerate && n >= 4) {  // duplicated columns and rows: ties between bases
    for (int t = 0; t < std::max(1, n / 8); ++t) {
      const int a = rng.integer(0, n - 1), b = rng.integer(0, n - 1);
      for (int i = 0; i < m; ++i) A[i][b] = A[i][a];
    }
    for (int t = 0; t < std::max(1, m / 8) && m >= 2; ++t) {
      const int a = rng.integer(0, m - 1), b = rng.integer(0, m - 1);
      A[b] = A[a];
    }
  }
  std::vector<double> rowScale(m, 1.0), colScale(n, 1.0);
  if (scaled) {
    for (double& s : rowScale) s = pow2(rng.logUniform(1e-3, 1e3));
    for (double& s : colScale) s = pow2(rng.logUniform(1e-3, 1e3));
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) A[i][j] *= rowScale[i] * colScale[j];
  }

  // --- columns: bounds and x0 ---
  std::vector<double> l(n), u(n), x0(n);
  std::vector<ColPlace> place(n);
  for (int j = 0; j < n; ++j) {
    const double unit = scaled ? 1.0 / colScale[j] : 1.0;  // keeps A x0 of moderate size
    const double r = rng.uniform();
    ColPlace p;
    if (r < spec.freeColumnShare) p = ColPlace::kFree;
    else if (r < spec.freeColumnShare + 0.05) p = ColPlace::kFixed;
    else {
      const double q = rng.uniform();
      p = degenerate ? (q < 0.6 ? ColPlace::kAtLower : q < 0.8 ? ColPlace::kAtUpper : ColPlace::kInterior)
                     : (q < 0.35 ? ColPlace::kAtLower : q < 0.55 ? ColPlace::kAtUpper : ColPlace::kInterior);
    }
    place[j] = p;
    const double base = (degenerate ? rng.integer(-2, 2) : q(rng.uniform(-5, 5))) * unit;
    const double width = (degenerate ? rng.integer(1, 3) : q(rng.uniform(0.5, 10))) * unit;
    switch (p) {
      case ColPlace::kFree:
        l[j] = -kInf;
        u[j] = kInf;
        x0[j] = base;
        break;
      case ColPlace::kFixed:
        l[j] = u[j] = x0[j] = base;
        break;
      case ColPlace::kAtLower:
        l[j] = base;
        u[j] = rng.chance(0.5) ? kInf : base + width;
        x0[j] = l[j];
        break;
      case ColPlace::kAtUpper:
        u[j] = base;
        l[j] = rng.chance(0.5) ? -kInf : base - width;
        x0[j] = u[j];
        break;
      case ColPlace::kInterior: {
        const int kindOfBox = rng.integer(0, 3);  // boxed, lower only, upper only, free
        l[j] = kindOfBox == 0 || kindOfBox == 1 ? base : -kInf;
        u[j] = kindOfBox == 0 || kindOfBox == 2 ? base + width : kInf;
        x0[j] = base + width * (degenerate ? 0.5 : q(rng.uniform(0.2, 0.8)));
        if (kindOfBox == 2) x0[j] = base + width * 0.5;
        break;
      }
    }
  }

  // --- rows: activities, bounds, place ---
  std::vector<double> act(m, 0.0), rl(m), ru(m);
  std::vector<RowPlace> rowPlace(m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) act[i] += A[i][j] * x0[j];
    const double slack = degenerate ? static_cast<double>(rng.integer(1, 3))
                                    : q(rng.uniform(0.1, 5)) * (scaled ? rowScale[i] : 1.0);
    const double r = rng.uniform();
    RowPlace p;
    if (r < spec.equalityRowShare) p = RowPlace::kEquality;
    else if (r < spec.equalityRowShare + spec.rangeRowShare) {
      const int k = rng.integer(0, 2);
      p = k == 0 ? RowPlace::kRangeAtLower : k == 1 ? RowPlace::kRangeAtUpper : RowPlace::kRangeInside;
    } else if (r < 0.97) {
      const int k = rng.integer(0, 3);
      const bool active = degenerate ? k != 3 : k < 2;
      p = (k % 2 == 0) ? (active ? RowPlace::kGeActive : RowPlace::kGeSlack)
                       : (active ? RowPlace::kLeActive : RowPlace::kLeSlack);
    } else {
      p = RowPlace::kFreeRow;
    }
    rowPlace[i] = p;
    switch (p) {
      case RowPlace::kEquality: rl[i] = ru[i] = act[i]; break;
      case RowPlace::kRangeAtLower: rl[i] = act[i]; ru[i] = act[i] + slack; break;
      case RowPlace::kRangeAtUpper: rl[i] = act[i] - slack; ru[i] = act[i]; break;
      case RowPlace::kRangeInside: rl[i] = act[i] - slack; ru[i] = act[i] + slack; break;
      case RowPlace::kGeActive: rl[i] = act[i]; ru[i] = kInf; break;
      case RowPlace::kGeSlack: rl[i] = act[i] - slack; ru[i] = kInf; break;
      case RowPlace::kLeActive: rl[i] = -kInf; ru[i] = act[i]; break;
      case RowPlace::kLeSlack: rl[i] = -kInf; ru[i] = act[i] + slack; break;
      case RowPlace::kFreeRow: rl[i] = -kInf; ru[i] = kInf; break;
    }
  }

  // --- duals and costs: c = Aᵀy + d ---
  const double zeroShare = degenerate ? 0.6 : 0.15;  // active bounds with zero multiplier
  auto magnitude = [&]() {
    return degenerate ? static_cast<double>(rng.integer(1, 3)) : q(rng.uniform(0.1, 5));
  };
  std::vector<double> y(m, 0.0), d(n, 0.0);
  for (int i = 0; i < m; ++i) {
    const double s = scaled ? 1.0 / rowScale[i] : 1.0;
    const bool zero = rng.chance(zeroShare);
    switch (rowPlace[i]) {
      case RowPlace::kEquality: y[i] = zero ? 0 : (rng.chance(0.5) ? 1 : -1) * magnitude() * s; break;
      case RowPlace::kRangeAtLower:
      case RowPlace::kGeActive: y[i] = zero ? 0 : magnitude() * s; break;
      case RowPlace::kRangeAtUpper:
      case RowPlace::kLeActive: y[i] = zero ? 0 : -magnitude() * s; break;
      default: y[i] = 0; break;
    }
  }
  for (int j = 0; j < n; ++j) {
    const double s = scaled ? colScale[j] : 1.0;
    const bool zero = rng.chance(zeroShare);
    switch (place[j]) {
      case ColPlace::kAtLower: d[j] = zero ? 0 : magnitude() * s; break;
      case ColPlace::kAtUpper: d[j] = zero ? 0 : -magnitude() * s; break;
      case ColPlace::kFixed: d[j] = zero ? 0 : (rng.chance(0.5) ? 1 : -1) * magnitude() * s; break;
      default: d[j] = 0; break;
    }
  }
  std::vector<double> c(n);
  for (int j = 0; j < n; ++j) {
    double v = d[j];
    for (int i = 0; i < m; ++i) v += A[i][j] * y[i];
    c[j] = v;
  }

  RandomLp out;
  out.expectedStatus = Status::kOptimal;

  // --- breaking feasibility or boundedness ---
  std::vector<std::vector<double>> extraRows;  // dense rows over the n original columns
  std::vector<std::pair<double, double>> extraBounds;
  struct ExtraCol {
    std::vector<double> entries;  // per row, size m + extra rows
    double cost, lower, upper;
  };
  std::vector<ExtraCol> extraCols;
  if (spec.kind == LpKind::kInfeasible) {
    out.expectedStatus = Status::kInfeasible;
    const int variant = static_cast<int>(seed % 3);
    const double delta = degenerate ? 1.0 : q(rng.uniform(0.01, 1.0));
    std::vector<int> upperRows;
    for (int i = 0; i < m; ++i)
      if (std::isfinite(ru[i])) upperRows.push_back(i);
    std::vector<int> boxed;
    for (int j = 0; j < n; ++j)
      if (std::isfinite(l[j]) && std::isfinite(u[j])) boxed.push_back(j);
    if (variant == 0 && upperRows.size() >= 2) {
      const int a = upperRows[rng.integer(0, static_cast<int>(upperRows.size()) - 1)];
      int b = upperRows[rng.integer(0, static_cast<int>(upperRows.size()) - 1)];
      if (b == a) b = upperRows[(std::find(upperRows.begin(), upperRows.end(), a) - upperRows.begin() + 1) % upperRows.size()];
      std::vector<double> row(n);
      for (int j = 0; j < n; ++j) row[j] = A[a][j] + A[b][j];
      const double lo = ru[a] + ru[b] + delta;
      extraRows.push_back(row);
      extraBounds.push_back({lo, rng.chance(0.5) ? kInf : lo + 10});
    } else if (variant == 1 && !boxed.empty()) {
      std::vector<double> row(n, 0.0);
      double maxAct = 0;
      const int count = std::min<int>(static_cast<int>(boxed.size()), rng.integer(1, 6));
      for (int t = 0; t < count; ++t) {
        const int j = boxed[rng.integer(0, static_cast<int>(boxed.size()) - 1)];
        if (row[j] != 0) continue;
        row[j] = degenerate ? 1.0 : q(rng.uniform(0.5, 3)) * (rng.chance(0.5) ? 1 : -1);
        maxAct += row[j] > 0 ? row[j] * u[j] : row[j] * l[j];
      }
      extraRows.push_back(row);
      const double b = maxAct + delta;
      extraBounds.push_back({b, b});
    } else {
      std::vector<double> row(n, 0.0);
      for (int j = 0; j < n; ++j)
        if (rng.chance(std::min(1.0, 4.0 / n))) row[j] = degenerate ? 1.0 : q(rng.uniform(-3, 3));
      row[rng.integer(0, n - 1)] = 1.0;
      double t = 0;
      for (int j = 0; j < n; ++j) t += row[j] * x0[j];
      extraRows.push_back(row);
      extraBounds.push_back({-kInf, t});
      extraRows.push_back(row);
      extraBounds.push_back({t + delta, rng.chance(0.5) ? kInf : t + delta + 5});
    }
  } else if (spec.kind == LpKind::kUnbounded) {
    out.expectedStatus = Status::kUnbounded;
    const int variant = static_cast<int>(seed % 2);
    ExtraCol col;
    col.entries.assign(m, 0.0);
    if (variant == 0) {  // a column that only loosens rows
      for (int i = 0; i < m; ++i) {
        if (!rng.chance(0.5)) continue;
        if (std::isfinite(rl[i]) && !std::isfinite(ru[i])) col.entries[i] = q(rng.uniform(0.5, 3));
        else if (!std::isfinite(rl[i]) && std::isfinite(ru[i])) col.entries[i] = -q(rng.uniform(0.5, 3));
        else if (!std::isfinite(rl[i]) && !std::isfinite(ru[i])) col.entries[i] = q(rng.uniform(-3, 3));
      }
      col.cost = -q(rng.uniform(0.1, 2));
      col.lower = 0;
      col.upper = kInf;
      extraCols.push_back(col);
    } else {  // p, q >= 0 with a_q = -a_p and c_p + c_q < 0: a ray hidden among ordinary columns
      for (int i = 0; i < m; ++i)
        if (rng.chance(std::min(1.0, 3.0 / std::max(1, m)))) col.entries[i] = q(rng.uniform(-3, 3));
      col.cost = q(rng.uniform(-2, 2));
      col.lower = 0;
      col.upper = kInf;
      ExtraCol neg = col;
      for (double& v : neg.entries) v = -v;
      neg.cost = -col.cost - q(rng.uniform(0.05, 1));
      extraCols.push_back(col);
      extraCols.push_back(neg);
    }
  }

  // --- assemble the model ---
  Model& model = out.model;
  for (int i = 0; i < m; ++i) model.addRow(rl[i], ru[i]);
  for (const auto& b : extraBounds) model.addRow(b.first, b.second);
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i)
      if (A[i][j] != 0) {
        rows.push_back(i);
        vals.push_back(A[i][j]);
      }
    for (std::size_t e = 0; e < extraRows.size(); ++e)
      if (extraRows[e][j] != 0) {
        rows.push_back(m + static_cast<int>(e));
        vals.push_back(extraRows[e][j]);
      }
    model.addColumn(c[j], l[j], u[j], rows, vals);
  }
  for (const ExtraCol& col : extraCols) {
    std::vector<int> rows;
    std::vector<double> vals;
    for (int i = 0; i < m; ++i)
      if (col.entries[i] != 0) {
        rows.push_back(i);
        vals.push_back(col.entries[i]);
      }
    model.addColumn(col.cost, col.lower, col.upper, rows, vals);
  }
  model.objectiveOffset = degenerate ? 0.0 : q(rng.uniform(-3, 3));

  if (spec.hugeBoundShare > 0.0) {  // after every other draw: see RandomLpSpec::hugeBoundShare
    const bool optimalKind = spec.kind != LpKind::kInfeasible && spec.kind != LpKind::kUnbounded;
    auto huge = [&]() { return rng.logUniform(kHugeBoundMin, kHugeBoundMax); };
    auto infinite = [&](double sign) {
      return sign * (rng.chance(0.1) ? std::numeric_limits<double>::max() : rng.logUniform(1e20, 1e300));
    };
    for (int j = 0; j < n && optimalKind; ++j) {
      const bool lowerFree = place[j] == ColPlace::kAtUpper || place[j] == ColPlace::kInterior;
      const bool upperFree = place[j] == ColPlace::kAtLower || place[j] == ColPlace::kInterior;
      if (upperFree && std::isfinite(model.colUpper[j]) && rng.chance(spec.hugeBoundShare))
        model.colUpper[j] = x0[j] + huge();
      if (lowerFree && std::isfinite(model.colLower[j]) && rng.chance(spec.hugeBoundShare))
        model.colLower[j] = x0[j] - huge();
    }
    for (int i = 0; i < m && optimalKind; ++i) {
      const RowPlace p = rowPlace[i];
      const bool lowerFree = p == RowPlace::kRangeAtUpper || p == RowPlace::kRangeInside ||
                             p == RowPlace::kGeSlack;
      const bool upperFree = p == RowPlace::kRangeAtLower || p == RowPlace::kRangeInside ||
                             p == RowPlace::kLeSlack;
      if (upperFree && std::isfinite(model.rowUpper[i]) && rng.chance(spec.hugeBoundShare))
        model.rowUpper[i] = act[i] + huge();
      if (lowerFree && std::isfinite(model.rowLower[i]) && rng.chance(spec.hugeBoundShare))
        model.rowLower[i] = act[i] - huge();
    }
    auto rewriteInfinite = [&](std::vector<double>& lower, std::vector<double>& upper) {
      for (std::size_t k = 0; k < lower.size(); ++k) {
        if (lower[k] == -kInf && rng.chance(spec.hugeBoundShare)) lower[k] = infinite(-1.0);
        if (upper[k] == kInf && rng.chance(spec.hugeBoundShare)) upper[k] = infinite(1.0);
      }
    };
    rewriteInfinite(model.colLower, model.colUpper);
    rewriteInfinite(model.rowLower, model.rowUpper);
  }

  out.x0 = x0;
  out.x0.resize(model.numCols(), 0.0);
  double objective = model.objectiveOffset;
  for (int j = 0; j < n; ++j) objective += c[j] * x0[j];
  out.expectedObjective = objective;
  out.description = "seed " + std::to_string(seed) + " " + toString(spec.kind) + " " +
                    std::to_string(model.numRows()) + "x" + std::to_string(model.numCols()) +
                    " nnz " + std::to_string(model.A.numNonzeros());
  return out;
}

// The mix used by the property test: instance `index` of a run. Most instances are small (up to
// 25 rows/columns), every 10th is medium (40-100), every 100th large (150-300).
inline RandomLpSpec specForIndex(int index, std::uint64_t seed) {
  detail::Rng rng(seed ^ 0xA5A5A5A5ull);
  RandomLpSpec s;
  static const LpKind kinds[] = {LpKind::kOptimal,    LpKind::kDegenerate, LpKind::kOptimal,
                                 LpKind::kInfeasible, LpKind::kUnbounded,  LpKind::kBadlyScaled,
                                 LpKind::kDegenerate, LpKind::kOptimal};
  s.kind = kinds[index % 8];
  int lo = 1, hi = 25;
  if (index % 100 == 99) { lo = 150; hi = 300; }
  else if (index % 10 == 9) { lo = 40; hi = 100; }
  s.rows = rng.integer(lo, hi);
  s.cols = std::max(1, static_cast<int>(s.rows * rng.uniform(0.5, 2.0)));
  if (s.kind == LpKind::kInfeasible || s.kind == LpKind::kUnbounded) s.rows = std::max(s.rows, 1);
  s.entriesPerColumn = rng.integer(1, std::max(1, std::min(s.rows, 6)));
  s.freeColumnShare = rng.chance(0.3) ? 0.0 : rng.uniform(0.0, 0.3);
  s.equalityRowShare = rng.uniform(0.0, 0.5);
  s.rangeRowShare = rng.uniform(0.0, 0.3);
  return s;
}

}  // namespace lp::testlp
