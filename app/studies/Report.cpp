// `lpctl report` (app/studies/Report.h): the experiments, their runs through the same paths as
// the command line (compare, a scenario with its figure, runtime-study --plot), and the page.
#include "app/studies/Report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/output/OutputFiles.h"
#include "app/output/Plot.h"
#include "app/output/ProgressBar.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/RunModeOptions.h"
#include "app/studies/Compare.h"
#include "app/studies/SweepTable.h"

namespace app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// One experiment: its runs (each "SCENARIO OPTIONS", as `lpctl compare --run` takes it, with a
// --name so that its files are known) and what the report (or this project) states about it.
struct Experiment {
  std::string id, title;
  std::string reportStates;  // the report's figure or claim (shared/method.md), as text
  std::vector<std::string> runs;
  bool compare = true;       // one `lpctl compare` of the runs; false: one figure per run
};

std::vector<Experiment> experiments() {
  return {
      {"mass-lqr", "Point mass: LP against LQR at u_max 10 N and 4.5 N",
       "Double integrator, x_d = [5 sin t, 5 cos t], -6 <= x1 <= 6, -50 <= x2 <= 50, |u| <= u_max. "
       "LQR baseline Q = diag(10, 1), R = 0.1, K = [10 5.5]. The report finds that the LP controller "
       "tracks better with less effort than LQR, also at u_max = 4.5 where the input visibly saturates, "
       "while LQR is far cheaper to compute. (No numbers printed.)",
       {"mass --name mass-umax10", "mass-lqr --name mass-lqr-umax10", "mass --umax 4.5 --name mass-umax4.5",
        "mass-lqr --umax 4.5 --name mass-lqr-umax4.5"}},
      {"chain", "Integrator chain n = 400 (N = 1602 in the standard form) at u_max 10 and 4",
       "Maximum tracking error printed as \"12x10^3\", almost certainly 12x10^-3, barely changing with the "
       "tighter input bound. That figure is what a forward-Euler plant gives; with an accurate plant x1 is "
       "its Taylor polynomial to ~1e-14 and the error sits near the top of the chain (shared/method.md).",
       {"chain --name chain-umax10", "chain --umax 4 --name chain-umax4"}},
      {"arm", "Two-link arm on the circle: reference at k (the report's) and at k+1",
       "Weights [10 10 1 1], relinearised every sample; maximum tracking error over the cycle 6x10^-4 "
       "(units not stated; link parameters not given: here 1 m, 1 kg links). Comparing the prediction "
       "with x_d(k+1) instead of x_d(k) removes the one-sample lag (this project's addition).",
       {"arm-circle --name arm-k", "arm-circle --reference-at k+1 --name arm-k1"}},
      {"mass-ref", "Point mass: reference at k and at k+1 (this project's addition)",
       "The report compares x^(k+1) with x_d(k): every state lags one sample. At k+1 the lag goes.",
       {"mass --name mass-k", "mass --reference-at k+1 --name mass-k1"}},
      {"horizon", "Receding horizon: mass-offset, arm-offset, arm-wall (this project's addition)",
       "The report's one-step LP cannot correct a position offset (u reaches only the velocities); a "
       "multi-step horizon removes that limitation, and carries task-space constraints (the arm's wall).",
       {"mass-offset --name mass-offset", "arm-offset --name arm-offset", "arm-wall --name arm-wall"}, false},
      {"robots", "Robots from URDF: the UR5 on a circle, the cart-pole balanced (this project's addition)",
       "Any fixed-base robot from a URDF file, relinearised from Simbody's M(q), c(q, q') and G(q) at "
       "every sample: the UR5 (models/ur5.urdf, gravity on) draws a 0.15 m circle in 4 s under the "
       "receding-horizon LP; the cart-pole (models/cartpole.urdf) is balanced from 0.2 rad with the cart "
       "kept within +-0.5 m, which the report's one-step LP cannot do.",
       {"ur5-circle --name ur5-circle", "cartpole-balance --name cartpole-balance"}, false},
  };
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string r;
  for (std::size_t i = 0; i < v.size(); ++i) r += (i ? sep : "") + v[i];
  return r;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string withUnit(double v, const std::string& unit) {
  return std::isnan(v) ? "-" : number(v) + (unit.empty() ? "" : " " + unit);
}

// The words after "--name" in a run text.
std::string nameOf(const std::string& run) {
  std::istringstream in(run);
  std::string w, name;
  while (in >> w)
    if (w == "--name") in >> name;
  return name;
}

std::string measuredText(const std::vector<CompareRow>& rows) {
  std::string r;
  for (const CompareRow& row : rows) {
    r += "<li><b>" + escapeHtml(row.label) + "</b>: max |x1 - xd1| " + escapeHtml(withUnit(row.x1Max, row.stateUnit));
    if (row.worstState != 0)
      r += ", worst state x" + std::to_string(row.worstState + 1) + " " + escapeHtml(withUnit(row.worstMax, row.worstUnit));
    if (!std::isnan(row.eeMax)) r += ", end effector " + withUnit(row.eeMax, "m");
    r += ", max |u| " + escapeHtml(withUnit(row.maxAbsU, row.inputUnit)) + ", effort " +
         escapeHtml(withUnit(row.effort, row.inputUnit + "*s"));
    if (!std::isnan(row.lpMedianMicros))
      r += ", LP median " + withUnit(row.lpMedianMicros, "us") + ", max " + withUnit(row.lpMaxMicros, "us");
    r += "</li>\n";
  }
  return "<ul>\n" + r + "</ul>\n";
}

std::string parametersHtml(const std::string& dir, const std::vector<std::string>& runs) {
  std::string r = "<ul class=\"params\">\n";
  for (const std::string& run : runs) {
    const RunInfo info = runInfoBeside((fs::path(dir) / (nameOf(run) + ".csv")).string());
    r += "<li><code>" + escapeHtml(nameOf(run)) + "</code> (" + escapeHtml(info.scenario) + "): " +
         escapeHtml(info.parameters) + "</li>\n";
  }
  return r + "</ul>\n";
}

std::string figureHtml(const std::string& rel, const std::string& alt) {
  return "<figure><a href=\"" + rel + ".svg\"><img src=\"" + rel + ".png\" alt=\"" + escapeHtml(alt) +
         "\"></a><figcaption>" + escapeHtml(alt) + " (<a href=\"" + rel + ".svg\">SVG</a>)</figcaption></figure>\n";
}

std::string section(const std::string& id, const std::string& title, const std::string& reportStates,
                    const std::string& measured, const std::string& body, const std::string& command,
                    double seconds) {
  std::ostringstream o;
  o << "<section id=\"" << id << "\">\n<h2>" << escapeHtml(title) << "</h2>\n"
    << "<table class=\"side\"><tr><th>The report states</th><th>Measured here</th></tr>\n<tr><td>"
    << escapeHtml(reportStates) << "</td><td>" << measured << "</td></tr></table>\n"
    << body << "<p>Reproduce (" << number(seconds) << " s here):</p>\n<pre>" << escapeHtml(command) << "</pre>\n</section>\n";
  return o.str();
}

// The runtime study's CSV as an HTML table, and the largest N's figures as text.
std::string runtimeTableHtml(const std::string& csv, std::string* measured) {
  const SweepTable t = readSweepCsv(csv);
  std::ostringstream o;
  o << "<table>\n<tr>";
  for (const std::string& h : t.header) o << "<th>" << escapeHtml(h) << "</th>";
  o << "</tr>\n";
  for (const auto& row : t.rows) {
    o << "<tr>";
    for (const std::string& c : row) o << "<td>" << escapeHtml(c) << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
  const int cN = t.column("N"), cS = t.column("solver"), cW = t.column("warm"), cMed = t.column("median_us"),
            cMax = t.column("max_us");
  std::string largest = t.rows.empty() ? "" : t.rows.back()[cN];
  std::string m = "<ul>\n";
  for (const auto& row : t.rows)
    if (row[cN] == largest)
      m += "<li>N = " + escapeHtml(row[cN]) + ", " + escapeHtml(row[cS]) + (row[cW] == "1" ? " warm" : " cold") +
           ": median " + escapeHtml(row[cMed]) + " us, max " + escapeHtml(row[cMax]) + " us</li>\n";
  *measured = m + "</ul>\n";
  return o.str();
}

const char* const kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}"
    "table{border-collapse:collapse;margin:0.5em 0;font-size:0.85em}"
    "th,td{border:1px solid #ccc;padding:3px 6px;text-align:left;vertical-align:top}"
    "table.side td{width:50%}figure{margin:0.5em 0}img{max-width:100%;border:1px solid #ddd}"
    "pre{background:#f4f4f4;padding:0.5em;white-space:pre-wrap}section{margin-bottom:2em}"
    ".params{font-size:0.85em}";

}  // namespace

