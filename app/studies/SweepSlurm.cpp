#include "app/studies/SweepSlurm.h"

#include <regex>
#include <sstream>
#include <stdexcept>

namespace app {

std::string shellQuoted(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
  return q + "'";
}

void checkSlurmTimeLimit(const std::string& text) {
  // minutes | minutes:seconds | hours:minutes:seconds | days-hours[:minutes[:seconds]]
  static const std::regex form(R"(\d+(:\d{1,2}){0,2}|\d+-\d{1,2}(:\d{1,2}){0,2})");
  if (!std::regex_match(text, form))
    throw std::invalid_argument("--time-limit '" + text +
                                "': expected Slurm's MINUTES, MM:SS, HH:MM:SS or D-HH[:MM[:SS]]");
}

std::string slurmBatchScript(const SlurmScriptSettings& s) {
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# lpctl parameter sweep as a Slurm job array (written by lpctl sweep --emit slurm).\n";
  std::istringstream description(s.description);
  for (std::string line; std::getline(description, line);) o << "# " << line << "\n";
  o << "# Submit: sbatch " << s.dir << "/sweep.sbatch\n"
    << "# Then:   " << s.lpctl << " sweep-merge " << s.dir << "\n"
    << "#SBATCH --job-name=" << s.jobName << "\n"
    << "#SBATCH --array=0-" << (s.tasks - 1);
  if (s.throttle > 0) o << "%" << s.throttle;
  o << "\n"
    << "#SBATCH --time=" << s.timeLimit << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << s.dir << "/logs/task-%a.out\n"
    << "#SBATCH --error=" << s.dir << "/logs/task-%a.err\n";
  if (!s.partition.empty()) o << "#SBATCH --partition=" << s.partition << "\n";
  if (!s.account.empty()) o << "#SBATCH --account=" << s.account << "\n";
  o << "exec " << shellQuoted(s.lpctl) << " sweep-task " << shellQuoted(s.dir)
    << " \"$SLURM_ARRAY_TASK_ID\"\n";
  return o.str();
}

}  // namespace app
