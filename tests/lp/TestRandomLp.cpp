// Property test over 1,200 random LPs (tests/lp/RandomLp.h; fixed seeds): optimal, highly
// degenerate, badly scaled, infeasible and unbounded instances with free columns, ranges and
// equality rows, from 1 to 300 rows. Each instance knows its true status and optimum by
// construction. For the in-house simplex, GLPK and CLP we check:
//   - status equals the constructed status (hence the three agree with each other),
//   - the objective equals the constructed optimum within 1e-6 relative,
//   - the answer passes lp::checkKkt (primal, dual feasibility and complementarity) within 1e-9
//     scaled, and the reported reduced costs/objective match the primal/dual values.
// Then warm-start properties: for optimal instances, row bounds (or costs and matrix values) are
// changed and every solver re-solves from its own basis; the simplex is also started from GLPK's
// optimal basis.
// A failure message names the instance index and seed; RandomLp.h regenerates it exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lp/model/KktCheck.h"
#include "lp/solver/Solver.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::Status;
using lp::testlp::RandomLp;

constexpr int kInstances = 1200;
constexpr std::uint64_t kBaseSeed = 20261213;
constexpr double kObjectiveTolerance = 1e-6;  // relative, as the issue asks
constexpr double kKktTolerance = 1e-9;        // scaled, see lp/model/KktCheck.h
const char* const kSolvers[] = {"simplex", "glpk", "clp"};
constexpr int kNumSolvers = 3;

struct SolverOutcome {
  Status status = Status::kNotSolved;
  double objective = 0.0;
  int iterations = 0;
  std::string message;  // solver message, or the exception text
  bool threw = false;
  lp::KktReport kkt;
  lp::Basis basis;
};

struct InstanceOutcome {
  int index = 0;
  std::uint64_t seed = 0;
  std::string description;
  Status expected = Status::kNotSolved;
  double expectedObjective = 0.0;
  SolverOutcome solver[kNumSolvers];
};

SolverOutcome runSolver(const std::string& name, const lp::Model& model) {
  SolverOutcome out;
  try {
    auto s = lp::makeSolver(name);
    s->load(model);
    const lp::Result r = s->solve();
    out.status = r.status;
    out.objective = r.objective;
    out.iterations = r.iterations;
    out.message = r.message;
    out.basis = r.basis;
    if (r.status == Status::kOptimal) out.kkt = lp::checkKkt(model, r);
  } catch (const std::exception& e) {
    out.threw = true;
    out.status = Status::kNumericalFailure;
    out.message = std::string("exception: ") + e.what();
  }
  return out;
}

// LPCTL_RANDOM_LP_SEED overrides the base seed for exploratory runs; the default run is fixed.
std::uint64_t baseSeed() {
  static const std::uint64_t base = [] {
    const char* env = std::getenv("LPCTL_RANDOM_LP_SEED");
    return env ? std::strtoull(env, nullptr, 10) : kBaseSeed;
  }();
  return base;
}

std::uint64_t seedFor(int index) { return baseSeed() + static_cast<std::uint64_t>(index); }

RandomLp instance(int index) {
  const std::uint64_t seed = seedFor(index);
  RandomLp lp = lp::testlp::makeRandomLp(lp::testlp::specForIndex(index, seed), seed);
  lp.description = "index " + std::to_string(index) + ", " + lp.description;
  return lp;
}

// All instances solved once by all solvers, shared by the tests below.
const std::vector<InstanceOutcome>& outcomes() {
  static const std::vector<InstanceOutcome> all = [] {
    std::vector<InstanceOutcome> v;
    v.reserve(kInstances);
    for (int k = 0; k < kInstances; ++k) {
      const RandomLp lp = instance(k);
      InstanceOutcome o;
      o.index = k;
      o.seed = seedFor(k);
      o.description = lp.description;
      o.expected = lp.expectedStatus;
      o.expectedObjective = lp.expectedObjective;
      for (int s = 0; s < kNumSolvers; ++s) o.solver[s] = runSolver(kSolvers[s], lp.model);
      v.push_back(std::move(o));
    }
    return v;
  }();
  return all;
}

bool objectiveMatches(double got, double expected) {
  return std::fabs(got - expected) <= kObjectiveTolerance * std::max(1.0, std::fabs(expected));
}

