// app::SvgFigure — a small self-made SVG writer for line plots (no plotting dependency): a figure
// of stacked panels, each with axes, "nice" ticks (1, 2, 5 × 10^k) or a logarithmic y axis with
// decade ticks, labels, a legend and polylines, or a heat map (parameter sweeps). Long series are thinned per pixel column to their min and max, so peaks survive.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace app {

struct SvgSeries {
  std::string label;
  std::string color;       // SVG colour, e.g. "#1f77b4"
  std::vector<double> x, y;
  bool dashed = false;
};

// A heat map drawn instead of series: one cell per (x, y) pair of two category axes, coloured
// by value (dark blue low .. yellow high; grey where the value is not finite), with a colour bar.
struct SvgHeatMap {
  std::vector<std::string> xLabels, yLabels;  // the cells' column and row labels
  std::vector<double> values;                 // yLabels.size() x xLabels.size(), row-major
  bool logScale = false;                      // colour by log10(value) (values <= 0: grey)
  std::string valueLabel;                     // the colour bar's label, with unit
};

// A horizontal line across a line panel at y = value: a bound (input bound, state bound, the arm's
// wall). It widens the y range to show itself when it lies within one data span of the series'
// range; farther away (a loose bound such as ±1e6 on a signal of ±5) it is left out of the plot
// and the legend says "(off the axis)". Non-finite values are never drawn nor listed.
struct SvgLevel {
  std::string label;  // legend text, e.g. "u <= 10 N"; "" = no legend entry (a pair's second line)
  double value = 0.0;
  std::string color = "#000000";
};

struct SvgPanel {
  std::string title;
  std::string xLabel, yLabel;
  std::vector<SvgSeries> series;
  bool equalAspect = false;  // same scale on both axes (paths in the plane)
  // Logarithmic y axis: ticks and labels at the decades 10^k that cover the positive data, light
  // grid lines at 2..9 × 10^k; points with y <= 0 (no logarithm) break the polyline.
  bool logY = false;
  bool logX = false;         // the same for the x axis (e.g. LP size N)
  double height = 260.0;     // px, plot area plus margins
  SvgHeatMap heatMap;        // non-empty values: this panel is a heat map (series ignored)
  std::vector<SvgLevel> levels;  // horizontal bound lines (line panels; not with logY)
};

// A line panel with its title and axis labels (the rest default).
SvgPanel linePanel(const std::string& title, const std::string& xLabel, const std::string& yLabel);

// `s` with & < > " as entities (SVG text, attribute values, HTML).
std::string escapeXml(const std::string& s);

// Ticks covering [lo, hi] with about `target` steps of 1, 2 or 5 × 10^k. For lo == hi the range
// is widened first. Non-finite input gives an empty list.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

// Exponents k of the decades 10^k of a log axis over the positive values [lo, hi]: from
// floor(log10 lo) to ceil(log10 hi), at least two. Non-finite or non-positive input gives an
// empty list.
std::vector<int> decadeExponents(double lo, double hi);
// Tick label of 10^k: plain decimal for −3 <= k <= 5 ("0.001", "1", "100000"), else "1e<k>".
std::string decadeLabel(int k);

// Writes a complete SVG document (width px wide, panels stacked); the title may have several
// lines separated by '\n' (each centred). Each series is one <polyline> element (non-finite
// points break it into several); levels are <line> elements. Throws std::invalid_argument if a series has x and y of different lengths.
void writeSvg(std::ostream& out, const std::string& title, const std::vector<SvgPanel>& panels,
              double width = 900.0);

}  // namespace app
