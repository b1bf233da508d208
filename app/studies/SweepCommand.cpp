// `lpctl sweep`, `lpctl sweep-task`, `lpctl sweep-merge`: parameter sweeps of a scenario
// (README "Parameter sweeps"). The grid is app/studies/SweepGrid.h, the folder and the runs
// app/studies/SweepRun.h, the table app/studies/SweepTable.h, the Slurm script
// app/studies/SweepSlurm.h, the figure app/studies/SweepPlot.h.
//
// Exit codes: 0 every point ended 0; 3 some point did not (its exit_code is in sweep.csv, the
// sweep itself completed); 2 bad input (one line naming it, no folder or file created);
// 4 a file could not be written; sweep-merge: 1 when points are missing (named).
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/output/OutputFiles.h"
#include "app/output/ProgressBar.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/Registry.h"
#include "app/scenarios/RunModeOptions.h"
#include "app/studies/SweepGrid.h"
#include "app/studies/SweepPlot.h"
#include "app/studies/SweepRun.h"
#include "app/studies/SweepSlurm.h"
#include "app/studies/SweepTable.h"

namespace app {

namespace fs = std::filesystem;

namespace {

constexpr int kExitMissingPoints = 1;

std::vector<OptionSpec> sweepOwnOptions() {
  OptionSpec scenario{"scenario", OptionKind::kText, "", "",
                      "the scenario to sweep (" + scenarioNames() + "); also the first argument"};
  scenario.valueName = "NAME";
  OptionSpec vary{"vary", OptionKind::kText, "", "",
                  "an axis of the grid: NAME=LO:HI:STEP or NAME=V1,V2,... (list options: entries "
                  "separated by ';'); repeat for more axes, the first --vary is the slowest"};
  vary.repeatable = true;
  vary.valueName = "NAME=VALUES";
  OptionSpec jobs{"jobs", OptionKind::kInteger, "", "",
                  "points run at once (threads); default: the number of cores"};
  jobs.min = 1;
  jobs.max = 1024;
  OptionSpec out{"out", OptionKind::kText, "", "",
                 "the sweep folder (sweep.csv, points/, runs/); default output/sweep-SCENARIO"};
  out.valueName = "DIR";
  OptionSpec keepRuns{"keep-runs", OptionKind::kFlag, "", "",
                      "keep each point's CSV and JSON in DIR/runs/point-NNNNNN.*"};
  OptionSpec resume{"resume", OptionKind::kFlag, "", "",
                    "continue an interrupted sweep in DIR: skip the points already finished"};
  OptionSpec plot{"plot", OptionKind::kFlag, "", "",
                  "write DIR/sweep.svg (one varied parameter: lines; two: heat maps)"};
  OptionSpec emit{"emit", OptionKind::kText, "", "",
                  "slurm DIR: write DIR/sweep.sbatch (a job array) and the grid instead of running"};
  emit.multitoken = true;
  emit.valueName = "slurm DIR";
  OptionSpec chunk{"chunk", OptionKind::kInteger, "1", "", "--emit: points per array task"};
  chunk.min = 1;
  chunk.max = 100000;
  OptionSpec throttle{"array-throttle", OptionKind::kInteger, "0", "",
                      "--emit: at most this many array tasks at once (--array=0-K%P); 0 = no limit"};
  throttle.min = 0;
  throttle.max = 100000;
  OptionSpec time{"time-limit", OptionKind::kText, "00:10:00", "",
                  "--emit: time limit per array task (Slurm's MINUTES, HH:MM:SS, D-HH:MM)"};
  OptionSpec partition{"partition", OptionKind::kText, "", "", "--emit: Slurm partition (default: the cluster's)"};
  OptionSpec account{"account", OptionKind::kText, "", "", "--emit: Slurm account (default: yours)"};
  return {scenario, vary,  jobs,     out,       keepRuns, resume,  plot,
          emit,     chunk, throttle, time,      partition, account, quietOption()};
}

bool isSweepOption(const std::string& name) {
  for (const OptionSpec& s : sweepOwnOptions())
    if (s.name == name) return true;
  return false;
}

// The words of a repeatable or multitoken option.
std::vector<std::string> words(const std::string& joined) { return optionWords(joined); }

std::string absolute(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal().string();
}

std::string lpctlBinary() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the lpctl binary (/proc/self/exe: " + ec.message() + ")");
  return self.string();
}

// `word` as one shell word: as is when it holds only characters no shell treats specially, else
// in single quotes (a ' inside as '\'').
std::string shellWord(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                             "0123456789_-+.,:=/@%") == std::string::npos;
  if (plain) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// One axis as --vary reads it back (app::parseVary): the values joined by ','; a list option's
// values (they hold ',') joined by ';' when every list has as many entries ("weights=1,1;10,1"),
// else (lists of different lengths, or one list) each list's entries joined by ';' and the lists
// by ',' ("x=1;2,3" is "1,2" and "3").
std::string varyText(const SweepAxis& a) {
  const auto entries = [](const std::string& v) { return std::count(v.begin(), v.end(), ',') + 1; };
  const bool lists = std::any_of(a.values.begin(), a.values.end(),
                                 [](const std::string& v) { return v.find(',') != std::string::npos; });
  // One list alone must be spelled "1;1" ("1,1" would be the two values 1 and 1).
  const bool sameLength = a.values.size() > 1 && std::all_of(a.values.begin(), a.values.end(), [&](const std::string& v) {
    return entries(v) == entries(a.values.front());
  });
  std::string s = a.name + "=";
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    std::string v = a.values[i];
    if (lists && !sameLength) std::replace(v.begin(), v.end(), ',', ';');
    s += (i ? (lists && sameLength ? ";" : ",") : "") + v;
  }
  return s;
}