// Checks one solver against the construction; returns a description of what is wrong ("" if ok).
std::string problems(const InstanceOutcome& o, int s) {
  const SolverOutcome& r = o.solver[s];
  std::ostringstream os;
  os.precision(12);
  if (r.status != o.expected) {
    os << "status " << lp::toString(r.status) << " (expected " << lp::toString(o.expected) << "; "
       << r.message << ")";
    return os.str();
  }
  if (r.status != Status::kOptimal) return "";
  if (!objectiveMatches(r.objective, o.expectedObjective))
    os << "objective " << r.objective << " (expected " << o.expectedObjective << ") ";
  if (r.kkt.maxViolation() > kKktTolerance || r.kkt.reducedCostMismatch > kKktTolerance ||
      r.kkt.objectiveMismatch > kKktTolerance)
    os << "KKT " << r.kkt.summary();
  return os.str();
}

void checkSolver(int s) {
  int failures = 0;
  std::map<std::string, int> byStatus;
  long iterations = 0;
  for (const InstanceOutcome& o : outcomes()) {
    ++byStatus[lp::toString(o.expected)];
    iterations += o.solver[s].iterations;
    const std::string p = problems(o, s);
    if (p.empty()) continue;
    ++failures;
    if (failures <= 25) ADD_FAILURE() << kSolvers[s] << " on " << o.description << " (seed " << o.seed << "): " << p;
  }
  std::cout << "[ RandomLp ] " << kSolvers[s] << ": " << failures << " of " << outcomes().size()
            << " instances wrong; total iterations " << iterations << "; instances by true status:";
  for (const auto& [name, count] : byStatus) std::cout << " " << name << "=" << count;
  std::cout << "\n";
  EXPECT_EQ(failures, 0) << kSolvers[s] << " failed on " << failures << " instances";
}

TEST(RandomLp, GeneratorIsDeterministicAndCoversTheMix) {
  const RandomLp a = instance(7), b = instance(7);
  EXPECT_EQ(a.model.A.value, b.model.A.value);
  EXPECT_EQ(a.model.rowLower, b.model.rowLower);
  EXPECT_EQ(a.model.cost, b.model.cost);
  int freeCols = 0, equalities = 0, ranges = 0, large = 0;
  std::map<Status, int> statuses;
  for (int k = 0; k < kInstances; ++k) {
    const RandomLp lp = instance(k);
    ASSERT_NO_THROW(lp.model.validate()) << lp.description;
    ++statuses[lp.expectedStatus];
    if (lp.model.numRows() >= 150) ++large;
    for (int j = 0; j < lp.model.numCols(); ++j)
      if (lp.model.colLower[j] == -lp::kInf && lp.model.colUpper[j] == lp::kInf) ++freeCols;
    for (int i = 0; i < lp.model.numRows(); ++i) {
      if (lp.model.rowLower[i] == lp.model.rowUpper[i]) ++equalities;
      else if (std::isfinite(lp.model.rowLower[i]) && std::isfinite(lp.model.rowUpper[i])) ++ranges;
    }
  }
  EXPECT_GE(statuses[Status::kOptimal], 600);
  EXPECT_GE(statuses[Status::kInfeasible], 100);
  EXPECT_GE(statuses[Status::kUnbounded], 100);
  EXPECT_GE(large, 10);
  EXPECT_GT(freeCols, 500);
  EXPECT_GT(equalities, 1000);
  EXPECT_GT(ranges, 1000);
}

TEST(RandomLp, GlpkMatchesConstruction) { checkSolver(1); }
TEST(RandomLp, ClpMatchesConstruction) { checkSolver(2); }
TEST(RandomLp, SimplexMatchesConstruction) { checkSolver(0); }

TEST(RandomLp, ThreeSolversAgreeOnStatusAndObjective) {
  int disagreements = 0;
  for (const InstanceOutcome& o : outcomes()) {
    const SolverOutcome& ref = o.solver[1];
    for (int s : {0, 2}) {
      const SolverOutcome& r = o.solver[s];
      const bool same = r.status == ref.status &&
                        (r.status != Status::kOptimal || objectiveMatches(r.objective, ref.objective));
      if (same) continue;
      ++disagreements;
      if (disagreements <= 25)
        ADD_FAILURE() << kSolvers[s] << " vs glpk on " << o.description << ": "
                      << lp::toString(r.status) << " " << r.objective << " vs "
                      << lp::toString(ref.status) << " " << ref.objective;
    }
  }
  EXPECT_EQ(disagreements, 0);
}

