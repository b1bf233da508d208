// app::Command — one `lpctl NAME` command as the command line sees it: its help, its options
// (OptionSpecs, in titled sections) and what it runs. The simulation scenarios become commands
// through scenarioCommand() (their options come from the registry); lp, runtime-study, plot
// and the sweep commands are the others.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/Options.h"

namespace app {

struct ScenarioDescriptor;

struct Command {
  std::string name;
  std::string summary;      // one line: lpctl --help and the head of lpctl NAME --help
  std::string usage;        // after "Usage: lpctl NAME", e.g. " FILE.mps [options]"
  std::string description;  // more lines for lpctl NAME --help, may be empty
  std::vector<OptionSection> sections;
  // The options that take the positional arguments, in order, separated by spaces ("file",
  // "dir index"), or "". A last name ending in "..." ("files...") takes all the remaining ones
  // (its OptionSpec is repeatable: the words arrive joined by kValueSeparator).
  std::string positional;
  // Runs with the options the user gave (name -> text; defaults are the command's business).
  // Throws std::invalid_argument for bad input, which runCli reports as exit code 2.
  std::function<int(const OptionMap& given, std::ostream& out, std::ostream& err)> run;
};

// Every `lpctl NAME` command, in `lpctl --help` order: the registry's scenarios, then lp,
// runtime-study and plot (app/cli/Cli.cpp). Tests walk it (the table of bad input).
const std::vector<Command>& commands();

// `lpctl SCENARIO`: runScenario() with files, and the summary line (app/cli/ScenarioCommand.cpp).
Command scenarioCommand(const ScenarioDescriptor& scenario);

// What runCli does before it runs command `name`: `args` (argv after the command name) and the
// --config file they name (the command line wins) -> the options given, as text; or, for --help,
// the command's help written to `out` and nullopt. Throws std::invalid_argument or
// boost::program_options::error (a std::logic_error) for bad input, an unknown command included.
std::optional<OptionMap> commandLineOptions(const std::string& name, const std::vector<std::string>& args,
                                            std::ostream& out);

// The other commands' options and runs (Command::run's contract); Cli.cpp lists them.
std::vector<OptionSpec> lpOptions();  // app/cli/LpCommand.cpp
int runLp(const OptionMap& given, std::ostream& out, std::ostream& err);
std::vector<OptionSpec> plotOptions();  // app/cli/PlotCommand.cpp
int runPlot(const OptionMap& given, std::ostream& out, std::ostream& err);
std::vector<OptionSpec> runtimeStudyOptions();  // app/studies/RuntimeStudyCommand.cpp
int runRuntimeStudyCommand(const OptionMap& given, std::ostream& out, std::ostream& err);
// lpctl sweep, sweep-task, sweep-merge (app/studies/SweepCommand.cpp).
std::vector<OptionSection> sweepOptionSections();
int runSweepCommand(const OptionMap& given, std::ostream& out, std::ostream& err);
// What lpctl sweep checks before it creates anything (its options, the grid, --emit's), with only
// the first `maxPointsPrepared` points built (the run builds all). Throws as run does for bad
// input; creates and writes nothing. For the option fuzzer, where a 1e5-point grid would be slow.
void checkSweepCommand(const OptionMap& given, std::size_t maxPointsPrepared);
std::vector<OptionSpec> sweepTaskOptions();
int runSweepTask(const OptionMap& given, std::ostream& out, std::ostream& err);
std::vector<OptionSpec> sweepMergeOptions();
int runSweepMerge(const OptionMap& given, std::ostream& out, std::ostream& err);
std::vector<OptionSpec> compareOptions();  // app/studies/CompareCommand.cpp
int runCompareCommand(const OptionMap& given, std::ostream& out, std::ostream& err);
std::vector<OptionSpec> reportOptions();  // app/studies/Report.cpp
int runReportCommand(const OptionMap& given, std::ostream& out, std::ostream& err);

}  // namespace app
