#include "app/studies/Compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "app/output/OutputFiles.h"
#include "app/output/Plot.h"
#include "app/output/Png.h"
#include "app/output/Summary.h"
#include "app/output/Svg.h"

namespace app {

namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

// Max and RMS of x - xd (RunSummary's figures: NaN stays NaN, the RMS is scaled far out).
ErrorStats errorStats(const std::vector<double>& x, const std::vector<double>& xd) {
  const std::vector<double> e = difference(x, xd);
  return errorStatsOf(e.data(), e.size());
}

CompareRow rowOf(const CompareInput& in, const TrajectoryColumns& c, const RunInfo& info) {
  CompareRow r;
  r.label = in.label;
  r.scenario = info.scenario;
  r.exitCode = in.exitCode >= 0 ? in.exitCode : info.exitCode;
  r.samples = static_cast<long>(c.t.size());
  r.samplesPlanned = info.samplesPlanned;
  r.stateUnit = info.stateUnits.empty() ? "" : info.stateUnits.front();
  r.inputUnit = info.input;
  const ErrorStats x1 = errorStats(c.x1, c.xd1);
  r.x1Max = x1.max;
  r.x1Rms = x1.rms;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    const ErrorStats s = errorStats(c.x[i], c.xd[i]);
    if (i == 0 || s.max > r.worstMax) {
      r.worstState = static_cast<int>(i);
      r.worstMax = s.max;
      r.worstRms = s.rms;
    }
  }
  r.worstUnit = static_cast<std::size_t>(r.worstState) < info.stateUnits.size() ? info.stateUnits[r.worstState] : "";
  if (!c.eeX.empty()) {
    std::vector<double> d(c.t.size());
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = std::hypot(c.eeX[k] - c.eeXRef[k], c.eeY[k] - c.eeYRef[k]);
    const ErrorStats e = errorStatsOf(d.data(), d.size());
    r.eeMax = e.max;
    r.eeRms = e.rms;
  }
  const double dt = c.t.size() > 1 ? c.t[1] - c.t[0] : 0.0;
  for (const auto& u : c.u) {
    // A non-finite u (a diverging run's last input) shows as nan / inf, not as a smaller max.
    r.maxAbsU = maxKeepingNan(r.maxAbsU, maxAbsOf(u.data(), u.size()));
    for (std::size_t k = 0; k + 1 < u.size(); ++k) r.effort += std::fabs(u[k]) * dt;
  }
  r.nonOptimal = c.lpNonOptimal;
  if (!c.lpTimeMicros.empty()) {
    r.lpMedianMicros = median(c.lpTimeMicros);
    r.lpMaxMicros = *std::max_element(c.lpTimeMicros.begin(), c.lpTimeMicros.end());
  }
  return r;
}

