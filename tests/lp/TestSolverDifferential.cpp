// Differential test of the solvers (issue 14): over 10,000 LPs per run the in-house simplex, GLPK
// and CLP must agree on the status and, when optimal, on the objective (relative 1e-7), each
// optimum with a KKT certificate (lp::checkKkt within kKktTolerance: primal feasibility by terms,
// dual feasibility, complementarity, objective = cᵀx + offset). The LPs:
//   - RandomLps: 8,000 random LPs of tests/lp/RandomLp.h (optimal, degenerate, badly scaled,
//     infeasible, unbounded; free, fixed, one-sided and boxed columns, ranges and equalities), a
//     third of them with huge bounds (finite ones 1e4 .. 1e6 away from the optimum, infinite ones
//     written as magnitudes from 1e20 on); their true status and optimum are known by construction
//     and must be met too;
//   - MutatedNetlibLps: 1,100 mutations of the Netlib fixtures in tests/data (tests/lp/LpMutations.h:
//     entries scaled or set to ±1e9, columns fixed or freed, rows made equalities or freed, huge and
//     1e20+ bounds, costs changed, rows and columns rescaled), most of afiro, adlittle and israel;
//   - TrackingLps: 1,500 tracking LPs (lp::TrackingLp, both formulations, random plants, bounds
//     within the bound policy including 1e6, infinite and 1e20+ ones, huge state bounds), every
//     third one mutated like the Netlib fixtures.
// Any disagreement (between solvers, or with the constructed answer) is resolved by GLPK's exact
// rational simplex (lp::GlpkSolver::solveExact): a solver whose status or objective differs from
// the exact answer, or whose optimum fails its KKT certificate, is wrong. The in-house simplex must
// never be wrong (the test fails, naming the family, seed and description: rerun one instance with
// LPCTL_DIFFERENTIAL_SEED and the index). A wrong GLPK or CLP answer is a known reference-solver
// defect: it is listed (solver, seed, what it said, the exact answer) in the test output and in
// LPCTL_BINARY_DIR/solver-differential-defects.txt, and does not fail the test.
// Size knob: LPCTL_DIFFERENTIAL_SCALE (default 1) multiplies every count, e.g. 0.1 for a quick
// local run; the default run is the one CI makes. Fixed seeds (LPCTL_DIFFERENTIAL_SEED overrides
// the base seed for exploration).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lp/model/KktCheck.h"
#include "lp/model/MpsReader.h"
#include "lp/reference/GlpkSolver.h"
#include "lp/solver/Solver.h"
#include "tests/lp/LpMutations.h"
#include "tests/lp/RandomLp.h"

