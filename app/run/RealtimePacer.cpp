#include "app/run/RealtimePacer.h"

#include <pthread.h>
#include <sys/prctl.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "app/output/Summary.h"

// AddressSanitizer's runtime replaces mlockall with a no-op that returns 0, so a sanitizer build
// must not believe it (gcc defines __SANITIZE_ADDRESS__, clang answers __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define LPCTL_MLOCK_IS_A_NO_OP 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LPCTL_MLOCK_IS_A_NO_OP 1
#endif
#endif

namespace app {

namespace {

std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

void sleepUntilNs(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1000000000);
  ts.tv_nsec = static_cast<long>(ns % 1000000000);
  // A signal handler (SIGINT: the run stops after this sample) interrupts the sleep; the
  // deadline is absolute, so sleeping again keeps it.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

// The process-wide memory lock, shared by the pacers of parallel runs (a sweep's threads).
struct MemoryLock {
  std::mutex mutex;
  int users = 0;
  bool locked = false;
  std::string error;
};
MemoryLock& memoryLock() {
  static MemoryLock lock;
  return lock;
}

[[maybe_unused]] std::string lockFailure(int err) {  // unused where mlockall is a no-op
  std::string why = std::string("mlockall: ") + std::strerror(err);
  rlimit limit{};
  if (err == ENOMEM || err == EPERM) {
    if (getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      why += "; RLIMIT_MEMLOCK is " + std::to_string(limit.rlim_cur / 1024) +
             " KiB: raise it (ulimit -l unlimited) or grant CAP_IPC_LOCK";
  }
  return why;
}

// Touches `bytes` of stack now, so that the loop's deeper calls find it mapped (and locked).
void prefaultStack() {
  constexpr std::size_t bytes = 256 * 1024;
  unsigned char stack[bytes];
  volatile unsigned char* page = stack;  // volatile: the writes are not optimised away
  for (std::size_t i = 0; i < bytes; i += 4096) page[i] = 0;
}

const char* policyName(int policy) {
  switch (policy) {
    case SCHED_OTHER: return "SCHED_OTHER";
    case SCHED_FIFO: return "SCHED_FIFO";
    case SCHED_RR: return "SCHED_RR";
#ifdef SCHED_BATCH
    case SCHED_BATCH: return "SCHED_BATCH";
#endif
#ifdef SCHED_IDLE
    case SCHED_IDLE: return "SCHED_IDLE";
#endif
  }
  return "other";
}

double micros(std::int64_t ns) { return static_cast<double>(ns) * 1e-3; }

}  // namespace

RealtimePacer::RealtimePacer(double dt, int numSamples)
    : dtNs_(dt * 1e9), wakeNs_(static_cast<std::size_t>(std::max(numSamples, 0)), 0),
      readyNs_(wakeNs_.size(), 0) {
  if (!(dt > 0.0)) throw std::invalid_argument("RealtimePacer: dt must be > 0");
}

RealtimePacer::~RealtimePacer() { finish(); }

std::vector<std::string> RealtimePacer::prepare() {
  if (prepared_) throw std::logic_error("RealtimePacer::prepare: called twice");
  prepared_ = true;
  std::vector<std::string> notes;
  {
    MemoryLock& m = memoryLock();
    std::lock_guard<std::mutex> guard(m.mutex);
    if (m.users == 0) {
#ifdef LPCTL_MLOCK_IS_A_NO_OP
      m.locked = false;
      m.error = "mlockall: does nothing in an AddressSanitizer build";
#else
      m.locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
      m.error = m.locked ? "" : lockFailure(errno);
#endif
    }
    ++m.users;
    lockHeld_ = true;
    setup_.memoryLocked = m.locked;
    setup_.memoryLockError = m.error;
  }
  if (!setup_.memoryLocked) notes.push_back("memory not locked (" + setup_.memoryLockError + ")");
  prefaultStack();

  // Timer slack (50 us by default) delays every wake-up of a SCHED_OTHER thread; SCHED_FIFO
  // ignores it. 1 ns: wake at the release.
  oldTimerSlackNs_ = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  if (oldTimerSlackNs_ > 0) prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);

