// app::slurmBatchScript — the Slurm job-array script `lpctl sweep ... --emit slurm DIR` writes as
// DIR/sweep.sbatch. Task INDEX of the array runs `lpctl sweep-task DIR INDEX` (points
// INDEX*chunk .. INDEX*chunk+chunk-1 of the grid in DIR/sweep-grid.json) and writes their rows to
// DIR/points/ and its output to DIR/logs/task-INDEX.out|err; `lpctl sweep-merge DIR` then makes
// DIR/sweep.csv. Everything is absolute paths, so the script can be submitted from anywhere
// (`sbatch DIR/sweep.sbatch`) on a cluster whose nodes see DIR and the lpctl binary.
#pragma once

#include <cstddef>
#include <string>

namespace app {

struct SlurmScriptSettings {
  std::string lpctl;        // absolute path of the lpctl binary
  std::string dir;          // absolute sweep folder
  std::string jobName;      // --job-name
  std::size_t tasks = 1;    // array tasks: --array=0-(tasks-1)
  std::size_t throttle = 0; // at most this many tasks at once (%P); 0 = no limit
  std::string timeLimit;    // per task, Slurm's format (minutes, MM:SS, HH:MM:SS, D-HH:MM)
  std::string partition;    // "" = the cluster's default
  std::string account;      // "" = the user's default
  std::string description;  // comment lines: the sweep's command (scenario, options, axes)
};

// The script's text (bash, #SBATCH lines, then exec of sweep-task).
std::string slurmBatchScript(const SlurmScriptSettings& s);

// Single-quotes `word` for bash ('it'"'"'s').
std::string shellQuoted(const std::string& word);

// Checks a --time-limit text in Slurm's forms: MINUTES, MM:SS, HH:MM:SS, D-HH, D-HH:MM,
// D-HH:MM:SS, with at most kMaxLeadingDigits digits before the first separator
// (std::invalid_argument naming --time-limit).
constexpr std::size_t kMaxLeadingDigits = 9;
void checkSlurmTimeLimit(const std::string& text);

// Checks a --partition or --account value (named `option`): 1..128 of [A-Za-z0-9_.,-], so it
// cannot break out of its #SBATCH line (std::invalid_argument naming --option).
void checkSlurmName(const std::string& option, const std::string& text);

}  // namespace app
