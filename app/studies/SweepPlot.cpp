#include "app/studies/SweepPlot.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "app/output/OutputFiles.h"
#include "app/output/Svg.h"

namespace app {

namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
constexpr std::size_t kMaxStateSeries = 6;

// Column `name` as numbers (empty cells and non-numbers: NaN); empty when the column is absent.
std::vector<double> columnValues(const SweepTable& t, const std::string& name) {
  const int c = t.column(name);
  std::vector<double> v;
  if (c < 0) return v;
  for (const auto& row : t.rows) {
    const std::string& cell = row[static_cast<std::size_t>(c)];
    char* end = nullptr;
    const double x = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
    v.push_back(cell.empty() || end != cell.c_str() + cell.size()
                    ? std::numeric_limits<double>::quiet_NaN() : x);
  }
  return v;
}

// The header's column that starts with `prefix` ("x1_err_max" -> "x1_err_max_m"), or "".
std::string columnStarting(const SweepTable& t, const std::string& prefix) {
  for (const std::string& h : t.header)
    if (h == prefix || h.rfind(prefix + "_", 0) == 0) return h;
  return "";
}

// "x1_err_max_m" -> "m"; "" without unit.
std::string unitOf(const std::string& column, const std::string& prefix) {
  return column.size() > prefix.size() + 1 ? column.substr(prefix.size() + 1) : "";
}

std::string withUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

std::string axisLabel(const SweepAxis& a) { return withUnit(a.name, a.unit); }

// The tracked quantity of a 2-D heat map: the end effector if there, else x1.
std::string trackedPrefix(const SweepTable& t, const char* stat) {
  if (t.column(std::string("ee_err_") + stat + "_m") >= 0) return std::string("ee_err_") + stat;
  return std::string("x1_err_") + stat;
}

std::size_t numStates(const SweepTable& t) {
  std::size_t n = 0;
  while (!columnStarting(t, "x" + std::to_string(n + 1) + "_err_max").empty()) ++n;
  return n;
}

// The states drawn: all of them up to kMaxStateSeries, else the kMaxStateSeries whose max |e|
// over the points is largest (the chain's last states), in state order.
std::vector<std::size_t> plottedStates(const SweepTable& t) {
  const std::size_t n = numStates(t);
  std::vector<std::pair<double, std::size_t>> worst;
  for (std::size_t i = 1; i <= n; ++i) {
    double m = -1.0;
    for (double v : columnValues(t, columnStarting(t, "x" + std::to_string(i) + "_err_max")))
      if (v == v) m = std::max(m, v);
    worst.emplace_back(-m, i);
  }
  std::stable_sort(worst.begin(), worst.end());
  std::vector<std::size_t> states;
  for (std::size_t k = 0; k < worst.size() && k < kMaxStateSeries; ++k) states.push_back(worst[k].second);
  std::sort(states.begin(), states.end());
  return states;
}

std::vector<SvgPanel> linePanels(const SweepGrid& grid, const SweepTable& t) {
  const SweepAxis& axis = grid.axes.front();
  std::vector<double> x;
  std::string xLabel = axisLabel(axis);
  if (axis.numeric) {
    x = columnValues(t, t.header[1]);
  } else {
    for (std::size_t i = 0; i < t.rows.size(); ++i) x.push_back(static_cast<double>(i));
    xLabel = "point (" + axis.name + ":";
    for (std::size_t i = 0; i < axis.values.size(); ++i)
      xLabel += " " + std::to_string(i) + " = " + axis.values[i];
    xLabel += ")";
  }
  const auto series = [&](const std::string& label, const std::string& column, std::size_t color,
                          bool dashed = false) {
    SvgSeries s;
    s.label = label;
    s.color = kColors[color % 6];
    s.x = x;
    s.y = columnValues(t, column);
    // A column that no point filled (every point failed: the table has no such column) is a
    // series without values, drawn as none, not a series of another length (which the SVG writer
    // refuses: a sweep whose points all failed ended with exit 4 instead of its own 3).
    if (s.y.empty()) s.y.assign(x.size(), std::numeric_limits<double>::quiet_NaN());
    s.dashed = dashed;
    return s;
  };
  std::vector<SvgPanel> panels;
  for (const char* stat : {"max", "rms"}) {
    SvgPanel p;
    p.title = std::string(stat[0] == 'm' ? "max |e|" : "RMS e") + " over the run, per state";
    p.xLabel = xLabel;
    p.logY = true;
    std::string unit;
    if (t.column(std::string("ee_err_") + stat + "_m") >= 0) {
      p.title = std::string(stat[0] == 'm' ? "max" : "RMS") + " end-effector error";
      p.series.push_back(series("end effector", std::string("ee_err_") + stat + "_m", 0));
      unit = "m";
    } else {
      std::size_t color = 0;
      for (std::size_t i : plottedStates(t)) {
        const std::string prefix = "x" + std::to_string(i) + "_err_" + stat;
        const std::string column = columnStarting(t, prefix);
        // States may differ in unit (m, m/s): each one's unit goes in its legend entry.
        p.series.push_back(series(withUnit("x" + std::to_string(i), unitOf(column, prefix)), column, color++));
      }
      if (plottedStates(t).size() < numStates(t)) p.title += " (the " + std::to_string(kMaxStateSeries) +
                                                             " with the largest max |e|)";
    }
    p.yLabel = withUnit(stat[0] == 'm' ? "max |e|" : "RMS e", unit);
    panels.push_back(p);
  }
  {
    SvgPanel p;
    p.title = "input: max |u| and effort sum |u| dt";
    p.xLabel = xLabel;
    const std::string umax = columnStarting(t, "u_max_abs"), effort = columnStarting(t, "effort");
    p.yLabel = withUnit("max |u|; effort", unitOf(umax, "u_max_abs"));
    if (!umax.empty()) p.series.push_back(series("max |u|", umax, 0));
    if (!effort.empty()) p.series.push_back(series("effort (" + unitOf(effort, "effort") + ")", effort, 1, true));
    panels.push_back(p);
  }
  {
    SvgPanel p;
    p.title = "samples with the input at its bound";
    p.xLabel = xLabel;
    p.yLabel = "samples";
    p.series.push_back(series("at bound", "samples_at_bound", 0));
    panels.push_back(p);
  }
  if (t.column("lp_median_us") >= 0) {
    SvgPanel p;
    p.title = "LP solve time per sample";
    p.xLabel = xLabel;
    p.yLabel = "time (us)";
    p.logY = true;
    p.series.push_back(series("median", "lp_median_us", 0));
    p.series.push_back(series("max", "lp_max_us", 1, true));
    panels.push_back(p);
  }
  return panels;
}

std::vector<SvgPanel> heatPanels(const SweepGrid& grid, const SweepTable& t) {
  const SweepAxis &slow = grid.axes[0], &fast = grid.axes[1];
  std::vector<SvgPanel> panels;
  const auto heat = [&](const std::string& title, const std::string& column, const std::string& label,
                        bool logScale) {
    SvgPanel p;
    p.title = title;
    p.xLabel = axisLabel(fast);  // the fast axis runs along a row of cells
    p.yLabel = axisLabel(slow);
    p.height = 60.0 + std::min(400.0, std::max(160.0, 22.0 * slow.values.size()));
    p.heatMap.xLabels = fast.values;
    p.heatMap.yLabels = slow.values;
    p.heatMap.values = columnValues(t, column);  // grid order = rows of the slow axis
    if (p.heatMap.values.empty())
      p.heatMap.values.assign(t.rows.size(), std::numeric_limits<double>::quiet_NaN());
    p.heatMap.logScale = logScale;
    p.heatMap.valueLabel = label;
    panels.push_back(p);
  };
  for (const char* stat : {"max", "rms"}) {
    const std::string prefix = trackedPrefix(t, stat);
    const std::string column = columnStarting(t, prefix);
    const std::string what = prefix.rfind("ee", 0) == 0 ? "end-effector error" : "x1 error";
    heat(std::string(stat[0] == 'm' ? "max " : "RMS ") + what, column,
         withUnit(stat[0] == 'm' ? "max |e|" : "RMS e", unitOf(column, prefix)), true);
  }
  const std::string effort = columnStarting(t, "effort");
  heat("effort sum |u| dt", effort, withUnit("effort", unitOf(effort, "effort")), false);
  heat("samples with the input at its bound", "samples_at_bound", "samples", false);
  return panels;
}

}  // namespace

void plotSweep(const SweepGrid& grid, const SweepTable& table, const std::string& svgPath) {
  if (grid.axes.empty() || grid.axes.size() > 2)
    throw std::invalid_argument("--plot draws one or two varied parameters, the sweep has " +
                                std::to_string(grid.axes.size()));
  const std::vector<SvgPanel> panels =
      grid.axes.size() == 1 ? linePanels(grid, table) : heatPanels(grid, table);
  std::string title = "lpctl sweep " + grid.scenario + " over";
  for (const SweepAxis& a : grid.axes) title += " " + a.name;
  writeFileAtomically(svgPath, [&](std::ostream& out) { writeSvg(out, title, panels); });
}

}  // namespace app