std::vector<OptionSpec> reportOptions() {
  OptionSpec out{"out", OptionKind::kText, "output/report", "", "output folder: index.html and one folder per experiment"};
  out.valueName = "DIR";
  OptionSpec quick{"quick", OptionKind::kFlag, "", "",
                   "short runs (0.3 s) and a small runtime study: a check of the page, not the report's figures"};
  return {out, quick, quietOption()};
}

int runReportCommand(const OptionMap& given, std::ostream& out, std::ostream& err) {
  const OptionValues v = parseOptions(reportOptions(), given, "report");
  const std::string dir = v.text("out");
  if (dir.empty()) throw std::invalid_argument("--out: empty (expected a folder)");
  const bool quick = v.flag("quick");
  prepareOutputFolder(dir);
  const std::string suffix = quick ? " --duration 0.3" : "";
  const std::string lpctl = "lpctl";
  std::ostringstream log;  // the runs' own lines (the page has their results)
  std::ostringstream body;
  const std::vector<Experiment> list = experiments();
  const std::size_t total = list.size() + 1;
  const auto start = Clock::now();
  // One bar for the whole report (only on a terminal, not with --quiet); the runs inside draw
  // none of their own, and their stderr lines go above it.
  ProgressBar bar(err, ProgressBar::wanted(err, v.flag("quiet")), "report", static_cast<long>(total), "experiments");
  std::ostream& runLog = bar.lines();
  const auto progress = [&](const std::string&) { bar.add(); };

  for (const Experiment& e : list) {
    const std::string sub = (fs::path(dir) / e.id).string();
    std::vector<std::string> runs;
    for (const std::string& r : e.runs) runs.push_back(r + suffix);
    const auto t0 = Clock::now();
    if (e.compare) {
      Comparison c;
      const int code = runComparison({{"run", join(runs, std::string(1, kValueSeparator))}, {"out", sub}}, log, runLog, &c);
      // A run's non-zero exit is in the comparison's table (its exit code column); only a
      // signal stops the report.
      if (code >= kExitSignalBase) return code;
      std::string command = lpctl + " compare";
      for (const std::string& r : runs) command += " --run " + quote(r);
      command += " --out " + sub;
      std::ostringstream table;
      writeCompareHtmlTable(table, c.rows);
      const std::string figures = figureHtml(e.id + "/compare", e.title) + table.str() +
                                  "<p>Files: <a href=\"" + e.id + "/compare.md\">compare.md</a>, <a href=\"" + e.id +
                                  "/compare.csv\">compare.csv</a>. Parameters:</p>\n" + parametersHtml(sub, runs);
      body << section(e.id, e.title, e.reportStates, measuredText(c.rows), figures, command,
                      std::chrono::duration<double>(Clock::now() - t0).count());
    } else {
      std::string figures, commands;
      std::vector<CompareRow> rows;
      for (const std::string& r : runs) {
        std::istringstream words(r);
        std::vector<std::string> w;
        for (std::string x; words >> x;) w.push_back(x);
        std::optional<OptionMap> options = commandLineOptions(w.front(), {w.begin() + 1, w.end()}, log);
        (*options)["out"] = sub;
        RunRequest request;
        request.writeFiles = true;
        request.log = &runLog;
        request.stopOnSignals = true;
        const RunOutcome o = runScenario(w.front(), *options, request);
        if (o.csvPath.empty()) throw std::runtime_error("report: " + r + " failed: " + o.message);
        if (o.exitCode >= kExitSignalBase) return o.exitCode;
        plotRun(o.csvPath, figurePathOf(o.csvPath, ".svg"), figurePathOf(o.csvPath, ".png"));
        figures += figureHtml(e.id + "/" + nameOf(r), r);
        commands += lpctl + " " + r + " --out " + sub + " --plot\n";
        rows.push_back(compareRuns({{nameOf(r), o.csvPath}}).rows.front());
      }
      std::ostringstream table;
      writeCompareHtmlTable(table, rows);
      body << section(e.id, e.title, e.reportStates, measuredText(rows),
                      table.str() + "<p>Parameters:</p>\n" + parametersHtml(sub, runs) + figures, commands,
                      std::chrono::duration<double>(Clock::now() - t0).count());
    }
    progress(e.id);
  }

  // The runtime study at the report's sizes.
  {
    const auto t0 = Clock::now();
    const std::string sub = (fs::path(dir) / "runtime").string();
    OptionMap study{{"orders", quick ? "20,50" : "50,100,150,200,250,300,350,400,450,500,550,600,650,700,750,800,850,900,950,1000"},
                    {"samples", quick ? "3" : "10"},
                    {"solvers", quick ? "simplex,glpk" : "simplex,glpk,clp"},
                    {"out", sub},
                    {"plot", "true"},
                    {"quiet", "true"}};
    std::ostringstream studyLog;  // its per-configuration lines; shown only when it fails
    const int code = runRuntimeStudyCommand(study, log, studyLog);
    if (code != kExitOk && code != kExitLpFailure) runLog << studyLog.str();
    if (code != kExitOk && code != kExitLpFailure) return code;
    std::string command = lpctl + " runtime-study";
    for (const char* k : {"orders", "samples", "solvers"}) command += std::string(" --") + k + " " + study[k];
    command += " --out " + sub + " --plot";
    std::string measured;
    const std::string table = runtimeTableHtml((fs::path(sub) / "runtime_study.csv").string(), &measured);
    body << section("runtime", "Runtime study: time per sample against the LP size N",
                    "Mean time of one LP over 10 samples for n = 50, 100, ..., 1000 (r = 1), the report's own simplex "
                    "against Matlab's linprog: roughly linear in the LP size N. The report warns that the worst case, "
                    "not the mean, decides whether a sample fits in real time. Here: the median and the maximum over "
                    "the samples, in-house simplex against GLPK and CLP in the same process, warm and cold starts.",
                    measured, figureHtml("runtime/runtime_study", "time per sample against N") + table, command,
                    std::chrono::duration<double>(Clock::now() - t0).count());
    progress("runtime");
  }

  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>lpctl report</title>\n<style>"
       << kStyle << "</style>\n</head>\n<body>\n<h1>lpctl: the report's experiments, reproduced</h1>\n"
       << "<p>Each section puts what the course report (<i>A linear programming approach for dynamic system "
          "control with inequality constraints</i>, restated in shared/method.md) states beside what lpctl "
          "measures, with the parameters of every run and the exact command that reproduces it. Timings are "
          "wall-clock on this machine (2 cores shared with other work: compare ratios within one run, not "
          "absolute values). Made by <code>"
       << escapeHtml(lpctl + " report --out " + dir + (quick ? " --quick" : "")) << "</code> in " << number(seconds)
       << " s.</p>\n";
  if (quick)
    page << "<p><b>Quick mode:</b> every run is 0.3 s long and the runtime study is small; these are not the "
            "report's figures.</p>\n";
  page << "<ul>\n";
  for (const Experiment& e : list) page << "<li><a href=\"#" << e.id << "\">" << escapeHtml(e.title) << "</a></li>\n";
  page << "<li><a href=\"#runtime\">Runtime study</a></li>\n</ul>\n" << body.str() << "</body>\n</html>\n";
  const std::string index = (fs::path(dir) / "index.html").string();
  writeFileAtomically(index, [&](std::ostream& o) { o << page.str(); });
  out << "wrote " << index << " (" << number(seconds) << " s)\n";
  return kExitOk;
}

}  // namespace app
