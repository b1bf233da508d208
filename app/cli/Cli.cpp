#include "app/cli/Cli.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <boost/program_options.hpp>

#include "app/cli/Command.h"
#include "app/cli/OptionErrorText.h"
#include "app/scenarios/Registry.h"
#include "lp/reference/ReferenceSolvers.h"

namespace po = boost::program_options;

namespace app {

// The commands in `lpctl --help` order: the registry's scenarios, then the others.
const std::vector<Command>& commands() {
  static const std::vector<Command> all = [] {
    std::vector<Command> c;
    for (const ScenarioDescriptor& s : scenarios()) c.push_back(scenarioCommand(s));
    c.push_back({"lp", "solve one LP from an MPS file: status, objective, iterations, time",
                 " FILE.mps [options]", "", {{"lp options", lpOptions()}}, "file", runLp});
    c.push_back({"runtime-study",
                 "time the per-sample LP of the chain (or --scenario) per order, horizon, solver",
                 " [options]", "", {{"runtime-study options", runtimeStudyOptions()}}, "",
                 runRuntimeStudyCommand});
    c.push_back({"sweep", "run a scenario over a grid of option values (threads or a Slurm job array)",
                 " SCENARIO --vary NAME=LO:HI:STEP|NAME=V1,V2,... [--vary ...] [options]",
                 "One row per grid point in DIR/sweep.csv (README \"Parameter sweeps\"). Scenario "
                 "options are fixed for every point;\nlpctl SCENARIO --help lists them with their defaults.",
                 sweepOptionSections(), "scenario", runSweepCommand});
    c.push_back({"sweep-task", "run one task of an emitted sweep (a Slurm array task): its points' rows",
                 " DIR INDEX", "", {{"sweep-task options", sweepTaskOptions()}}, "dir index",
                 runSweepTask});
    c.push_back({"sweep-merge", "check that every point of a sweep folder is there and write DIR/sweep.csv",
                 " DIR [--plot]", "", {{"sweep-merge options", sweepMergeOptions()}}, "dir",
                 runSweepMerge});
    c.push_back({"plot", "write an SVG plot of a run's CSV (tracking, error, input; arm path)",
                 " FILE.csv [options]", "", {{"plot options", plotOptions()}}, "file", runPlot});
    c.push_back({"compare", "overlay several runs in one figure and a table of their errors, effort, LP times",
                 " [RUN.csv ...] [--run 'SCENARIO OPTIONS' ...] [--out DIR]",
                 "Writes DIR/compare.csv, compare.md, compare.svg and compare.png (README \"Comparing runs\").",
                 {{"compare options", compareOptions()}}, "files...", runCompareCommand});
    c.push_back({"report", "run the report's experiments and write one static HTML page with figures and tables",
                 " [--out DIR] [--quick]", "Writes DIR/index.html and each experiment's files in DIR/<experiment>/ (README \"The report page\").",
                 {{"report options", reportOptions()}}, "", runReportCommand});
    return c;
  }();
  return all;
}

namespace {


std::string overview() {
  std::ostringstream os;
  os << "lpctl - LP tracking control of Simbody plants under hard input and state limits\n\n"
     << "Usage: lpctl <scenario> [options]      (lpctl <scenario> --help lists its options)\n\n"
     << "Scenarios:\n";
  std::size_t width = 14;  // the longest command name (cartpole-balance) sets the column
  for (const Command& c : commands()) width = std::max(width, c.name.size());
  for (const Command& c : commands())
    os << "  " << std::left << std::setw(static_cast<int>(width)) << c.name << " " << c.summary << "\n";
  os << "\n"
     << "Every simulation run writes DIR/NAME.csv and DIR/NAME.json (--out DIR, default output;\n"
     << "--name NAME, default the scenario's name). Options may also come from an INI file\n"
     << "(--config FILE, lines 'option = value'); the command line wins.\n\n"
     << "Exit codes: 0 ok; 1 lp: LP not optimal; 2 bad input (no files written);\n"
     << "            3 some per-sample LPs failed (files written); 4 the run failed (files up to the\n"
     << "            failed sample, if any); 130/143 stopped by SIGINT/SIGTERM (files up to that sample).\n";
  return os.str();
}

// What bare `lpctl` prints: one line, as every bad input (README "Exit codes"): the usage and
// where to look; the scenarios and the full overview are `lpctl --help`.
std::string shortUsage() {
  return "lpctl: missing scenario (usage: lpctl <scenario> [options]; lpctl --help lists the scenarios, "
         "lpctl <scenario> --help its options)\n";
}

constexpr unsigned kLineLength = 110;

void addOption(po::options_description* d, const OptionSpec& s) {
  const std::string help = helpText(s);
  if (s.kind == OptionKind::kFlag) {
    d->add_options()(s.name.c_str(), po::bool_switch(), help.c_str());
    return;
  }
  if (s.repeatable || s.multitoken) {
    auto* words = po::value<std::vector<std::string>>()->value_name(s.valueName);
    if (s.repeatable) words->composing();
    if (s.multitoken) words->multitoken();
    d->add_options()(s.name.c_str(), words, help.c_str());
    return;
  }
  auto* value = po::value<std::string>()->value_name(s.valueName);
  if (!s.defaultText.empty()) value->default_value(s.defaultText);
  d->add_options()(s.name.c_str(), value, help.c_str());
}

// A command's options as boost::program_options tables.
struct OptionTables {
  po::options_description visible{"Options", kLineLength, kLineLength / 2};  // for --help
  po::options_description config{"Config"};  // the command's own options: the INI file's keys
  po::options_description all{"All"};        // visible + the catch-all for stray arguments
  po::positional_options_description positional;

