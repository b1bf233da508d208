// A scenario's closed loop run with its heap allocations counted (app_tests' counting hook), for
// the allocation tests of the scenarios and the robots (TestScenarioAllocations.cpp,
// TestRobotAllocations.cpp): the loop's per-sample count is the difference of two run lengths.
#pragma once

#include <sstream>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "app/output/CsvColumns.h"
#include "app/run/RunScenario.h"
#include "tests/app/AppAllocations.h"

namespace lpctl_test {

struct LoopRun {
  long allocations = 0;          // during PreparedScenario::run() (its preparation excluded)
  Eigen::MatrixXd x, u;          // the record: states and inputs, one column per sample
  Eigen::VectorXd softFallback;  // lp_soft_fallback per sample (empty without --on-infeasible soft)
};

// `samples` samples of `scenario` with `options` (duration set from samples at dt = 1 ms); the
// run must complete.
inline LoopRun runLoop(const std::string& scenario, app::OptionMap options, int samples) {
  options["duration"] = std::to_string(samples - 1) + "e-3";
  const auto p = app::prepareScenario(scenario, options);
  std::ostringstream log;
  const long before = appAllocations();
  app::RunResult r = p->run(log);
  LoopRun out;
  out.allocations = appAllocations() - before;
  EXPECT_EQ(r.end, app::RunEnd::kCompleted) << log.str();
  out.x = r.record->state();
  out.u = r.record->input();
  const int soft = r.record->extraIndex(app::csv::kLpSoftFallback);
  if (soft >= 0) out.softFallback = r.record->extras().row(soft).transpose();
  return out;
}

}  // namespace lpctl_test
