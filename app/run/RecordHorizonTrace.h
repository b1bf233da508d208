// app::recordHorizonTrace — the per-sample horizon LPs of one scenario run (app/control/HorizonTrace.h),
// recorded from the closed loop under the receding-horizon controller with the in-house simplex
// (or the --solver given), so that other solvers can solve the same sequence of LPs: the runtime
// study's replays (app/studies/RuntimeStudy.h) and the Python benchmark against SciPy's HiGHS
// (python/bench/). Recording allocates per sample; it is for studies, not for timed runs.
#pragma once

#include <string>

#include "app/cli/Options.h"
#include "app/control/HorizonTrace.h"

namespace app {

// Prepares scenario `name` with `options` (as runScenario takes them; the options must make the
// controller a horizon controller, e.g. {"horizon", "50"}), runs its closed loop once with every
// sample's LP data recorded, and returns the trace. Throws std::invalid_argument as
// prepareScenario does (naming the option or the scenario) and when the options build no horizon
// controller (naming --horizon); std::runtime_error when the run fails. run (may be null): the
// run's result (its record of x, x_d, u per sample), e.g. for a benchmark's tracking check.
struct RunResult;
HorizonTrace recordHorizonTrace(const std::string& name, const OptionMap& options, RunResult* run = nullptr);

}  // namespace app