  explicit OptionTables(const Command& c) {
    po::options_description general("General", kLineLength, kLineLength / 2);
    general.add_options()("help,h", po::bool_switch(), "show this command's options and exit")(
        "config", po::value<std::string>()->value_name("FILE"),
        "read options from an INI file (lines 'option = value'); the command line wins");
    visible.add(general);
    for (const OptionSection& section : c.sections) {
      po::options_description d(section.title, kLineLength, kLineLength / 2);
      for (const OptionSpec& s : section.options) addOption(&d, s);
      visible.add(d);
      config.add(d);
    }
    std::istringstream names(c.positional);
    bool variadic = false;  // a last name "files..." takes every remaining positional argument
    for (std::string name; names >> name;) {
      variadic = name.size() > 3 && name.compare(name.size() - 3, 3, "...") == 0;
      if (variadic) name.resize(name.size() - 3);
      positional.add(name.c_str(), variadic ? -1 : 1);
    }
    // Positional arguments beyond the ones a command takes land here and are reported by name.
    po::options_description hidden("Hidden");
    hidden.add_options()("unexpected", po::value<std::vector<std::string>>());
    if (!variadic) positional.add("unexpected", -1);
    all.add(visible).add(hidden);
  }
};

void printHelp(const Command& c, const OptionTables& t, std::ostream& out) {
  out << "Usage: lpctl " << c.name << c.usage << "\n" << c.summary << "\n";
  if (!c.description.empty()) out << c.description << "\n";
  out << "\n"
      << t.visible << "\n"
      << "Lists are comma-separated, e.g. 10,10,1,1; write one that starts with '-' as "
         "--xmin=-6,-50 or --xmin -6,-50.\n";
}

// What the user gave (command line, then config file), as text.
OptionMap givenOptions(const Command& c, const po::variables_map& vm) {
  OptionMap given;
  for (const OptionSection& section : c.sections)
    for (const OptionSpec& s : section.options) {
      if (!vm.count(s.name) || vm[s.name].defaulted()) continue;
      if (s.repeatable || s.multitoken) {
        std::string joined;
        for (const std::string& w : vm[s.name].as<std::vector<std::string>>())
          joined += (joined.empty() ? "" : std::string(1, kValueSeparator)) + w;
        given[s.name] = joined;
        continue;
      }
      given[s.name] = s.kind == OptionKind::kFlag ? (vm[s.name].as<bool>() ? "true" : "false")
                                                  : vm[s.name].as<std::string>();
    }
  return given;
}

void readConfigFile(const std::string& path, const OptionTables& t, po::variables_map* vm) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st))
    throw std::invalid_argument("--config '" + path + "': is a folder, expected an INI file");
  // A device never ends (/dev/zero: boost read it for ever, the memory growing); a pipe does.
  if (std::filesystem::is_character_file(st) || std::filesystem::is_block_file(st) || std::filesystem::is_socket(st))
    throw std::invalid_argument("--config '" + path + "': is a device, expected an INI file");
  std::ifstream f(path);
  if (!f)
    throw std::invalid_argument("--config '" + path + "': cannot read the file (" +
                                std::strerror(errno) + ")");
  try {
    po::store(po::parse_config_file(f, t.config, false), *vm);
    if (f.bad())
      throw std::invalid_argument("--config '" + path + "': cannot read the file (" + std::strerror(errno) + ")");
  } catch (const po::error_with_option_name& e) {
    // Name the option as on the command line (boost names a config key without the dashes).
    std::string option = e.get_option_name();
    if (!option.empty() && option[0] != '-') option = "--" + option;
    throw std::invalid_argument("--config '" + path + "': " + (option.empty() ? "" : option + ": ") + optionErrorText(e));
  } catch (const po::error& e) {
    throw std::invalid_argument("--config '" + path + "': " + optionErrorText(e));
  }
}

}  // namespace

