// app::runRuntimeStudy — the report's runtime figure, extended: for each chain order and solver,
// run the chain closed loop (LP controller, 1 ms samples) and time every per-sample LP solve, warm
// (basis kept across samples) and cold (fresh problem every sample, as the report did).
// Writes OUT_DIR/runtime_study.csv with columns
//   order, N, M, solver, warm, median_us, p99_us, max_us, mean_iterations
// (temporary name + rename, so a failed study leaves no partial file).
#pragma once

#include <string>
#include <vector>

namespace app {

struct RuntimeStudyOptions {
  std::vector<int> orders;           // chain orders, each in 1..1000
  int samples = 200;                 // closed-loop samples per (order, solver, warm)
  std::vector<std::string> solvers;  // lp::makeSolver names
  std::string formulation = "compact";  // "standard" | "compact"
  double umax = 10.0;
  double dt = 1e-3;
  std::string outDir = "output";
};

// Returns 0 on success. Throws std::invalid_argument on bad options (naming the option).
int runRuntimeStudy(const RuntimeStudyOptions& options);

}  // namespace app