namespace {

using lp::Status;

// Default sizes of the three families: at least 10,000 LPs per run (issue 14).
constexpr int kRandomLps = 8000;
struct Fixture {
  const char* file;
  int mutations;
};
// Most mutations on the small fixtures: the whole family takes a few seconds.
constexpr Fixture kNetlibFixtures[] = {{"smalllp.mps", 200}, {"afiro.mps", 450},
                                       {"adlittle.mps", 300}, {"israel.mps", 100},
                                       {"scrs8.mps", 15},     {"standata.mps", 15},
                                       {"stair.mps", 10},     {"etamacro.mps", 10}};
constexpr int kTrackingLps = 1500;
constexpr int netlibMutations() {
  int total = 0;
  for (const Fixture& f : kNetlibFixtures) total += f.mutations;
  return total;
}
static_assert(kRandomLps + netlibMutations() + kTrackingLps >= 10000,
              "the differential test must solve at least 10,000 LPs per default run");

constexpr double kObjectiveTolerance = 1e-7;  // relative: |a − b| ≤ 1e-7 · max(1, |b|)
constexpr double kKktTolerance = 1e-7;        // scaled figures of lp/model/KktCheck.h
constexpr std::uint64_t kBaseSeed = 20261215;
const char* const kSolvers[] = {"simplex", "glpk", "clp"};
constexpr int kNumSolvers = 3;

double sizeScale() {
  const char* env = std::getenv("LPCTL_DIFFERENTIAL_SCALE");
  return env ? std::atof(env) : 1.0;
}
int scaled(int count) { return std::max(1, static_cast<int>(std::lround(count * sizeScale()))); }
std::uint64_t baseSeed() {
  const char* env = std::getenv("LPCTL_DIFFERENTIAL_SEED");
  return env ? std::strtoull(env, nullptr, 10) : kBaseSeed;
}

// One solver's answer to one LP, solved cold.
struct Answer {
  Status status = Status::kNotSolved;
  double objective = 0.0;
  double kkt = 0.0;  // lp::KktReport::maxViolation() when optimal
  std::string message;
};

Answer solveWith(const std::string& name, const lp::Model& model) {
  Answer a;
  try {
    auto s = lp::makeSolver(name);
    s->load(model);
    const lp::Result r = s->solve();
    a.status = r.status;
    a.objective = r.objective;
    a.message = r.message;
    if (r.status == Status::kOptimal) {
      const lp::KktReport k = lp::checkKkt(model, r);
      a.kkt = std::max({k.maxViolationByTerms(), k.objectiveMismatch});
    }
  } catch (const std::exception& e) {
    a.status = Status::kNumericalFailure;
    a.message = std::string("exception: ") + e.what();
  }
  return a;
}

// The exact answer (lp::GlpkSolver::solveExact: glp_exact on an integral copy of the model).
Answer solveExactly(const lp::Model& model) {
  Answer a;
  lp::GlpkSolver glpk;
  lp::SolverOptions options;
  options.timeLimitSeconds = 60.0;
  glpk.setOptions(options);
  glpk.load(model);
  const lp::Result r = glpk.solveExact();
  a.status = r.status;
  a.objective = r.objective;
  a.message = r.message;
  return a;
}

bool objectivesAgree(double a, double b) {
  return std::fabs(a - b) <= kObjectiveTolerance * std::max(1.0, std::fabs(b));
}
bool decided(Status s) {
  return s == Status::kOptimal || s == Status::kInfeasible || s == Status::kUnbounded;
}
// Whether `a` is a right answer for an LP whose true status and objective are `status`, `objective`.
bool matches(const Answer& a, Status status, double objective) {
  if (a.status != status) return false;
  if (status != Status::kOptimal) return true;
  return objectivesAgree(a.objective, objective) && a.kkt <= kKktTolerance;
}

std::string describe(const Answer& a) {
  std::ostringstream os;
  os << lp::toString(a.status);
  if (a.status == Status::kOptimal) os << " " << std::setprecision(12) << a.objective << " (KKT " << a.kkt << ")";
  if (!a.message.empty()) os << " [" << a.message << "]";
  return os.str();
}

// What the runs found, for the summary and the defects file.
struct Tally {
  int lps = 0, agreed = 0, arbitrated = 0;
  double worstKkt[kNumSolvers] = {0.0, 0.0, 0.0};  // largest KKT figure of an accepted optimum
  std::vector<std::string> referenceDefects;  // "solver: family seed ...: said X, exact Y"
  std::vector<std::string> unresolved;        // exact GLPK could not decide
};

void writeDefects(const std::string& family, const Tally& t, double seconds) {
  std::ostringstream os;
  os << family << ": " << t.lps << " LPs in " << std::setprecision(3) << seconds << " s, "
     << t.agreed << " agreed at once, " << t.arbitrated << " resolved by exact GLPK, "
     << t.referenceDefects.size() << " reference-solver defects, " << t.unresolved.size()
     << " unresolved; largest KKT figure of an accepted optimum: simplex " << t.worstKkt[0]
     << ", glpk " << t.worstKkt[1] << ", clp " << t.worstKkt[2] << "\n";
  for (const auto& d : t.referenceDefects) os << "  known reference-solver defect: " << d << "\n";
  for (const auto& d : t.unresolved) os << "  unresolved: " << d << "\n";
  std::cout << os.str();
  std::ofstream(std::string(LPCTL_BINARY_DIR) + "/solver-differential-" + family + ".txt") << os.str();
}

// Solves one LP with every solver and checks it (see the file comment). `known` gives the true
// status and objective when the construction knows them.
void check(const std::string& family, const std::string& description, const lp::Model& model,
           const Answer* known, Tally* tally) {
  ++tally->lps;
  Answer a[kNumSolvers];
  for (int s = 0; s < kNumSolvers; ++s) a[s] = solveWith(kSolvers[s], model);
  bool agree = decided(a[0].status);
  for (int s = 0; s < kNumSolvers && agree; ++s) agree = matches(a[s], a[0].status, a[0].objective);
  if (agree && known) agree = matches(a[0], known->status, known->objective);
  if (agree) {
    ++tally->agreed;
    for (int s = 0; s < kNumSolvers; ++s) tally->worstKkt[s] = std::max(tally->worstKkt[s], a[s].kkt);
    return;
  }
  ++tally->arbitrated;
  const Answer exact = solveExactly(model);
  std::ostringstream all;
  for (int s = 0; s < kNumSolvers; ++s) all << "; " << kSolvers[s] << " " << describe(a[s]);
  all << "; exact GLPK " << describe(exact);
  if (known) all << "; constructed " << describe(*known);
  if (!decided(exact.status)) {
    tally->unresolved.push_back(family + " " + description + all.str());
    // Without an exact answer the in-house simplex must at least not stand alone against two
    // references that agree.
    const bool refsAgree = decided(a[1].status) && matches(a[2], a[1].status, a[1].objective);
    EXPECT_FALSE(refsAgree && !matches(a[0], a[1].status, a[1].objective))
        << family << " " << description << all.str();
    return;
  }
  if (known && !matches(*known, exact.status, exact.objective))
    ADD_FAILURE() << "the constructed answer differs from the exact one: " << family << " "
                  << description << all.str();
  if (!matches(a[0], exact.status, exact.objective))
    ADD_FAILURE() << "in-house simplex wrong: " << family << " " << description << all.str();
  for (int s = 0; s < kNumSolvers; ++s)
    if (matches(a[s], exact.status, exact.objective))
      tally->worstKkt[s] = std::max(tally->worstKkt[s], a[s].kkt);
  for (int s = 1; s < kNumSolvers; ++s)
    if (!matches(a[s], exact.status, exact.objective))
      tally->referenceDefects.push_back(std::string(kSolvers[s]) + ": " + family + " " +
                                        description + ": said " + describe(a[s]) + ", exact " +
                                        describe(exact));
}

class SolverDifferential : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto names = lp::availableSolvers();
    if (names.size() < 3) GTEST_SKIP() << "needs GLPK and CLP (LPCTL_WITH_REFERENCE_SOLVERS)";
    start_ = std::chrono::steady_clock::now();
  }
  void finish(const std::string& family, int minimum) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    writeDefects(family, tally_, s);
    RecordProperty("lps", tally_.lps);
    RecordProperty("reference_defects", static_cast<int>(tally_.referenceDefects.size()));
    EXPECT_GE(tally_.lps, minimum);
  }
  Tally tally_;
  std::chrono::steady_clock::time_point start_;
};

