// app::RealtimePacer — `--realtime`: paces a closed loop against the wall clock and measures it.
//
// Sample k is released at T0 + k·dt on CLOCK_MONOTONIC (T0 = the moment sample 0 is asked for);
// the loop sleeps until then with clock_nanosleep(TIMER_ABSTIME), so the deadlines are absolute
// and a late sample does not shift the later ones (after an overrun the loop runs without sleeping
// until it has caught up; no sample is skipped). Per sample k it records (ns, preallocated):
//   wake_k   when the loop woke for sample k,
//   ready_k  when u(k) was ready (after the controller; the record and the plant step follow).
// From them (RealtimeReport, µs):
//   latency  = ready_k − wake_k                  compute latency: reference, model, controller
//   wakeup   = wake_k − release_k                how late the loop started the sample (the OS's
//                                                wake-up delay, or the previous sample's overrun)
//   lateness = ready_k − (release_k + dt)        u(k) is due by the next release (implicit deadline
//                                                = period); > 0 is a deadline miss. The worst
//                                                lateness is negative when no deadline was missed
//                                                (then −worst lateness is the smallest slack).
//
// prepare() locks the process's memory (mlockall(MCL_CURRENT | MCL_FUTURE), process-wide and
// counted, so parallel paced runs in one process share it) and puts the calling thread in
// SCHED_FIFO at kRealtimePriority (or the RLIMIT_RTPRIO limit if lower) when permitted, and sets
// the thread's timer slack to 1 ns (it would delay a SCHED_OTHER wake-up by ~50 us); what it
// could not do is said in RealtimeReport (memoryLockError, schedulerError) and in the notes, and
// never fails the run. finish() (also the destructor) restores the thread's scheduler and drops
// the lock. waitForRelease() and inputReady() do not allocate (the loop's allocation contract).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace app {

// SCHED_FIFO priority asked for (1..99): above ordinary real-time helpers, below the kernel's
// threaded interrupts on PREEMPT_RT (50 there is the default; 80 is the usual application level).
inline constexpr int kRealtimePriority = 80;

struct RealtimeReport {
  double periodMicros = 0.0;   // dt, µs
  int samples = 0;             // samples paced (all, or up to an early end)
  double wallSeconds = 0.0;    // T0 to the last sample's ready time, s
  // Compute latency (wake -> u ready), µs, nearest rank.
  double latencyMedianMicros = 0.0, latencyP99Micros = 0.0, latencyP999Micros = 0.0,
         latencyMaxMicros = 0.0;
  // Wake-up delay (release -> wake), µs.
  double wakeupMedianMicros = 0.0, wakeupMaxMicros = 0.0;
  int deadlineMisses = 0;           // samples with lateness > 0
  int missEpisodes = 0;             // runs of consecutive missed samples (one stall = one run)
  double worstLatenessMicros = 0.0; // max lateness, µs (negative: no miss)
  int worstLatenessSample = -1;     // the sample of the worst lateness
  bool memoryLocked = false;
  std::string memoryLockError;      // why not ("" when locked)
  std::string scheduler = "SCHED_OTHER";  // what the loop ran under
  int priority = 0;
  std::string schedulerError;       // why not SCHED_FIFO ("" when it got it)
};

class RealtimePacer {
 public:
  // Room for numSamples samples of dt seconds (allocated here, not in the loop).
  RealtimePacer(double dt, int numSamples);
  ~RealtimePacer();
  RealtimePacer(const RealtimePacer&) = delete;
  RealtimePacer& operator=(const RealtimePacer&) = delete;

  // Memory lock and scheduler (see above). Returns one line per thing that was not permitted
  // ("memory not locked (mlockall: ...)"), empty when both were set up.
  std::vector<std::string> prepare();
  // Sleeps until sample k's release (k = 0 starts the clock: T0 = now) and records the wake-up.
  // Samples are asked for in order 0, 1, 2, ...; a k beyond numSamples is not recorded.
  void waitForRelease(int k);
  // u(k) is ready: records it.
  void inputReady(int k);
  // Restores the scheduler and drops this pacer's share of the memory lock (idempotent).
  void finish();
  // The measurements of the samples paced so far and what prepare() set up.
  RealtimeReport report() const;

 private:
  std::int64_t releaseNs(int k) const;  // release_k − T0
  double dtNs_;
  std::vector<std::int64_t> wakeNs_, readyNs_;  // − T0
  std::int64_t startNs_ = 0;  // T0 on CLOCK_MONOTONIC
  int samples_ = 0;
  bool prepared_ = false, lockHeld_ = false, schedulerChanged_ = false;
  int oldPolicy_ = 0, oldPriority_ = 0;
  long oldTimerSlackNs_ = 0;  // > 0: restore it
  RealtimeReport setup_;  // memory and scheduler fields
};

}  // namespace app
