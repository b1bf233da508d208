// app::SweepRow / sweepTable — one sweep point's figures, its point file, and DIR/sweep.csv.
//
// Each finished point is one file DIR/points/NNNNNN.json (written atomically, so a point file is
// complete or absent: --resume and sweep-merge trust it). sweep.csv has one row per point in grid
// order (app/studies/SweepGrid.h) and these columns (README "sweep.csv"):
//   point, <one per --vary: NAME or NAME_UNIT>,
//   x<i>_err_max_<unit>, x<i>_err_rms_<unit>   per state i = 1..n (n = the largest over the points)
//   ee_err_max_m, ee_err_rms_m                 when a point has the end effector (the arm)
//   u_max_abs_<unit>, effort_<unit>_s          max |u| over inputs and samples; sum_i sum_k |u_i| dt
//   samples_at_bound, lp_non_optimal,
//   lp_median_us, lp_max_us                    LP solve times (the only timing columns)
//   exit_code                                  the point's lpctl exit code (0, 2, 3, 4)
// Units are ASCII without spaces ("N m" -> "Nm", "rad/s" stays). A cell is empty where the point
// has no such figure (a failed point, a state beyond its n, an LQR point's LP columns). Numbers
// are the shortest text that reads back exactly (numberText), so the table depends only on the
// points' results, not on how they were run (--jobs, Slurm tasks).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "app/output/RunJson.h"
#include "app/studies/SweepGrid.h"

namespace app {

struct RunOutcome;

struct SweepRow {
  std::size_t index = 0;
  std::vector<std::string> values;  // the axis values
  int exitCode = 0;
  std::string message;              // exit codes 2 and 4
  bool hasFigures = false;          // exit codes 0 and 3
  std::vector<std::string> stateUnits;
  std::string inputUnit;
  std::vector<double> stateErrorMax, stateErrorRms;
  bool hasEndEffector = false;
  double endEffectorErrorMax = 0.0, endEffectorErrorRms = 0.0;  // m
  double maxAbsU = 0.0, effort = 0.0;  // input unit; input unit s
  int samplesAtBound = 0;
  bool hasLp = false;
  int lpNonOptimal = 0;
  double lpMedianMicros = 0.0, lpMaxMicros = 0.0;
};

// The row of point `index` with `values` from a finished run.
SweepRow sweepRow(std::size_t index, const std::vector<std::string>& values, const RunOutcome& o);

// The point file's JSON, and back (std::invalid_argument naming `source` when malformed).
Json sweepRowJson(const SweepRow& row);
SweepRow sweepRowFromJson(const Json& j, const std::string& source);

// A header and one row of cells per point.
struct SweepTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Column index of `name`, or -1.
  int column(const std::string& name) const;
};

// The columns above for `rows` (in grid order, one per point) of `grid`.
SweepTable sweepTable(const SweepGrid& grid, const std::vector<SweepRow>& rows);
// The timing columns (lp_median_us, lp_max_us): what differs between two runs of one sweep.
bool isTimingColumn(const std::string& name);

// "N m" -> "Nm", "N·m" -> "Nm": a unit as a column-name suffix.
std::string unitSuffix(const std::string& unit);
// The unit of a --vary column: an option group's generic unit made the scenario's own, from a
// point's units: "input units" -> the input's ("N"), "state units" -> the states' distinct units
// joined by ';' ("m;m/s" for the mass, "rad;rad/s" for the arm), "...^2" squared ("m^2;(m/s)^2");
// any other unit as it is.
std::string axisUnit(const std::string& unit, const std::vector<std::string>& stateUnits,
                     const std::string& inputUnit);

// CSV text of a table (comma-separated, a cell with ',' or '"' quoted), and back (throws
// std::invalid_argument naming `source`).
void writeSweepCsv(std::ostream& out, const SweepTable& table);
SweepTable readSweepCsv(const std::string& path);

}  // namespace app
