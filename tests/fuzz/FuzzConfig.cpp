// libFuzzer target: lpctl's option parsing: the command line (boost::program_options), the INI
// config file (--config) and the checks of the values (app::parseOptions, then for a scenario
// everything prepareScenario() does before a run: the groups' settings, the controller's
// configuration, the plant and the controller built; for sweep its grid and first points the same
// way; nothing is run or written).
// Input: the first line names the command (other inputs are skipped); then argument lines up to
// the first empty line; the rest is the config file, passed as --config FILE after the arguments.
// Contract under test: bad input is std::invalid_argument or boost::program_options::error (what
// runCli reports as exit code 2); anything else (another exception, a crash, a sanitizer report, a
// leak, a hang) is a finding. A plant's own limits (dynamics' std::invalid_argument) count as bad
// input too.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options/errors.hpp>

#include "app/cli/Command.h"
#include "app/cli/OptionErrorText.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/Registry.h"
#include "lp/reference/ReferenceSolvers.h"

namespace {

// The commands whose options are parsed: the scenarios and sweep up to everything checked before
// a run (sweep: its first kSweepPointsPrepared points built); the others only up to parseOptions
// (their runs read or write files).
constexpr std::size_t kSweepPointsPrepared = 4;

std::vector<std::string> commandNames() {
  std::vector<std::string> names;
  for (const app::ScenarioDescriptor& s : app::scenarios()) names.push_back(s.name);
  for (const char* other : {"lp", "plot", "runtime-study", "sweep", "sweep-task", "sweep-merge", "compare", "report"})
    names.push_back(other);
  return names;
}

std::vector<app::OptionSpec> otherCommandOptions(const std::string& name) {
  if (name == "lp") return app::lpOptions();
  if (name == "plot") return app::plotOptions();
  if (name == "sweep-task") return app::sweepTaskOptions();
  if (name == "sweep-merge") return app::sweepMergeOptions();
  if (name == "compare") return app::compareOptions();
  if (name == "report") return app::reportOptions();
  return app::runtimeStudyOptions();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> names = [] {
    lp::registerReferenceSolvers();
    return commandNames();
  }();
  static const std::string config = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("lpctl-fuzz-config-" + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return (d / "lpctl.ini").string();
  }();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t endOfName = input.find('\n');
  if (endOfName == std::string::npos) return 0;
  const std::string name = input.substr(0, endOfName);
  if (std::find(names.begin(), names.end(), name) == names.end()) return 0;  // not a command: no work
  const std::string text = input.substr(endOfName + 1);
  const std::size_t blank = text.find("\n\n");
  std::vector<std::string> args;
  {
    std::istringstream lines(text.substr(0, blank));
    for (std::string line; std::getline(lines, line);) args.push_back(line);
  }
  {
    std::ofstream f(config, std::ios::binary | std::ios::trunc);
    if (blank != std::string::npos) f << text.substr(blank + 2);
  }
  args.push_back("--config");
  args.push_back(config);
  try {
    std::ostringstream help;
    const std::optional<app::OptionMap> given = app::commandLineOptions(name, args, help);
    if (!given) return 0;
    if (app::findScenario(name) != nullptr)
      app::prepareScenario(name, *given);
    else if (name == "sweep")
      app::checkSweepCommand(*given, kSweepPointsPrepared);
    else
      app::parseOptions(otherCommandOptions(name), *given, name);
  } catch (const std::invalid_argument& e) {
    (void)std::string(e.what());
  } catch (const boost::program_options::error& e) {
    (void)app::optionErrorText(e);  // the text lpctl prints: it must end (boost's what() need not)
  }
  return 0;
}
