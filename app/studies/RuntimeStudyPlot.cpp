#include "app/studies/RuntimeStudyPlot.h"

#include <cstdlib>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "app/output/Svg.h"
#include "app/studies/SweepTable.h"

namespace app {

namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

double cellNumber(const SweepTable& t, std::size_t row, int col, const std::string& path) {
  const std::string& cell = t.rows[row][static_cast<std::size_t>(col)];
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size())
    throw std::invalid_argument("runtime study plot: " + path + ": row " + std::to_string(row + 2) + ": " +
                                t.header[static_cast<std::size_t>(col)] + " '" + cell + "' is not a number");
  return v;
}

}  // namespace

std::string runtimeStudySvg(const std::string& csvPath) {
  const SweepTable t = readSweepCsv(csvPath);
  const int cN = t.column("N"), cSolver = t.column("solver"), cWarm = t.column("warm"),
            cMedian = t.column("median_us"), cMax = t.column("max_us");
  const int cScenario = t.column("scenario"), cHorizon = t.column("horizon");
  if (cN < 0 || cSolver < 0 || cWarm < 0 || cMedian < 0 || cMax < 0)
    throw std::invalid_argument("runtime study plot: " + csvPath +
                                " lacks the columns N, solver, warm, median_us, max_us (expected runtime_study.csv)");
  // Series key: (scenario, horizon, solver, warm) in first-seen order.
  using Key = std::tuple<std::string, std::string, std::string, std::string>;
  std::vector<Key> keys;
  std::map<Key, std::size_t> index;
  std::map<std::string, std::size_t> solverColor;
  std::vector<SvgSeries> median, maximum;
  bool severalCases = false;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto cell = [&](int c) { return c < 0 ? std::string() : t.rows[r][static_cast<std::size_t>(c)]; };
    const Key k{cell(cScenario), cell(cHorizon), cell(cSolver), cell(cWarm)};
    if (!keys.empty() && (std::get<0>(k) != std::get<0>(keys.front()) || std::get<1>(k) != std::get<1>(keys.front())))
      severalCases = true;
    if (!index.count(k)) {
      index[k] = keys.size();
      keys.push_back(k);
      if (!solverColor.count(std::get<2>(k))) solverColor[std::get<2>(k)] = solverColor.size();
      const bool warm = std::get<3>(k) == "1" || std::get<3>(k) == "true" || std::get<3>(k) == "warm";
      SvgSeries s;
      s.color = kColors[solverColor[std::get<2>(k)] % 6];
      s.dashed = !warm;
      s.label = std::get<2>(k) + (warm ? " warm" : " cold");
      median.push_back(s);
      maximum.push_back(s);
    }
    const std::size_t i = index[k];
    const double n = cellNumber(t, r, cN, csvPath);
    median[i].x.push_back(n);
    median[i].y.push_back(cellNumber(t, r, cMedian, csvPath));
    maximum[i].x.push_back(n);
    maximum[i].y.push_back(cellNumber(t, r, cMax, csvPath));
  }
  if (severalCases)
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string prefix = std::get<0>(keys[i]) + " H=" + std::get<1>(keys[i]) + " ";
      median[i].label = prefix + median[i].label;
      maximum[i].label = prefix + maximum[i].label;
    }
  SvgPanel pm;
  pm.title = "Median LP solve time per sample against the LP size N";
  pm.xLabel = "LP size N (columns)";
  pm.yLabel = "time per sample (us)";
  pm.logX = pm.logY = true;
  pm.height = 360.0;
  pm.series = median;
  SvgPanel px = pm;
  px.title = "Maximum LP solve time per sample (the worst case decides real time)";
  px.series = maximum;
  std::ostringstream svg;
  writeSvg(svg, "runtime study (" + csvPath.substr(csvPath.find_last_of('/') + 1) + "): warm solid, cold dashed",
           {pm, px});
  return svg.str();
}

}  // namespace app
