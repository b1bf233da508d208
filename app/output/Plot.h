// app::plotCsvToSvg / app::plotRun — the figure of one run (`lpctl plot`, and `--plot` on every
// simulation scenario): drawn from the run's CSV (the columns of app/output/CsvColumns.h) and the
// JSON summary beside it (NAME.json, when it is there), as an SVG, and for --plot also as a PNG
// rendered from that same SVG by librsvg (app/output/Png.h). Panels:
//   - x1 against xd1, with x1's state bounds where they are finite (and near the data; Svg.h);
//   - the tracking error x1 − xd1;
//   - with three or more states: the errors x_i − xd_i of the (up to four) worst-tracked states,
//     by max |x_i − xd_i| (the chain's error sits near the top of the chain, not in x1);
//   - the inputs u1..ur with the input bounds ±umax where finite (umax < 1e20);
//   - for the arm: the end-effector path against the circle (equal axes), with the wall y = wall_y
//     of arm-wall, and the end-effector position error;
//   - for LP runs: the solve time per sample on a logarithmic axis (times span 1 us .. 1 ms).
// The title names the file, the scenario and its key parameters (u_max, weights or the LQR's Q and
// R, horizon, solver, formulation, reference alignment); the y labels carry the units.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace app {

// Columns of a run's CSV that the plot reads (others are skipped without parsing).
struct TrajectoryColumns {
  std::vector<double> t, x1, xd1;
  std::vector<std::vector<double>> x, xd;      // every state x_i and reference xd_i (x[0] = x1)
  std::vector<std::vector<double>> u;          // per input
  std::vector<double> eeX, eeY, eeXRef, eeYRef;  // end-effector columns (empty without)
  std::vector<double> eeZ, eeZRef;                // robots' heights (empty without)
  std::vector<double> wallY;                    // arm-wall's wall_y (empty without)
  std::vector<double> lpTimeMicros;             // lp_time_us (empty without)
  int lpNonOptimal = -1;  // rows whose lp_status is not "optimal" (-1: no lp_status column)
};

// What the run's JSON summary beside the CSV (NAME.json) says about the figure, if it is there
// and readable; empty otherwise (the CSV itself carries no units or parameters).
struct RunInfo {
  std::vector<std::string> stateUnits;     // per state
  std::string input;                       // the input's unit
  double umax = std::numeric_limits<double>::infinity();  // infinite: no input bound
  std::vector<double> xMin, xMax;          // per state; null in the JSON (infinite) -> -inf / +inf
  std::string scenario, parameters;        // the scenario's name and the title's parameter line
  int exitCode = -1;                       // the run's exit_code (-1: not in the JSON)
  long samplesPlanned = -1;                // parameters.samples, K + 1 (-1: not in the JSON)
};
// Throws std::invalid_argument naming the path when NAME.json is there but is not a regular file
// (a folder): the command then exits 2 before it writes anything.
RunInfo runInfoBeside(const std::string& csvPath);

// Reads the CSV at `path`. Throws std::invalid_argument naming the file and line when it cannot
// be read (also a folder, or a device, which never ends: /dev/zero; a pipe is read), lacks the columns t, x1, xd1, u1, or has a malformed number, a short row, a row with
// more cells than the header, or a non-finite number (nan, inf) in a column other than u1..ur
// (lpctl writes t, x, x_d, the end effector, wall_y and lp_time_us finite; u may be non-finite
// in a diverging run's last row).
TrajectoryColumns readTrajectoryCsv(const std::string& path);

// The SVG document of the run at csvPath (and NAME.json beside it, if readable). Throws as
// readTrajectoryCsv.
std::string runFigureSvg(const std::string& csvPath);

// Reads csvPath and writes svgPath (through a temporary name). Throws std::invalid_argument on a
// bad CSV and std::runtime_error when the SVG cannot be written.
void plotCsvToSvg(const std::string& csvPath, const std::string& svgPath);

// The SVG of csvPath at svgPath and its PNG (librsvg) at pngPath, each written atomically
// (app/output/OutputFiles.h); the SVG is written only after the PNG rendered, so a failure leaves
// neither new file. Throws as plotCsvToSvg, and std::runtime_error when librsvg fails.
void plotRun(const std::string& csvPath, const std::string& svgPath, const std::string& pngPath);

// The figure's path beside a run's file: PATH with a trailing ".csv" or ".svg" replaced by
// `extension` (".svg", ".png"), or with `extension` appended.
std::string figurePathOf(const std::string& csvPath, const std::string& extension);

}  // namespace app
