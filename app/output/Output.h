// app output: the run's CSV (the interface other tools read) and JSON summary, written to
// temporary names in the output folder and renamed at the end, so a failed run leaves no file.
//
// CSV header (fixed, see README): t, x1..xn, xd1..xdn, u1..ur, then for the arm
// ee_x, ee_y, ee_x_ref, ee_y_ref, then for LP controllers lp_status, lp_iterations, lp_time_us.
// One row per sample from t = 0; numbers with 17 significant digits (round-trip exact, as %.17g);
// lp_status as the word of lp::toString.
#pragma once

#include <iosfwd>
#include <functional>
#include <string>
#include <vector>

#include "app/run/Recorder.h"
#include "app/scenarios/Scenario.h"
#include "app/output/Summary.h"

namespace app {

// Column names of the CSV for this record, in order.
std::vector<std::string> csvColumns(const Recorder& record);
// Writes header and rows. Throws std::runtime_error if the stream fails.
void writeCsv(std::ostream& out, const Recorder& record);

// Everything the JSON summary reports besides the settings.
struct RunReport {
  const ScenarioSettings* settings = nullptr;
  const RunSummary* summary = nullptr;
  const RunTiming* timing = nullptr;
  Eigen::MatrixXd lqrGain;   // mass-lqr only
  dynamics::IntegratorStats integrator;
  double csvWriteSeconds = 0.0;
  int exitCode = 0;          // the exit code the run ends with (0, or 3 after LP failures)
};
// Writes the JSON summary (one object; non-finite numbers as null). Throws std::runtime_error if
// the stream fails.
void writeJson(std::ostream& out, const RunReport& report);

// DIR/NAME.csv and DIR/NAME.json for the settings.
std::string csvPathOf(const ScenarioSettings& s);
std::string jsonPathOf(const ScenarioSettings& s);

// Creates the output folder if needed and checks that a file can be created in it (and removed
// again). Throws std::invalid_argument naming --out and the reason otherwise. Creates no file
// that outlives the call.
void prepareOutputFolder(const std::string& dir);

// Writes DIR/NAME.csv and DIR/NAME.json for a finished run. Both are written to temporary names
// (DIR/NAME.csv.tmp, DIR/NAME.json.tmp) and renamed only when both are complete; on any failure
// the temporaries are removed and std::runtime_error names the file. report.csvWriteSeconds is
// filled in by this function (the CSV is written first, so the JSON can report it).
// Writes `path` through `path.tmp` and renames it into place (used for files other than the run
// pair, e.g. the plot). On failure removes the temporary and throws std::runtime_error.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

void writeRunFiles(const ScenarioSettings& s, const Recorder& record, RunReport report);

}  // namespace app