std::string sweepCommandText(const SweepGrid& grid) {
  std::string s = "lpctl sweep " + grid.scenario;
  for (const SweepAxis& a : grid.axes) s += " --vary " + shellWord(varyText(a));
  for (const auto& [name, value] : grid.base) s += " --" + name + " " + shellWord(value);
  return s;
}

// Reads the points of DIR, writes DIR/sweep.csv (and the figure). Returns the exit code.
int mergeFolder(const std::string& dir, const SweepFolder& folder, bool plot, const char* command,
                std::ostream& out, std::ostream& err) {
  const SweepCollection c = collectSweepPoints(dir, folder);
  if (!c.missing.empty()) {
    err << "lpctl " << command << ": " << c.missing.size() << " of " << folder.grid.size()
        << " points missing in " << dir << "/points: " << indexList(c.missing) << "\n";
    return kExitMissingPoints;
  }
  const SweepTable table = sweepTable(folder.grid, c.rows);
  writeFileAtomically(sweepCsvPath(dir), [&](std::ostream& o) { writeSweepCsv(o, table); });
  out << "wrote " << sweepCsvPath(dir) << " (" << table.rows.size() << " points)\n";
  if (plot) {
    const std::string svg = (fs::path(dir) / "sweep.svg").string();
    plotSweep(folder.grid, table, svg);
    out << "wrote " << svg << "\n";
  }
  const bool allOk = std::all_of(c.rows.begin(), c.rows.end(), [](const SweepRow& r) { return r.exitCode == 0; });
  return allOk ? kExitOk : kExitLpFailure;
}

// --emit's checks (before anything is written). Returns the sweep folder, made absolute.
std::string checkedEmitFolder(const OptionValues& v) {
  const std::vector<std::string> emit = words(v.text("emit"));
  if (emit.size() != 2 || emit[0] != "slurm")
    throw std::invalid_argument("--emit: expected 'slurm DIR', got '" + (emit.empty() ? "" : emit[0]) +
                                (emit.size() > 1 ? " " + emit[1] : "") + "'");
  const std::string dir = absolute(emit[1]);
  if (dir.find_first_of(" \t\n'\"%") != std::string::npos)
    throw std::invalid_argument("--emit slurm '" + emit[1] +
                                "': the folder's path may not contain blanks, quotes or '%' "
                                "(Slurm's #SBATCH lines cannot carry them)");
  if (v.given("out")) throw std::invalid_argument("--emit slurm DIR: DIR is the sweep folder, drop --out");
  if (v.flag("resume")) throw std::invalid_argument("--emit: --resume is for local sweeps");
  return dir;
}

