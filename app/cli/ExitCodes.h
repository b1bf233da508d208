// lpctl's exit codes (README "Exit codes"), shared by the command line and runScenario().
#pragma once

namespace app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitNotOptimal = 1;  // `lpctl lp`: the LP ended with a status other than optimal
inline constexpr int kExitBadInput = 2;    // one message naming the input; no output files
inline constexpr int kExitLpFailure = 3;   // some per-sample LPs failed (files written)
inline constexpr int kExitRunFailure = 4;  // a run failed (files up to the failed step, or none)
// A run stopped by a signal exits with 128 + the signal: 130 SIGINT, 143 SIGTERM (files written).
inline constexpr int kExitSignalBase = 128;

}  // namespace app
