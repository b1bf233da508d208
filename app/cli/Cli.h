// app::runCli — the `lpctl` command line (main() only forwards to it, so tests run it in-process).
//
//   lpctl <command> [options]         the simulation scenarios of app/scenarios/Registry.h, then
//                                     lp, runtime-study, plot (app/cli/Command.h)
//   lpctl --help                      lists the commands
//   lpctl <command> --help            that command's options with defaults and units
//   --config FILE                     INI file of `option = value` lines; the command line wins
//
// The command line only turns argv (and the config file) into `option -> text`; the command
// checks the values (app/cli/Options.h) and runs. Exit codes: app/cli/ExitCodes.h (and README).
#pragma once

#include <iosfwd>

#include "app/cli/ExitCodes.h"
#include "app/cli/Options.h"

namespace app {

// argv[0] is the program name. Normal output goes to `out`, diagnostics to `err`.
int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace app