// Warm start: every 4th optimal instance, row bounds shifted (as the controller's RHS changes),
// each solver re-solves from its own optimal basis; the answers must agree with each other and with
// a cold GLPK solve, and pass the KKT check. The simplex also starts from GLPK's optimal basis of
// the unperturbed problem, which must be optimal for it immediately or after a few pivots.
TEST(RandomLp, WarmStartsAfterRowBoundChanges) {
  int checked = 0, failures = 0;
  long warmIterations[kNumSolvers] = {0, 0, 0};
  long coldIterations = 0, fromGlpkBasisIterations = 0;
  for (int k = 0; k < kInstances; ++k) {
    const InstanceOutcome& o = outcomes()[k];
    if (o.expected != Status::kOptimal || k % 4 != 0) continue;
    RandomLp lp = instance(k);
    lp::testlp::detail::Rng rng(o.seed + 99);
    std::vector<std::unique_ptr<lp::Solver>> solvers;
    bool ok = true;
    for (int s = 0; s < kNumSolvers; ++s) {
      solvers.push_back(lp::makeSolver(kSolvers[s]));
      solvers[s]->load(lp.model);
      if (solvers[s]->solve().status != Status::kOptimal) ok = false;
    }
    if (!ok) continue;  // already reported by the construction tests
    ++checked;
    // Shift a third of the rows by up to 10% of their scale.
    for (int i = 0; i < lp.model.numRows(); ++i) {
      if (!rng.chance(0.33)) continue;
      const double shift = rng.uniform(-0.1, 0.1) *
                           (1.0 + std::fabs(std::isfinite(lp.model.rowLower[i]) ? lp.model.rowLower[i]
                                                                                : lp.model.rowUpper[i]));
      if (std::isfinite(lp.model.rowLower[i])) lp.model.rowLower[i] += shift;
      if (std::isfinite(lp.model.rowUpper[i])) lp.model.rowUpper[i] += shift;
      for (auto& s : solvers) s->setRowBounds(i, lp.model.rowLower[i], lp.model.rowUpper[i]);
    }
    auto cold = lp::makeSolver("glpk");
    cold->load(lp.model);
    const lp::Result reference = cold->solve();
    coldIterations += reference.iterations;
    for (int s = 0; s < kNumSolvers; ++s) {
      const lp::Result w = solvers[s]->solve();
      warmIterations[s] += w.iterations;
      std::string what;
      if (w.status != reference.status) {
        what = std::string("status ") + lp::toString(w.status) + " vs cold glpk " +
               lp::toString(reference.status) + " (" + w.message + ")";
      } else if (w.status == Status::kOptimal) {
        if (!objectiveMatches(w.objective, reference.objective))
          what = "objective " + std::to_string(w.objective) + " vs cold glpk " +
                 std::to_string(reference.objective);
        const lp::KktReport kkt = lp::checkKkt(lp.model, w);
        if (kkt.maxViolation() > kKktTolerance) what += " KKT " + kkt.summary();
      }
      if (!what.empty() && ++failures <= 25)
        ADD_FAILURE() << "warm " << kSolvers[s] << " on " << o.description << ": " << what;
    }
    // Simplex started from GLPK's optimal basis of the unperturbed instance.
    RandomLp fresh = instance(k);
    auto simplex = lp::makeSolver("simplex");
    simplex->load(fresh.model);
    simplex->setBasis(o.solver[1].basis);
    const lp::Result r = simplex->solve();
    fromGlpkBasisIterations += r.iterations;
    if ((r.status != Status::kOptimal || !objectiveMatches(r.objective, o.expectedObjective)) &&
        ++failures <= 25)
      ADD_FAILURE() << "simplex from GLPK's basis on " << o.description << ": "
                    << lp::toString(r.status) << " " << r.objective << " (expected "
                    << o.expectedObjective << ")";
  }
  std::cout << "[ RandomLp ] warm start: " << checked << " instances; iterations simplex "
            << warmIterations[0] << ", glpk " << warmIterations[1] << ", clp " << warmIterations[2]
            << " (cold glpk " << coldIterations << "); simplex from GLPK's optimal basis: "
            << fromGlpkBasisIterations << " iterations in total\n";
  EXPECT_GE(checked, 100);
  EXPECT_EQ(failures, 0);
}


