#include "app/studies/SweepSlurm.h"

#include <sstream>
#include <stdexcept>

namespace app {

std::string shellQuoted(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\"'\"'") : std::string(1, c);
  return q + "'";
}

namespace {

// Advances `i` over 1..maxDigits decimal digits of `t`; false when there is none.
bool skipDigits(const std::string& t, std::size_t& i, std::size_t maxDigits) {
  const std::size_t start = i;
  while (i < t.size() && i - start < maxDigits && t[i] >= '0' && t[i] <= '9') ++i;
  return i > start;
}

// Advances over up to `count` groups ":D" or ":DD"; false on a ':' without digits.
bool skipColonGroups(const std::string& t, std::size_t& i, int count) {
  for (int g = 0; g < count && i < t.size() && t[i] == ':'; ++g)
    if (!skipDigits(t, ++i, 2)) return false;
  return true;
}

}  // namespace

void checkSlurmTimeLimit(const std::string& text) {
  // minutes[:seconds] | hours:minutes:seconds | days-hours[:minutes[:seconds]], read by hand (a
  // std::regex recurses once per character, so a long text could overflow the stack).
  std::size_t i = 0;
  bool ok = skipDigits(text, i, kMaxLeadingDigits);
  if (ok && i < text.size() && text[i] == '-') ok = skipDigits(text, ++i, 2);
  ok = ok && skipColonGroups(text, i, 2) && i == text.size();
  if (!ok)
    throw std::invalid_argument("--time-limit '" + text.substr(0, 40) + (text.size() > 40 ? "..." : "") +
                                "': expected Slurm's MINUTES, MM:SS, HH:MM:SS or D-HH[:MM[:SS]] (at most " +
                                std::to_string(kMaxLeadingDigits) + " leading digits)");
}

void checkSlurmName(const std::string& option, const std::string& text) {
  const bool ok = !text.empty() && text.size() <= 128 &&
                  text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.,-") ==
                      std::string::npos;
  if (!ok)
    throw std::invalid_argument("--" + option + " '" + text.substr(0, 40) + (text.size() > 40 ? "..." : "") +
                                "': expected 1 to 128 letters, digits, '_', '.', ',' or '-' (it becomes an "
                                "#SBATCH line of the script)");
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