int emitSlurm(const SweepFolder& folder, const OptionValues& v, std::ostream& out) {
  const std::string dir = checkedEmitFolder(v);
  SlurmScriptSettings s;
  s.lpctl = lpctlBinary();
  s.dir = dir;
  s.jobName = "lpctl-sweep-" + folder.grid.scenario;
  s.tasks = (folder.grid.size() + folder.chunk - 1) / folder.chunk;
  s.throttle = static_cast<std::size_t>(v.integer("array-throttle"));
  s.timeLimit = v.text("time-limit");
  s.partition = v.has("partition") ? v.text("partition") : "";
  s.account = v.has("account") ? v.text("account") : "";
  s.description = sweepCommandText(folder.grid) + "\n" + std::to_string(folder.grid.size()) +
                  " points, " + std::to_string(folder.chunk) + " per task; grid in " +
                  sweepGridPath(dir);
  prepareSweepFolder(dir, folder, /*resume=*/false);
  prepareOutputFolder((fs::path(dir) / "logs").string());
  const std::string script = (fs::path(dir) / "sweep.sbatch").string();
  writeFileAtomically(script, [&](std::ostream& o) { o << slurmBatchScript(s); });
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  out << "wrote " << script << " (" << s.tasks << " array tasks for " << folder.grid.size()
      << " points) and " << sweepGridPath(dir) << "\n"
      << "submit: sbatch " << script << "\nthen:   " << s.lpctl << " sweep-merge " << dir << "\n";
  return kExitOk;
}

}  // namespace

std::vector<OptionSection> sweepOptionSections() {
  // Every scenario's options, once each, without defaults: a given one is fixed for every point
  // and checked against the chosen scenario; the others keep that scenario's defaults.
  std::vector<OptionSpec> scenarioSpecs;
  // The sweep's --out and --quiet (a point draws no progress of its own); points are named by the sweep.
  std::set<std::string> seen{"out", "name", "quiet"};
  for (const ScenarioDescriptor& d : scenarios())
    for (OptionSpec s : scenarioOptions(d))
      if (seen.insert(s.name).second) {
        s.defaultText.clear();
        scenarioSpecs.push_back(s);
      }
  return {{"sweep options", sweepOwnOptions()},
          {"scenario options (fixed for every point; see lpctl SCENARIO --help for defaults)",
           scenarioSpecs}};
}

namespace {

// lpctl sweep's options and grid, checked; nothing is built, created or written.
struct SweepPlan {
  OptionValues options;  // the sweep's own options (sweepOwnOptions)
  SweepFolder folder;
};

SweepPlan planSweep(const OptionMap& given) {
  SweepPlan plan;
  plan.options = parseOptions(sweepOwnOptions(),
                              [&] {
                                OptionMap own;
                                for (const auto& [k, t] : given)
                                  if (isSweepOption(k)) own[k] = t;
                                return own;
                              }(),
                              "sweep");
  const OptionValues& v = plan.options;
  if (v.has("out") && v.text("out").empty()) throw std::invalid_argument("--out: empty (expected a folder)");
  if (!v.has("scenario"))
    throw std::invalid_argument("missing SCENARIO (expected one of " + scenarioNames() + ")");
  OptionMap base;
  for (const auto& [k, t] : given)
    if (!isSweepOption(k)) base[k] = t;
  SweepFolder& folder = plan.folder;
  folder.grid = makeSweepGrid(v.text("scenario"), base,
                              v.has("vary") ? words(v.text("vary")) : std::vector<std::string>{});
  folder.keepRuns = v.flag("keep-runs");
  folder.chunk = static_cast<std::size_t>(v.integer("chunk"));
  // --emit's own settings are checked whether or not --emit is given: a wrong one is a mistake
  // either way, and a sweep that runs locally must not hide it.
  checkSlurmTimeLimit(v.text("time-limit"));
  for (const char* name : {"partition", "account"})
    if (v.has(name)) checkSlurmName(name, v.text(name));
  if (v.flag("plot") && folder.grid.axes.size() > 2)
    throw std::invalid_argument("--plot draws one or two varied parameters, the sweep has " +
                                std::to_string(folder.grid.axes.size()));
  return plan;
}

// Points [0, count) built as their runs would be (options, the checks that need several options,
// plant, reference, controller; about 2.5 ms for the chain at n = 400), so bad input ends before
// any folder, naming the point. Failures after that are the runs' own.
void preparePoints(const SweepGrid& grid, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    try {
      prepareScenario(grid.scenario, grid.pointOptions(i));
    } catch (const std::invalid_argument& e) {
      std::string values;
      const std::vector<std::string> v = grid.pointValues(i);
      for (std::size_t a = 0; a < v.size(); ++a) values += (a ? " " : "") + grid.axes[a].name + "=" + v[a];
      throw std::invalid_argument("point " + std::to_string(i) + " (" + values + "): " + e.what());
    }
  }
}

}  // namespace

