// app::plotCsvToSvg — `lpctl plot`: draws a run's CSV (the columns of app/output/CsvColumns.h) as
// an SVG: x1 against xd1, the tracking error x1 − xd1, the inputs u1..ur, and when the CSV has
// the end-effector columns (the arm) the end-effector path against the circle (equal axes) and
// its position error; when it has lp_time_us (LP runs) the solve time per sample, on a
// logarithmic axis with labelled decades (times span 1 us .. 1 ms). The y labels carry the units
// of x1 and u from the run's JSON summary beside the CSV (NAME.json) when it is there.
#pragma once

#include <string>
#include <vector>

namespace app {

// Columns of a run's CSV that the plot reads (others are skipped without parsing).
struct TrajectoryColumns {
  std::vector<double> t, x1, xd1;
  std::vector<std::vector<double>> u;          // per input
  std::vector<double> eeX, eeY, eeXRef, eeYRef;  // end-effector columns (empty without)
  std::vector<double> lpTimeMicros;             // lp_time_us (empty without)
};

// Reads the CSV at `path`. Throws std::invalid_argument naming the file and line when it cannot
// be read, lacks the columns t, x1, xd1, u1, or has a malformed number or a short row.
TrajectoryColumns readTrajectoryCsv(const std::string& path);

// Reads csvPath and writes svgPath (through a temporary name). Throws std::invalid_argument on a
// bad CSV and std::runtime_error when the SVG cannot be written.
void plotCsvToSvg(const std::string& csvPath, const std::string& svgPath);

}  // namespace app
