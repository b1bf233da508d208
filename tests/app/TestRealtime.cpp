// --realtime (issue 11, "A real-time loop"): a paced run takes its duration of wall time, its
// JSON reports consistent latency and deadline figures, the pacing changes nothing simulated,
// the pacer does not allocate per sample, and a process that may not lock memory or use
// SCHED_FIFO still runs, saying so.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "app/run/RealtimePacer.h"
#include "app/run/RunScenario.h"
#include "tests/app/AppAllocations.h"
#include "tests/app/TestCliSupport.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// What every realtime object must satisfy, whatever the machine's load.
void expectConsistent(const app::Json& rt, int samples, double periodMicros) {
  for (const char* key : {"clock", "period_us", "samples", "wall_time_s", "latency_unit", "latency_median_us",
                          "latency_p99_us", "latency_p999_us", "latency_max_us", "wakeup_median_us",
                          "wakeup_max_us", "deadline_misses", "deadline_miss_episodes", "worst_lateness_us", "worst_lateness_sample",
                          "memory_locked", "memory_lock_error", "scheduler", "priority", "scheduler_error"})
    EXPECT_TRUE(rt.contains(key)) << key;
  EXPECT_EQ(rt["clock"], "CLOCK_MONOTONIC");
  EXPECT_EQ(rt["samples"].get<int>(), samples);
  EXPECT_DOUBLE_EQ(rt["period_us"].get<double>(), periodMicros);
  const double median = rt["latency_median_us"], p99 = rt["latency_p99_us"], p999 = rt["latency_p999_us"],
               max = rt["latency_max_us"];
  EXPECT_GT(median, 0.0);
  EXPECT_LE(median, p99);
  EXPECT_LE(p99, p999);
  EXPECT_LE(p999, max);
  EXPECT_LE(rt["wakeup_median_us"].get<double>(), rt["wakeup_max_us"].get<double>());
  EXPECT_GE(rt["wakeup_median_us"].get<double>(), 0.0);
  const int misses = rt["deadline_misses"];
  EXPECT_GE(misses, 0);
  EXPECT_LE(misses, samples);
  EXPECT_LE(rt["deadline_miss_episodes"].get<int>(), misses);
  EXPECT_EQ(misses > 0, rt["deadline_miss_episodes"].get<int>() > 0);
  // A miss is a positive lateness: no miss <=> the worst lateness is not positive.
  EXPECT_EQ(misses == 0, rt["worst_lateness_us"].get<double>() <= 0.0) << rt.dump();
  // The last sample is ready at about K dt; it cannot be earlier than its release.
  EXPECT_GE(rt["wall_time_s"].get<double>(), (samples - 1) * periodMicros * 1e-6);
  // Locked or a reason; SCHED_FIFO or a reason.
  EXPECT_EQ(rt["memory_locked"].get<bool>(), rt["memory_lock_error"].is_null()) << rt.dump();
  EXPECT_EQ(rt["scheduler"] == "SCHED_FIFO", rt["scheduler_error"].is_null()) << rt.dump();
}

TEST(Realtime, APacedRunTakesItsDurationOfWallTimeAndReportsItsLatencies) {
  const auto start = Clock::now();
  const app::RunOutcome o = app::runScenario("mass", {{"realtime", "true"}, {"duration", "0.2"}});
  const double wall = secondsSince(start);
  ASSERT_EQ(o.exitCode, 0) << o.message;
  EXPECT_GE(wall, 0.2);
  ASSERT_TRUE(o.report.contains("realtime"));
  expectConsistent(o.report["realtime"], 201, 1000.0);
  EXPECT_GE(o.timing.loop, 0.2);  // 200 steps of 1 ms: sample 200 is released at 0.2 s
}

TEST(Realtime, PacingChangesNothingThatIsSimulated) {
  app::RunRequest keep;
  keep.keepRecord = true;
  const app::RunOutcome paced =
      app::runScenario("arm-circle", {{"realtime", "true"}, {"duration", "0.1"}}, keep);
  const app::RunOutcome unpaced = app::runScenario("arm-circle", {{"duration", "0.1"}}, keep);
  ASSERT_EQ(paced.exitCode, 0) << paced.message;
  ASSERT_EQ(unpaced.exitCode, 0) << unpaced.message;
  EXPECT_TRUE(paced.record->state() == unpaced.record->state());
  EXPECT_TRUE(paced.record->input() == unpaced.record->input());
  EXPECT_TRUE(paced.record->extras() == unpaced.record->extras());
  EXPECT_FALSE(unpaced.report.contains("realtime"));
  EXPECT_FALSE(unpaced.realtime.has_value());
  // Apart from the realtime object and the timings, the JSON is the same.
  app::Json a = paced.report, b = unpaced.report;
  a.erase("realtime");
  for (app::Json* j : {&a, &b}) {
    j->erase("run_time_s");
    j->erase("run_time_per_sample_us");
    (*j)["lp"].erase("solve_time_median_us");
    (*j)["lp"].erase("solve_time_p99_us");
    (*j)["lp"].erase("solve_time_max_us");
    (*j)["lp"].erase("solve_time_mean_us");
    (*j)["lp"].erase("warm_max_us");
    (*j)["lp"].erase("warm_max_sample");
    (*j)["lp"].erase("warm_max_iterations");
    (*j)["lp"].erase("warm_max_over_median");
  }
  EXPECT_EQ(a, b);
}