std::string number(double v, const char* format = "%.4g") {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string withUnit(double v, const std::string& unit) {
  if (std::isnan(v)) return "-";
  return number(v) + (unit.empty() ? "" : " " + unit);
}

// A figure every run has (tracking errors, max |u|, effort): NaN is a NaN in the data, "nan".
std::string measured(double v, const std::string& unit) {
  return std::isnan(v) ? std::string("nan") : withUnit(v, unit);
}
std::string measuredCsv(double v) { return std::isnan(v) ? std::string("nan") : number(v, "%.17g"); }

std::string samplesText(const CompareRow& r) {
  return std::to_string(r.samples) + (r.samplesPlanned >= 0 ? " of " + std::to_string(r.samplesPlanned) : "");
}

std::string effortUnit(const CompareRow& r) { return r.inputUnit.empty() ? "" : r.inputUnit + "*s"; }

// The human tables' header and cells (Markdown, HTML): numbers with their units.
const std::vector<std::string> kHumanHeader = {
    "run", "scenario", "max |x1 - xd1|", "RMS x1 - xd1", "worst state: max |e|", "its RMS",
    "end effector: max", "its RMS", "max |u|", "effort sum |u| dt", "non-optimal samples",
    "LP median", "LP max", "exit code", "samples"};

std::vector<std::string> humanCells(const CompareRow& r) {
  return {r.label,
          r.scenario.empty() ? "-" : r.scenario,
          measured(r.x1Max, r.stateUnit),
          measured(r.x1Rms, r.stateUnit),
          "x" + std::to_string(r.worstState + 1) + ": " + measured(r.worstMax, r.worstUnit),
          measured(r.worstRms, r.worstUnit),
          withUnit(r.eeMax, "m"),
          withUnit(r.eeRms, "m"),
          measured(r.maxAbsU, r.inputUnit),
          measured(r.effort, effortUnit(r)),
          r.nonOptimal < 0 ? "-" : std::to_string(r.nonOptimal),
          withUnit(r.lpMedianMicros, "us"),
          withUnit(r.lpMaxMicros, "us"),
          r.exitCode < 0 ? "-" : std::to_string(r.exitCode),
          samplesText(r)};
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}


std::vector<SvgPanel> comparePanels(const std::vector<CompareInput>& runs, const std::vector<TrajectoryColumns>& cols,
                                    const std::vector<RunInfo>& info, const std::vector<CompareRow>& rows) {
  const auto color = [](std::size_t i) { return std::string(kColors[i % 6]); };
  const std::string stateUnit = rows.front().stateUnit, inputUnit = rows.front().inputUnit;
  const auto label = [](const std::string& l, const std::string& unit) { return unit.empty() ? l : l + " (" + unit + ")"; };
  std::vector<SvgPanel> panels;
  SvgPanel track = linePanel("x1 of each run and the reference xd1", "t (s)", label("x1", stateUnit));
  track.series.push_back({"xd1 (" + runs.front().label + ")", "#888888", cols.front().t, cols.front().xd1, true});
  SvgPanel err = linePanel("Tracking error x1 - xd1", "t (s)", label("x1 - xd1", stateUnit));
  SvgPanel worst = linePanel("Tracking error of each run's worst-tracked state x_i - xd_i", "t (s)", "x_i - xd_i (state units)");
  SvgPanel in = linePanel("Inputs (u2.. dashed)", "t (s)", label("u", inputUnit));
  SvgPanel ee = linePanel("End-effector position error |p - p_ref|", "t (s)", "error (m)");
  SvgPanel lp = linePanel("LP solve time per sample", "t (s)", "LP solve time (us)");
  lp.logY = true;
  bool anyWorst = false, anyEe = false, anyLp = false;
  std::vector<double> umax;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const TrajectoryColumns& c = cols[r];
    track.series.push_back({runs[r].label, color(r), c.t, c.x1, false});
    err.series.push_back({runs[r].label, color(r), c.t, difference(c.x1, c.xd1), false});
    if (c.x.size() >= 3) {
      anyWorst = true;
      const std::size_t i = static_cast<std::size_t>(rows[r].worstState);
      worst.series.push_back({runs[r].label + ": x" + std::to_string(i + 1), color(r), c.t, difference(c.x[i], c.xd[i]), false});
    }
    for (std::size_t i = 0; i < c.u.size(); ++i)
      in.series.push_back({runs[r].label + (c.u.size() > 1 ? ": u" + std::to_string(i + 1) : ""), color(r), c.t, c.u[i], i > 0});
    if (std::isfinite(info[r].umax) && std::find(umax.begin(), umax.end(), info[r].umax) == umax.end()) {
      umax.push_back(info[r].umax);
      const std::string unit = inputUnit.empty() ? "" : " " + inputUnit;
      in.levels.push_back({"+-" + number(info[r].umax) + unit + " bound", info[r].umax, "#444444"});
      in.levels.push_back({"", -info[r].umax, "#444444"});
    }
    if (!c.eeX.empty()) {
      anyEe = true;
      std::vector<double> d(c.t.size());
      for (std::size_t k = 0; k < d.size(); ++k) d[k] = std::hypot(c.eeX[k] - c.eeXRef[k], c.eeY[k] - c.eeYRef[k]);
      ee.series.push_back({runs[r].label, color(r), c.t, d, false});
    }
    if (!c.lpTimeMicros.empty()) {
      anyLp = true;
      lp.series.push_back({runs[r].label, color(r), c.t, c.lpTimeMicros, false});
    }
  }
  panels.push_back(track);
  panels.push_back(err);
  if (anyWorst) panels.push_back(worst);
  panels.push_back(in);
  if (anyEe) panels.push_back(ee);
  if (anyLp) panels.push_back(lp);
  return panels;
}

}  // namespace

std::string escapeHtml(const std::string& s) { return escapeXml(s); }

