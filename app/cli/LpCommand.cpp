// `lpctl lp FILE.mps [--solver NAME]`: solves one LP read from an MPS file and prints size,
// status, objective (original sign for OBJSENSE MAX), iterations and time.
#include <chrono>
#include <iomanip>
#include <memory>
#include <ostream>
#include <stdexcept>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "lp/model/MpsReader.h"
#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"

namespace app {

namespace {

// The in-house simplex's phases and rebuilds of the solve, non-zero entries only:
//   phases:     dual_phase1 1, dual 2, remove_shifts 1
//   rebuilds:   invalid_factor 1 (1 LU), update_limit 26 (26 LU), possibly_optimal 3 (0 LU); 27 LU in all
void printSimplexStats(const lp::SimplexStats& st, std::ostream& out) {
  out << "phases:     ";
  const char* sep = "";
  for (int p = 0; p < lp::kNumSimplexPhases; ++p) {
    if (st.phaseRuns[p] == 0) continue;
    out << sep << lp::toString(static_cast<lp::SimplexPhase>(p)) << " " << st.phaseRuns[p];
    sep = ", ";
  }
  out << "\nrebuilds:   ";
  sep = "";
  for (int r = 0; r < lp::kNumRebuildReasons; ++r) {
    if (st.rebuilds[r] == 0) continue;
    out << sep << lp::toString(static_cast<lp::RebuildReason>(r)) << " " << st.rebuilds[r] << " ("
        << st.refactorizationsBy[r] << " LU)";
    sep = ", ";
  }
  out << (*sep ? "; " : "none; ") << st.refactorizations << " LU in all\n";
}

}  // namespace

std::vector<OptionSpec> lpOptions() {
  OptionSpec file{"file", OptionKind::kText, "", "",
                  "the MPS file (fixed or free format); also the first positional argument"};
  file.valueName = "FILE.mps";
  OptionSpec solver{"solver", OptionKind::kText, "simplex", "", "LP solver: simplex (in-house), glpk or clp"};
  return {file, solver};
}

int runLp(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const OptionValues v = parseOptions(lpOptions(), given, "lp");
  if (!v.has("file")) throw std::invalid_argument("missing FILE.mps (usage: lpctl lp FILE.mps [--solver NAME])");
  const std::string& path = v.text("file");
  const std::string& solverName = v.text("solver");
  requireKnownSolver(solverName, "--solver");
  lp::MpsInfo info;
  lp::Model model = lp::readMps(path, lp::MpsFormat::kAuto, &info);  // throws invalid_argument
  std::unique_ptr<lp::Solver> solver = lp::makeSolver(solverName);
  solver->load(model);
  const auto start = std::chrono::steady_clock::now();
  const lp::Result r = solver->solve();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double objective = info.maximise ? -r.objective : r.objective;
  out << "file:       " << path << "\n"
      << "problem:    " << (model.name.empty() ? "(unnamed)" : model.name) << ", " << model.numRows()
      << " rows, " << model.numCols() << " columns, " << model.A.numNonzeros() << " nonzeros\n"
      << "solver:     " << solver->name() << "\n"
      << "status:     " << lp::toString(r.status) << "\n";
  if (r.status == lp::Status::kOptimal)
    out << "objective:  " << std::setprecision(17) << objective << std::setprecision(6)
        << (info.maximise ? " (maximised)" : "") << "\n";
  out << "iterations: " << r.iterations << "\n"
      << "time:       " << std::setprecision(6) << wall * 1e6 << " us (solve " << r.solveSeconds * 1e6
      << " us)\n";
  if (!r.message.empty()) out << "message:    " << r.message << "\n";
  if (const auto* simplex = dynamic_cast<const lp::Simplex*>(solver.get()))
    printSimplexStats(simplex->stats(), out);
  if (r.status != lp::Status::kOptimal) {
    err << "lpctl lp: " << path << ": status " << lp::toString(r.status) << "\n";
    return kExitNotOptimal;
  }
  return kExitOk;
}

}  // namespace app