// Warm start after cost and matrix changes (the basis stays primal feasible after a cost change,
// neither after a matrix change): every 4th optimal instance (offset by 2 from the test above),
// costs of a third of the columns scaled by up to ±20% and, for odd indices, a quarter of the
// matrix entries by up to ±5%. Each solver re-solves from its own basis; answers must agree with
// a cold GLPK solve of the changed model and pass the KKT check.
TEST(RandomLp, WarmStartsAfterCostAndMatrixChanges) {
  int checked = 0, failures = 0;
  long warmIterations[kNumSolvers] = {0, 0, 0};
  long coldIterations = 0;
  for (int k = 2; k < kInstances; k += 4) {
    const InstanceOutcome& o = outcomes()[k];
    if (o.expected != Status::kOptimal) continue;
    RandomLp lp = instance(k);
    lp::testlp::detail::Rng rng(o.seed + 77);
    std::vector<std::unique_ptr<lp::Solver>> solvers;
    bool ok = true;
    for (int s = 0; s < kNumSolvers; ++s) {
      solvers.push_back(lp::makeSolver(kSolvers[s]));
      solvers[s]->load(lp.model);
      if (solvers[s]->solve().status != Status::kOptimal) ok = false;
    }
    if (!ok) continue;
    ++checked;
    for (int j = 0; j < lp.model.numCols(); ++j) {
      if (!rng.chance(0.33)) continue;
      lp.model.cost[j] = lp.model.cost[j] * (1 + rng.uniform(-0.2, 0.2)) + rng.uniform(-0.1, 0.1);
      for (auto& s : solvers) s->setCost(j, lp.model.cost[j]);
    }
    if (k % 8 == 6) {  // also matrix values, within the sparsity pattern
      for (int j = 0; j < lp.model.numCols(); ++j)
        for (int p = lp.model.A.colStart[j]; p < lp.model.A.colStart[j + 1]; ++p) {
          if (!rng.chance(0.25)) continue;
          lp.model.A.value[p] *= 1 + rng.uniform(-0.05, 0.05);
          for (auto& s : solvers) s->setCoefficient(lp.model.A.rowIndex[p], j, lp.model.A.value[p]);
        }
    }
    auto cold = lp::makeSolver("glpk");
    cold->load(lp.model);
    const lp::Result reference = cold->solve();
    coldIterations += reference.iterations;
    for (int s = 0; s < kNumSolvers; ++s) {
      const lp::Result w = solvers[s]->solve();
      warmIterations[s] += w.iterations;
      std::string what;
      if (w.status != reference.status) {
        what = std::string("status ") + lp::toString(w.status) + " vs cold glpk " +
               lp::toString(reference.status) + " (" + w.message + ")";
      } else if (w.status == Status::kOptimal) {
        if (!objectiveMatches(w.objective, reference.objective))
          what = "objective " + std::to_string(w.objective) + " vs cold glpk " +
                 std::to_string(reference.objective);
        const lp::KktReport kkt = lp::checkKkt(lp.model, w);
        if (kkt.maxViolation() > kKktTolerance) what += " KKT " + kkt.summary();
      }
      if (!what.empty() && ++failures <= 25)
        ADD_FAILURE() << "warm " << kSolvers[s] << " after cost" << (k % 8 == 6 ? "+matrix" : "")
                      << " changes on " << o.description << ": " << what;
    }
  }
  std::cout << "[ RandomLp ] warm start after cost/matrix changes: " << checked
            << " instances; iterations simplex " << warmIterations[0] << ", glpk "
            << warmIterations[1] << ", clp " << warmIterations[2] << " (cold glpk "
            << coldIterations << ")\n";
  EXPECT_GE(checked, 100);
  EXPECT_EQ(failures, 0);
}

}  // namespace