std::optional<OptionMap> commandLineOptions(const std::string& name, const std::vector<std::string>& args,
                                            std::ostream& out) {
  const Command* command = findByName(commands(), name);
  if (command == nullptr) throw std::invalid_argument("unknown command '" + name + "'");
  const OptionTables tables(*command);
  po::variables_map vm;
  const auto style = po::command_line_style::unix_style & ~po::command_line_style::allow_guessing;
  po::store(po::command_line_parser(args).options(tables.all).positional(tables.positional)
                .style(style).run(),
            vm);
  if (vm.count("unexpected"))
    throw std::invalid_argument("unexpected argument '" +
                                vm["unexpected"].as<std::vector<std::string>>().front() +
                                "' (see lpctl " + name + " --help)");
  if (vm["help"].as<bool>()) {
    printHelp(*command, tables, out);
    return std::nullopt;
  }
  if (vm.count("config")) readConfigFile(vm["config"].as<std::string>(), tables, &vm);
  po::notify(vm);
  return givenOptions(*command, vm);
}

int runCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  lp::registerReferenceSolvers();  // --solver glpk|clp (lp/reference/ReferenceSolvers.h)
  if (argc < 2) {
    err << shortUsage();
    return kExitBadInput;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    out << overview();
    return kExitOk;
  }
  if (name == "--version") {
    out << "lpctl 0.1.0\n";
    return kExitOk;
  }
  const Command* command = findByName(commands(), name);
  if (command == nullptr) {
    err << "lpctl: unknown scenario '" << name << "' (expected one of " << joinNames(commands())
        << "; lpctl --help lists them)\n";
    return kExitBadInput;
  }

  try {
    const std::optional<OptionMap> given = commandLineOptions(name, {argv + 2, argv + argc}, out);
    if (!given) return kExitOk;  // --help
    return command->run(*given, out, err);
  } catch (const po::error& e) {
    err << "lpctl " << name << ": " << oneLine(optionErrorText(e)) << " (see lpctl " << name << " --help)\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    err << "lpctl " << name << ": " << oneLine(e.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "lpctl " << name << ": failed: " << oneLine(e.what()) << "\n";
    return kExitRunFailure;
  }
}

}  // namespace app