TEST(Realtime, ThePacerAllocatesNothingPerSample) {
  constexpr int kSamples = 200;
  app::RealtimePacer pacer(1e-4, kSamples);
  pacer.prepare();
  pacer.waitForRelease(0);  // starts the clock
  pacer.inputReady(0);
  const long before = lpctl_test::appAllocations();
  for (int k = 1; k < kSamples; ++k) {
    pacer.waitForRelease(k);
    pacer.inputReady(k);
  }
  const long during = lpctl_test::appAllocations() - before;
  pacer.finish();
  EXPECT_EQ(during, 0);
  const auto* counted = new std::string(100, 'x');  // the counter does count
  EXPECT_GT(lpctl_test::appAllocations() - before, 0);
  delete counted;
  const app::RealtimeReport r = pacer.report();
  EXPECT_EQ(r.samples, kSamples);
  EXPECT_GE(r.wallSeconds, (kSamples - 1) * 1e-4);
  EXPECT_LE(r.deadlineMisses, kSamples);
}

TEST(Realtime, ALateSampleDoesNotShiftTheLaterDeadlines) {
  // Sample 3 takes 5 periods: it and the samples that catch up after it miss, and then the loop
  // is back on its absolute deadlines, so the run ends at about its length, not 4 periods later.
  // A shared machine may stall any run for longer than that (measured: ~100 ms stalls a few times
  // a minute, README "Real-time loop"), so up to three attempts, the figures from one that ran
  // without such a stall.
  constexpr double kDt = 2e-3;
  constexpr int kSamples = 40;
  const double shifted = (kSamples - 1 + 4) * kDt;  // where relative sleeps would end
  double wall = 0.0;
  app::RealtimeReport r;
  for (int attempt = 0; attempt < 3; ++attempt) {
    app::RealtimePacer pacer(kDt, kSamples);
    pacer.prepare();
    const auto start = Clock::now();
    for (int k = 0; k < kSamples; ++k) {
      pacer.waitForRelease(k);
      if (k == 3) {
        const auto busy = Clock::now();
        while (secondsSince(busy) < 5 * kDt) {
        }
      }
      pacer.inputReady(k);
    }
    wall = secondsSince(start);
    pacer.finish();
    r = pacer.report();
    if (wall < (kSamples - 1 + 1) * kDt) break;
  }
  EXPECT_GE(wall, (kSamples - 1) * kDt);
  EXPECT_LT(wall, shifted) << "the later samples caught up";
  EXPECT_GE(r.deadlineMisses, 4);  // 3 .. 6 at least (sample 7 is due at 8 dt)
  EXPECT_GE(r.missEpisodes, 1);
  EXPECT_LE(r.missEpisodes, r.deadlineMisses - 3) << "samples 3..6 are one episode";
  EXPECT_EQ(r.worstLatenessSample, 3);
  EXPECT_GE(r.worstLatenessMicros, 4 * kDt * 1e6 - 1.0);  // ready at >= 3 dt + 5 dt, due at 4 dt
  EXPECT_GE(r.latencyMaxMicros, 5 * kDt * 1e6 - 1.0);
  EXPECT_GE(r.wakeupMaxMicros, 3 * kDt * 1e6);  // sample 4 woke when sample 3 was done
}

TEST(Realtime, WithoutPermissionTheRunGoesOnAndSaysWhy) {
  if (!std::filesystem::exists("/usr/bin/setpriv"))
    GTEST_SKIP() << "setpriv (util-linux) is not installed: cannot drop CAP_IPC_LOCK and CAP_SYS_NICE";
  const auto dir = lpctl_test::freshTempPath("realtime-unprivileged");
  std::filesystem::create_directories(dir);
  // No capabilities at all and no real-time priority or lockable memory by rlimit.
  const std::string command = "prlimit --memlock=0 --rtprio=0 setpriv --inh-caps=-all --bounding-set=-all " +
                              lpctl_test::lpctlBinary() + " mass --realtime --duration 0.05 --out " +
                              dir.string() + " >" + (dir / "out.txt").string() + " 2>" +
                              (dir / "err.txt").string();
  const int status = std::system(command.c_str());
  const std::string err = lpctl_test::readFile(dir / "err.txt");
  if (err.find("setpriv:") != std::string::npos || err.find("prlimit:") != std::string::npos)
    GTEST_SKIP() << "cannot drop privileges here: " << err;
  ASSERT_EQ(WEXITSTATUS(status), 0) << err;
  EXPECT_NE(err.find("lpctl: --realtime: memory not locked (mlockall: "), std::string::npos) << err;
  EXPECT_NE(err.find("lpctl: --realtime: scheduler stays SCHED_OTHER (SCHED_FIFO priority 80: "), std::string::npos)
      << err;
  const app::Json j = app::Json::parse(lpctl_test::readFile(dir / "mass.json"));
  const app::Json& rt = j["realtime"];
  expectConsistent(rt, 51, 1000.0);
  EXPECT_FALSE(rt["memory_locked"].get<bool>());
  EXPECT_EQ(rt["scheduler"], "SCHED_OTHER");
  EXPECT_EQ(rt["priority"], 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
