// app::compareRuns — `lpctl compare`: several runs side by side. From each run's CSV (and the
// JSON beside it, for units and the scenario's name; app/output/Plot.h) one row of figures:
//   max and RMS of x1 − xd1, the worst-tracked state (largest max |x_i − xd_i|) with its max and
//   RMS, for the arm the end-effector error |p − p_ref| (max, RMS, m), max |u| over all inputs,
//   the effort Σ_i Σ_{k<K} |u_i(k)| dt (the last row's u is not applied; as RunSummary), the
//   samples whose LP did not end optimal (lp_status), the LP solve time median and max (µs), the
//   run's exit code (compare's own run, or the JSON's exit_code) and the samples recorded (of the
//   planned K + 1, from the JSON). The tracking errors, max |u| and effort are "nan" when the data
//   hold a NaN there (only u can: app::readTrajectoryCsv refuses a non-finite t, x, x_d).
// The figure overlays the runs per quantity: x1 (with the first run's reference), x1 − xd1, the
// worst-tracked state's error (runs with three or more states), the inputs (u2.. dashed), the
// end-effector error, and the LP solve time per sample (log axis).
// Files (compareRuns): DIR/compare.csv, DIR/compare.md, DIR/compare.svg, DIR/compare.png.
#pragma once

#include <iosfwd>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace app {

struct CompareInput {
  std::string label;    // the run's name in the table and the legend
  std::string csvPath;  // the run's CSV (its JSON beside it is optional)
  int exitCode = -1;    // the run's exit code when compare ran it (-1: the JSON's exit_code, if any)
};

struct CompareRow {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::string label, scenario;  // scenario: from the JSON ("" without)
  std::string stateUnit, worstUnit, inputUnit;  // "" when the JSON is missing
  double x1Max = 0.0, x1Rms = 0.0;
  int worstState = 0;           // 0-based
  double worstMax = 0.0, worstRms = 0.0;
  double eeMax = kNone, eeRms = kNone;       // m; NaN without the end-effector columns
  double maxAbsU = 0.0, effort = 0.0;        // input unit, input unit · s
  int nonOptimal = -1;                       // -1: no LP in the run
  double lpMedianMicros = kNone, lpMaxMicros = kNone;  // NaN: no LP
  // A failed or stopped run records fewer samples than planned; its figures cover only those.
  int exitCode = -1;          // the run's exit code (-1: unknown, a CSV without its JSON)
  long samples = 0;           // rows in the CSV
  long samplesPlanned = -1;   // the JSON's parameters.samples, K + 1 (-1: unknown)
};

// Every run's row, and the figure's SVG. Throws std::invalid_argument naming the file for a CSV
// that cannot be read (app::readTrajectoryCsv). Reads every CSV before returning anything.
struct Comparison {
  std::vector<CompareRow> rows;
  std::string svg;
};
Comparison compareRuns(const std::vector<CompareInput>& runs);

void writeCompareCsv(std::ostream& out, const std::vector<CompareRow>& rows);
void writeCompareMarkdown(std::ostream& out, const std::vector<CompareRow>& rows);
// `s` with & < > " as HTML entities.
std::string escapeHtml(const std::string& s);
// An HTML <table> of the rows (the report page).
void writeCompareHtmlTable(std::ostream& out, const std::vector<CompareRow>& rows);

// Writes DIR/compare.{csv,md,svg,png} (the folder must exist), each atomically.
void writeComparisonFiles(const Comparison& c, const std::string& dir);

// `lpctl compare` with its options as text (app/studies/CompareCommand.cpp) up to the files:
// checks, runs the --run runs (their lines to `out`, LP failures to `err`), writes the files and
// hands the comparison back in *result. Returns the exit code of an interrupted run (then nothing
// is compared); otherwise 0 when every --run run ended with 0, else 4 when one of them failed
// (exit code 4) and 3 when one ended with another non-zero code (its LPs). The CSV files' exit
// codes are shown, not counted. Throws std::invalid_argument for bad input (nothing written),
// std::runtime_error for a run or write that failed.
int runComparison(const std::map<std::string, std::string>& given, std::ostream& out, std::ostream& err,
                  Comparison* result);

}  // namespace app
