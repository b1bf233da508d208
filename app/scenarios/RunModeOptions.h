// The run-mode option group of every simulation scenario: how the loop runs and what it shows
// while it runs, not what it simulates (so nothing of it is in the JSON's `parameters`).
//
//   --realtime   pace the loop against the wall clock, one sample per dt, and measure it
//                (app/run/RealtimePacer.h; the JSON's `realtime` object)             off
//   --quiet      no progress bar on standard error (app/output/ProgressBar.h)         off
#pragma once

#include <vector>

#include "app/cli/Options.h"

namespace app {

struct RunMode {
  bool realtime = false;
  bool quiet = false;
};

std::vector<OptionSpec> runModeOptions();
RunMode runMode(const OptionValues& values);

// The --quiet option of the commands that are not scenarios (runtime-study, sweep).
OptionSpec quietOption();

}  // namespace app
