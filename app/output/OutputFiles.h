// app output files: the output folder, the run's file pair and single files, written to
// temporary names in the output folder and renamed at the end, so a failed run leaves no file.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include "app/run/Recorder.h"

namespace app {

// DIR/NAME.csv and DIR/NAME.json.
std::string csvPathOf(const std::string& dir, const std::string& name);
std::string jsonPathOf(const std::string& dir, const std::string& name);

// Creates the output folder if needed and checks that a file can be created in it (and removed
// again). Throws std::invalid_argument naming --out and the reason otherwise. Creates no file
// that outlives the call.
void prepareOutputFolder(const std::string& dir);

// Writes `path` through `path.tmp` and renames it into place (used for files other than the run
// pair, e.g. the plot). On failure removes the temporary and throws std::runtime_error.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

// Writes the CSV of `record` to csvPath, then the JSON summary (writeJson, which is told how long
// the CSV took, s) to jsonPath. Both go to temporary names (PATH.tmp) and are renamed only when
// both are complete; on any failure the temporaries are removed and std::runtime_error names the
// file.
void writeRunFiles(const std::string& csvPath, const std::string& jsonPath, const Recorder& record,
                   const std::function<void(std::ostream&, double csvWriteSeconds)>& writeJson);

}  // namespace app
