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

struct SvgPanel {
  std::string title;
  std::string xLabel, yLabel;
  std::vector<SvgSeries> series;
  bool equalAspect = false;  // same scale on both axes (paths in the plane)
  // Logarithmic y axis: ticks and labels at the decades 10^k that cover the positive data, light
  // grid lines at 2..9 × 10^k; points with y <= 0 (no logarithm) break the polyline.
  bool logY = false;
  double height = 260.0;     // px, plot area plus margins
  SvgHeatMap heatMap;        // non-empty values: this panel is a heat map (series ignored)
};

// Ticks covering [lo, hi] with about `target` steps of 1, 2 or 5 × 10^k. For lo == hi the range
// is widened first. Non-finite input gives an empty list.
std::vector<double> niceTicks(double lo, double hi, int target = 6);

// Exponents k of the decades 10^k of a log axis over the positive values [lo, hi]: from
// floor(log10 lo) to ceil(log10 hi), at least two. Non-finite or non-positive input gives an
// empty list.
std::vector<int> decadeExponents(double lo, double hi);
// Tick label of 10^k: plain decimal for −3 <= k <= 5 ("0.001", "1", "100000"), else "1e<k>".
std::string decadeLabel(int k);

// Writes a complete SVG document (width px wide, panels stacked). Non-finite points break the
// polyline. Throws std::invalid_argument if a series has x and y of different lengths.
void writeSvg(std::ostream& out, const std::string& title, const std::vector<SvgPanel>& panels,
              double width = 900.0);

}  // namespace app
