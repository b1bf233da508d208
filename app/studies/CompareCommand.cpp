// `lpctl compare [RUN.csv ...] [--run 'SCENARIO OPTIONS' ...] [--out DIR]`: the runs side by side
// (app/studies/Compare.h). Every input is checked before anything is written or run: each CSV
// is read, each --run is parsed like `lpctl SCENARIO OPTIONS` and its scenario built; bad input is
// exit 2 naming the file or the --run text, with no file written. The --run runs are then run one
// after the other, their files in DIR (NAME = their --name, else runI-SCENARIO), then the
// comparison of all of them (files first, then the runs) goes to DIR/compare.{csv,md,svg,png}.
// A --run run that ends non-zero is compared too (its exit code and samples are in the table) and
// makes compare's own exit code 4 (one failed) or 3 (LP failures only), with one line on stderr.
// Every input has its own file: a --run whose DIR/NAME.csv is another --run's, a RUN.csv being
// compared, or DIR/compare.csv (the table), and a --run with its own --out, are bad input.
#include <filesystem>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <boost/program_options/errors.hpp>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/cli/OptionErrorText.h"
#include "app/output/OutputFiles.h"
#include "app/output/Plot.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/Registry.h"
#include "app/studies/Compare.h"

namespace app {

namespace {

struct RunSpec {
  std::string text, scenario;
  OptionMap options;
};

// `text` = "SCENARIO --opt value ..." (words separated by blanks) -> the scenario and its options.
RunSpec parseRunText(const std::string& text, std::size_t index, const std::string& dir) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  const std::string where = "--run '" + text + "'";
  if (words.empty()) throw std::invalid_argument(where + ": empty (expected 'SCENARIO OPTIONS', e.g. 'mass --umax 4.5')");
  if (findScenario(words.front()) == nullptr)
    throw std::invalid_argument(where + ": unknown scenario '" + words.front() + "' (expected one of " +
                                scenarioNames() + ")");
  RunSpec r{text, words.front(), {}};
  std::ostringstream help;
  try {
    const std::optional<OptionMap> given =
        commandLineOptions(r.scenario, {words.begin() + 1, words.end()}, help);
    if (!given) throw std::invalid_argument("--help is not a run");
    r.options = *given;
  } catch (const boost::program_options::error& e) {
    throw std::invalid_argument(where + ": " + optionErrorText(e));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  if (r.options.count("plot")) r.options.erase("plot");  // the command's switch, not the scenario's
  // Every --run writes into compare's DIR; an --out of its own would be silently overridden.
  if (r.options.count("out"))
    throw std::invalid_argument(where + ": --out is compare's own (every --run writes into compare's --out DIR " + dir +
                                "); drop it from the run");
  r.options["out"] = dir;
  if (!r.options.count("name")) r.options["name"] = "run" + std::to_string(index + 1) + "-" + r.scenario;
  try {
    prepareScenario(r.scenario, r.options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return r;
}

// Refuses two inputs that would share a file. Before: a --run with the --name of another --run
// (or of a RUN.csv in DIR) wrote over that file before anything was read, so the table showed the
// last run's figures in both rows (and the user's RUN.csv was gone); --name compare had its CSV
// replaced by the table, and so had a RUN.csv that was DIR/compare.csv.
void checkDistinctFiles(const std::vector<std::string>& files, const std::vector<RunSpec>& runs,
                        const std::string& dir) {
  for (const std::string& f : files)
    for (const char* own : {"compare.csv", "compare.md", "compare.svg", "compare.png"})
      if (isSameFile((std::filesystem::path(dir) / own).string(), f))
        throw std::invalid_argument("'" + f + "': is compare's own " + own + " in --out " + dir +
                                    ", which the comparison replaces; expected another --out or a copy of the file");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string& name = runs[i].options.at("name");
    const std::string where = "--run '" + runs[i].text + "'";
    if (name == "compare")
      throw std::invalid_argument(where + ": --name compare is taken by compare's own files (DIR/compare.csv, "
                                  "compare.md, compare.svg, compare.png); expected another name");
    const std::filesystem::path csv = std::filesystem::path(dir) / (name + ".csv");
    for (const std::string& f : files)
      if (isSameFile(csv.string(), f))
        throw std::invalid_argument(where + ": would write " + csv.string() + ", the RUN.csv '" + f +
                                    "' being compared; expected another --name");
    for (std::size_t j = 0; j < i; ++j)
      if (runs[j].options.at("name") == name)
        throw std::invalid_argument(where + ": --name " + name + " is also the name of --run '" + runs[j].text +
                                    "' (both would write " + csv.string() + "); expected a --name per run");
  }
}

}  // namespace

std::vector<OptionSpec> compareOptions() {
  OptionSpec files{"files", OptionKind::kText, "", "", "the runs' CSVs (NAME.json beside each gives units)"};
  files.valueName = "RUN.csv";
  files.repeatable = true;
  files.note = "also the positional arguments";
  OptionSpec run{"run", OptionKind::kText, "", "",
                 "run 'SCENARIO OPTIONS' first (as lpctl SCENARIO OPTIONS, files in DIR) and compare it"};
  run.valueName = "'SCENARIO OPTIONS'";
  run.repeatable = true;
  OptionSpec out{"out", OptionKind::kText, "output/compare", "",
                 "output folder: compare.csv, compare.md, compare.svg, compare.png (and the --run files)"};
  out.valueName = "DIR";
  return {files, run, out};
}

int runCompareCommand(const OptionMap& given, std::ostream& out, std::ostream& err) {
  Comparison c;
  const int code = runComparison(given, out, err, &c);
  if (code >= kExitSignalBase) return code;  // interrupted: nothing compared
  writeCompareMarkdown(out, c.rows);
  const auto dir = given.count("out") ? given.at("out") : compareOptions()[2].defaultText;
  out << "wrote " << (std::filesystem::path(dir) / "compare.csv").string()
      << ", compare.md, compare.svg and compare.png\n";
  if (code != kExitOk) {
    int failed = 0;
    for (const CompareRow& r : c.rows) failed += r.exitCode > 0 ? 1 : 0;
    err << "lpctl compare: " << failed << " of " << c.rows.size()
        << " runs ended with a non-zero exit code (the table's exit code and samples columns say which)\n";
  }
  return code;
}

int runComparison(const OptionMap& given, std::ostream& out, std::ostream& err, Comparison* result) {
  const OptionValues v = parseOptions(compareOptions(), given, "compare");
  const std::string dir = v.text("out");
  if (dir.empty()) throw std::invalid_argument("--out: empty (expected a folder)");
  const std::vector<std::string> files = v.has("files") ? optionWords(v.text("files")) : std::vector<std::string>{};
  const std::vector<std::string> runTexts = v.has("run") ? optionWords(v.text("run")) : std::vector<std::string>{};
  std::vector<CompareInput> inputs;
  for (const std::string& f : files) {
    readTrajectoryCsv(f);  // bad input before anything runs or is written
    runInfoBeside(f);      // a folder where its NAME.json belongs
    inputs.push_back({std::filesystem::path(f).stem().string(), f});
  }
  std::vector<RunSpec> runs;
  for (std::size_t i = 0; i < runTexts.size(); ++i) runs.push_back(parseRunText(runTexts[i], i, dir));
  if (files.size() + runTexts.size() < 2)
    throw std::invalid_argument("expected at least two runs (RUN.csv files and --run 'SCENARIO OPTIONS'), got " +
                                std::to_string(files.size() + runTexts.size()));
  checkDistinctFiles(files, runs, dir);
  prepareOutputFolder(dir);

  int code = kExitOk;
  for (const RunSpec& r : runs) {
    RunRequest request;
    request.writeFiles = true;
    request.log = &err;
    request.stopOnSignals = true;
    const RunOutcome o = runScenario(r.scenario, r.options, request);
    if (o.csvPath.empty())
      throw std::runtime_error("--run '" + r.text + "' failed (exit code " + std::to_string(o.exitCode) + "): " + o.message);
    if (o.exitCode >= kExitSignalBase) {
      err << "lpctl compare: interrupted during --run '" << r.text << "'\n";
      return o.exitCode;
    }
    out << "ran " << r.text << " -> " << o.csvPath << " (exit code " << o.exitCode << ")\n";
    inputs.push_back({r.text, o.csvPath, o.exitCode});
    // The worst of the runs' codes: a failed run (4) outranks LP failures (3).
    if (o.exitCode == kExitRunFailure) code = kExitRunFailure;
    else if (o.exitCode != kExitOk && code == kExitOk) code = kExitLpFailure;
  }
  *result = compareRuns(inputs);
  writeComparisonFiles(*result, dir);
  return code;
}

}  // namespace app
