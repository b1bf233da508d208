#include "app/scenarios/RunModeOptions.h"

namespace app {

OptionSpec quietOption() {
  return {"quiet", OptionKind::kFlag, "", "",
          "no progress bar on standard error (drawn only when it is a terminal, for work over ~1 s)"};
}

std::vector<OptionSpec> runModeOptions() {
  OptionSpec realtime{"realtime", OptionKind::kFlag, "", "",
                      "pace the loop against the wall clock (one sample per dt, absolute deadlines) "
                      "and report latency and deadline misses in the JSON's realtime object"};
  realtime.note = "locks memory and uses SCHED_FIFO when permitted (says so on stderr when not)";
  return {realtime, quietOption()};
}

RunMode runMode(const OptionValues& values) {
  RunMode m;
  m.realtime = values.flag("realtime");
  m.quiet = values.flag("quiet");
  return m;
}

}  // namespace app