void checkSweepCommand(const OptionMap& given, std::size_t maxPointsPrepared) {
  const SweepPlan plan = planSweep(given);
  preparePoints(plan.folder.grid, std::min(maxPointsPrepared, plan.folder.grid.size()));
  if (plan.options.has("emit")) checkedEmitFolder(plan.options);
}

int runSweepCommand(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const SweepPlan plan = planSweep(given);
  const OptionValues& v = plan.options;
  const SweepFolder& folder = plan.folder;
  preparePoints(folder.grid, folder.grid.size());
  if (v.has("emit")) return emitSlurm(folder, v, out);

  const std::string dir = v.has("out") ? v.text("out") : "output/sweep-" + folder.grid.scenario;
  const unsigned jobs = v.has("jobs") ? static_cast<unsigned>(v.integer("jobs"))
                                      : std::max(1u, std::thread::hardware_concurrency());
  prepareSweepFolder(dir, folder, v.flag("resume"));
  std::vector<std::size_t> all(folder.grid.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  const auto start = std::chrono::steady_clock::now();
  ProgressBar progress(err, ProgressBar::wanted(err, v.flag("quiet")), "sweep " + folder.grid.scenario, 0,
                       "points");
  const SweepRunCounts counts = runSweepPoints(dir, folder, all, jobs, v.flag("resume"), &err, &progress);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "sweep " << folder.grid.scenario << ": " << folder.grid.size() << " points (" << counts.ran
      << " run, " << counts.skipped << " already finished, " << counts.failed + counts.skippedFailed
      << " ended with a non-zero exit code";
  if (counts.skippedFailed > 0) out << ", " << counts.skippedFailed << " of them earlier";
  out << ") with " << jobs << " job(s) in " << seconds << " s\n";
  return mergeFolder(dir, folder, v.flag("plot"), "sweep", out, err);
}

std::vector<OptionSpec> sweepTaskOptions() {
  OptionSpec dir{"dir", OptionKind::kText, "", "", "the sweep folder written by --emit slurm DIR"};
  dir.valueName = "DIR";
  OptionSpec index{"index", OptionKind::kInteger, "", "",
                   "the array task: points INDEX*chunk .. INDEX*chunk+chunk-1"};
  index.min = 0;
  index.valueName = "INDEX";
  return {dir, index};
}

int runSweepTask(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const OptionValues v = parseOptions(sweepTaskOptions(), given, "sweep-task");
  if (!v.has("dir") || !v.has("index")) throw std::invalid_argument("expected DIR INDEX");
  const std::string dir = v.text("dir");
  const SweepFolder folder = readSweepFolder(dir);
  const std::size_t task = static_cast<std::size_t>(v.integer("index"));
  const std::size_t first = task * folder.chunk;
  if (first >= folder.grid.size())
    throw std::invalid_argument("INDEX " + std::to_string(task) + ": the sweep has " +
                                std::to_string((folder.grid.size() + folder.chunk - 1) / folder.chunk) +
                                " tasks (0.." +
                                std::to_string((folder.grid.size() + folder.chunk - 1) / folder.chunk - 1) + ")");
  std::vector<std::size_t> points;
  for (std::size_t i = first; i < std::min(folder.grid.size(), first + folder.chunk); ++i) points.push_back(i);
  const SweepRunCounts counts = runSweepPoints(dir, folder, points, 1, false, &err);
  out << "sweep-task " << task << ": points " << indexList(points) << " written to " << dir
      << "/points (" << counts.failed << " with a non-zero exit code)\n";
  return kExitOk;
}

std::vector<OptionSpec> sweepMergeOptions() {
  OptionSpec dir{"dir", OptionKind::kText, "", "", "the sweep folder"};
  dir.valueName = "DIR";
  OptionSpec plot{"plot", OptionKind::kFlag, "", "", "also write DIR/sweep.svg"};
  return {dir, plot};
}

int runSweepMerge(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const OptionValues v = parseOptions(sweepMergeOptions(), given, "sweep-merge");
  if (!v.has("dir")) throw std::invalid_argument("expected DIR (a sweep folder)");
  const std::string dir = v.text("dir");
  return mergeFolder(dir, readSweepFolder(dir), v.flag("plot"), "sweep-merge", out, err);
}

}  // namespace app