Comparison compareRuns(const std::vector<CompareInput>& runs) {
  if (runs.empty()) throw std::invalid_argument("compare: no runs given");
  std::vector<TrajectoryColumns> cols;
  std::vector<RunInfo> info;
  Comparison result;
  for (const CompareInput& r : runs) {
    cols.push_back(readTrajectoryCsv(r.csvPath));
    info.push_back(runInfoBeside(r.csvPath));
    result.rows.push_back(rowOf(r, cols.back(), info.back()));
  }
  // The labels on as many title lines as they need (about 110 characters fit the 900 px figure).
  std::string title = "compare of " + std::to_string(runs.size()) + " runs", line;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string item = runs[i].label + (i + 1 < runs.size() ? ";" : "");
    if (!line.empty() && line.size() + 1 + item.size() > 110) {
      title += "\n" + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + item;
  }
  title += "\n" + line;
  std::ostringstream svg;
  writeSvg(svg, title, comparePanels(runs, cols, info, result.rows));
  result.svg = svg.str();
  return result;
}

void writeCompareCsv(std::ostream& out, const std::vector<CompareRow>& rows) {
  out << "run,scenario,x1_err_max,x1_err_rms,state_unit,worst_state,worst_err_max,worst_err_rms,worst_unit,"
         "ee_err_max_m,ee_err_rms_m,max_abs_u,effort,input_unit,effort_unit,non_optimal_samples,"
         "lp_median_us,lp_max_us,exit_code,samples_recorded,samples_planned\n";
  const auto g = [](double v) { return number(v, "%.17g"); };  // blank: none (no end effector, no LP)
  const auto m = measuredCsv;                                    // "nan": a NaN in the data
  for (const CompareRow& r : rows)
    out << csvField(r.label) << ',' << csvField(r.scenario) << ',' << m(r.x1Max) << ',' << m(r.x1Rms) << ','
        << csvField(r.stateUnit) << ",x" << r.worstState + 1 << ',' << m(r.worstMax) << ',' << m(r.worstRms) << ','
        << csvField(r.worstUnit) << ',' << g(r.eeMax) << ',' << g(r.eeRms) << ',' << m(r.maxAbsU) << ','
        << m(r.effort) << ',' << csvField(r.inputUnit) << ',' << csvField(effortUnit(r)) << ','
        << (r.nonOptimal < 0 ? "" : std::to_string(r.nonOptimal)) << ',' << g(r.lpMedianMicros) << ','
        << g(r.lpMaxMicros) << ',' << (r.exitCode < 0 ? "" : std::to_string(r.exitCode)) << ',' << r.samples
        << ',' << (r.samplesPlanned < 0 ? "" : std::to_string(r.samplesPlanned)) << '\n';
}

void writeCompareMarkdown(std::ostream& out, const std::vector<CompareRow>& rows) {
  const auto line = [&](const std::vector<std::string>& cells) {
    out << '|';
    for (const std::string& c : cells) {
      std::string e;
      for (char ch : c) e += ch == '|' ? std::string("\\|") : std::string(1, ch);
      out << ' ' << e << " |";
    }
    out << '\n';
  };
  line(kHumanHeader);
  out << '|';
  for (std::size_t i = 0; i < kHumanHeader.size(); ++i) out << "---|";
  out << '\n';
  for (const CompareRow& r : rows) line(humanCells(r));
}

void writeCompareHtmlTable(std::ostream& out, const std::vector<CompareRow>& rows) {
  out << "<table>\n<tr>";
  for (const std::string& h : kHumanHeader) out << "<th>" << escapeHtml(h) << "</th>";
  out << "</tr>\n";
  for (const CompareRow& r : rows) {
    out << "<tr>";
    for (const std::string& c : humanCells(r)) out << "<td>" << escapeHtml(c) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
}

void writeComparisonFiles(const Comparison& c, const std::string& dir) {
  const std::filesystem::path d(dir);
  writeSvgAndPng(c.svg, (d / "compare.svg").string(), (d / "compare.png").string());
  writeFileAtomically((d / "compare.csv").string(), [&](std::ostream& o) { writeCompareCsv(o, c.rows); });
  writeFileAtomically((d / "compare.md").string(), [&](std::ostream& o) { writeCompareMarkdown(o, c.rows); });
}

}  // namespace app