// The random mix: RandomLp.h's property-test mix, every third instance with huge bounds.
TEST_F(SolverDifferential, RandomLps) {
  const int count = scaled(kRandomLps);
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = baseSeed() + static_cast<std::uint64_t>(k);
    lp::testlp::RandomLpSpec spec = lp::testlp::specForIndex(k, seed);
    spec.exactData = true;  // the constructed answer is then the exact one
    if (k % 3 == 1) spec.hugeBoundShare = 0.5;
    const lp::testlp::RandomLp lp = lp::testlp::makeRandomLp(spec, seed);
    Answer known;
    known.status = lp.expectedStatus;
    known.objective = lp.expectedObjective;
    check("random", "index " + std::to_string(k) + ", " + lp.description +
                        (spec.hugeBoundShare > 0 ? " huge bounds" : ""),
          lp.model, &known, &tally_);
  }
  finish("random", count);
}

TEST_F(SolverDifferential, MutatedNetlibLps) {
  std::uint64_t seed = baseSeed() + 1000000;
  int total = 0;
  for (const Fixture& f : kNetlibFixtures) {
    const lp::Model base = lp::readMps(std::string(LPCTL_TEST_DATA_DIR) + "/" + f.file);
    const int count = scaled(f.mutations);
    total += count;
    for (int k = 0; k < count; ++k, ++seed) {
      std::string what;
      const lp::Model m = lp::testlp::mutateLp(base, seed, &what);
      check("netlib", what, m, nullptr, &tally_);
    }
  }
  finish("netlib", total);
}

TEST_F(SolverDifferential, TrackingLps) {
  const int count = scaled(kTrackingLps);
  for (int k = 0; k < count; ++k) {
    const std::uint64_t seed = baseSeed() + 2000000 + static_cast<std::uint64_t>(k);
    std::string what, edits;
    lp::Model m = lp::testlp::randomTrackingLp(seed, &what);
    if (k % 3 == 2) {  // every third one mutated like the Netlib fixtures
      m = lp::testlp::mutateLp(m, seed, &edits);
      what += ", " + edits;
    }
    check("tracking", what, m, nullptr, &tally_);
  }
  finish("tracking", count);
}

}  // namespace
