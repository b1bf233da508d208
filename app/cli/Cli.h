// app::runCli — the `lpctl` command line (main() only forwards to it, so tests run it in-process).
//
//   lpctl <scenario> [options]        scenarios: mass, mass-lqr, chain, arm-circle, lp,
//                                     runtime-study, plot
//   lpctl --help                      lists the scenarios
//   lpctl <scenario> --help           that scenario's options with defaults and units
//   --config FILE                     INI file of `option = value` lines; the command line wins
//
// Exit codes (also in the README):
//   0 success; 1 `lpctl lp`: the LP ended with a status other than optimal;
//   2 bad input (unknown scenario or option, malformed or out-of-range value, unreadable config,
//     unwritable output folder): one message on `err`, no output files;
//   3 a run finished but some per-sample LPs failed (files written, statuses recorded);
//   4 any other failure during a run (e.g. the integrator failed, a file could not be written):
//     no output files.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitNotOptimal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitLpFailure = 3;
inline constexpr int kExitRunFailure = 4;

// argv[0] is the program name. Normal output goes to `out`, diagnostics to `err`.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

// Parsing helpers (exposed for tests). Each throws std::invalid_argument naming `option` and what
// was expected.
double parseNumber(const std::string& text, const std::string& option);  // finite or ±inf, no NaN
long parseInteger(const std::string& text, const std::string& option);
// Comma-separated numbers ("1,2.5,-3"; blanks around entries allowed, no empty entries).
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace app