  sched_param old{};
  pthread_getschedparam(pthread_self(), &oldPolicy_, &old);
  oldPriority_ = old.sched_priority;
  int priority = kRealtimePriority;
  sched_param wanted{};
  wanted.sched_priority = priority;
  int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &wanted);
  rlimit rtprio{};
  if (rc == EPERM && getrlimit(RLIMIT_RTPRIO, &rtprio) == 0 && rtprio.rlim_cur >= 1 &&
      rtprio.rlim_cur < static_cast<rlim_t>(priority)) {
    priority = static_cast<int>(rtprio.rlim_cur);  // the highest the process may ask for
    wanted.sched_priority = priority;
    rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &wanted);
  }
  if (rc == 0) {
    schedulerChanged_ = true;
    setup_.scheduler = "SCHED_FIFO";
    setup_.priority = priority;
  } else {
    setup_.scheduler = policyName(oldPolicy_);
    setup_.priority = oldPriority_;
    setup_.schedulerError = "SCHED_FIFO priority " + std::to_string(priority) + ": " + std::strerror(rc) +
                            (rc == EPERM ? "; needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least 1 (ulimit -r)" : "");
    notes.push_back("scheduler stays " + setup_.scheduler + " (" + setup_.schedulerError + ")");
  }
  return notes;
}

std::int64_t RealtimePacer::releaseNs(int k) const {
  return static_cast<std::int64_t>(std::llround(static_cast<double>(k) * dtNs_));
}

void RealtimePacer::waitForRelease(int k) {
  if (k == 0) startNs_ = monotonicNs();
  if (k < 0 || k >= static_cast<int>(wakeNs_.size())) return;
  const std::int64_t release = startNs_ + releaseNs(k);
  if (monotonicNs() < release) sleepUntilNs(release);
  wakeNs_[k] = monotonicNs() - startNs_;
}

void RealtimePacer::inputReady(int k) {
  if (k < 0 || k >= static_cast<int>(readyNs_.size())) return;
  readyNs_[k] = monotonicNs() - startNs_;
  samples_ = k + 1;
}

void RealtimePacer::finish() {
  if (oldTimerSlackNs_ > 0) {
    prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(oldTimerSlackNs_), 0, 0, 0);
    oldTimerSlackNs_ = 0;
  }
  if (schedulerChanged_) {
    sched_param old{};
    old.sched_priority = oldPriority_;
    pthread_setschedparam(pthread_self(), oldPolicy_, &old);
    schedulerChanged_ = false;
  }
  if (lockHeld_) {
    MemoryLock& m = memoryLock();
    std::lock_guard<std::mutex> guard(m.mutex);
    if (--m.users == 0 && m.locked) munlockall();
    lockHeld_ = false;
  }
}

RealtimeReport RealtimePacer::report() const {
  RealtimeReport r = setup_;
  r.periodMicros = dtNs_ * 1e-3;
  r.samples = samples_;
  if (samples_ == 0) return r;
  std::vector<double> latency(samples_), wakeup(samples_);
  r.worstLatenessMicros = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < samples_; ++k) {
    latency[k] = micros(readyNs_[k] - wakeNs_[k]);
    wakeup[k] = micros(wakeNs_[k] - releaseNs(k));
    const double lateness = micros(readyNs_[k] - releaseNs(k + 1));
    if (lateness > 0.0) {
      ++r.deadlineMisses;
      if (k == 0 || readyNs_[k - 1] <= releaseNs(k)) ++r.missEpisodes;  // sample k − 1 was on time
    }
    if (lateness > r.worstLatenessMicros) {
      r.worstLatenessMicros = lateness;
      r.worstLatenessSample = k;
    }
  }
  r.wallSeconds = static_cast<double>(readyNs_[samples_ - 1]) * 1e-9;
  r.latencyMedianMicros = median(latency);
  r.latencyP99Micros = percentile(latency, 99.0);
  r.latencyP999Micros = percentile(latency, 99.9);
  r.latencyMaxMicros = *std::max_element(latency.begin(), latency.end());
  r.wakeupMedianMicros = median(wakeup);
  r.wakeupMaxMicros = *std::max_element(wakeup.begin(), wakeup.end());
  return r;
}

}  // namespace app
