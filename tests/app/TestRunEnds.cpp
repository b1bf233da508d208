// How a run ends early (app/run/ClosedLoop.h, README "Exit codes"): a failing plant step (exit 4),
// --on-infeasible stop (exit 3), SIGINT/SIGTERM (130/143, through the real binary). Each keeps
// the samples recorded up to its end in CSV and JSON, the JSON says how it ended, and no
// temporary stays behind.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/cli/ExitCodes.h"
#include "app/run/ClosedLoop.h"
#include "app/run/RunScenario.h"
#include "dynamics/PointMass.h"
#include "trajectories/Sinusoid.h"

namespace fs = std::filesystem;
using lpctl_test::countTemporaries;
using lpctl_test::freshTempPath;
using lpctl_test::readFile;
using lpctl_test::readJson;
using lpctl_test::runLpctl;

namespace {

// A point mass whose step from sample `failAt` throws, as an integrator failure does.
class FailingMass : public dynamics::PointMass {
 public:
  explicit FailingMass(long failAt) : failAt_(failAt) {}
  void step(const Eigen::VectorXd& u) override {
    if (sampleIndex() == failAt_) throw std::runtime_error("mass: sample " + std::to_string(failAt_) + ": fake failure");
    PointMass::step(u);
  }

 private:
  long failAt_;
};

// u = 0.5 + k with an LP status: `failStatus` at sample `failAt`; sets *raise at sample
// `raiseAt`; throws at sample `throwAt`.
class ScriptedController : public app::Controller {
 public:
  ScriptedController(int failAt, int raiseAt, volatile std::sig_atomic_t* raise)
      : failAt_(failAt), raiseAt_(raiseAt), raise_(raise) {}
  std::string name() const override { return "scripted"; }
  app::ControlStats control(const app::ControlInput&, Eigen::VectorXd* u) override {
    if (k_ == throwAt) throw std::invalid_argument("lp::Simplex: row R0 bounds [1e+21, inf] invalid");
    u->setConstant(0.5 + k_);
    app::ControlStats s;
    s.hasLp = true;
    s.status = k_ == failAt_ ? failStatus : lp::Status::kOptimal;
    if (k_ == raiseAt_ && raise_ != nullptr) *raise_ = SIGTERM;
    ++k_;
    return s;
  }
  lp::Status failStatus = lp::Status::kInfeasible;
  int throwAt = -1;

 private:
  int k_ = 0, failAt_, raiseAt_;
  volatile std::sig_atomic_t* raise_;
};

struct Loop {
  FailingMass plant;
  trajectories::SinusoidStack reference{trajectories::Sinusoid(5.0, 1.0), 2};
  ScriptedController controller;
  volatile std::sig_atomic_t stop = 0;
  Loop(long plantFailsAt, int lpFailsAt, int stopAt) : plant(plantFailsAt), controller(lpFailsAt, stopAt, &stop) {}
  app::RunResult run(app::LpFailurePolicy policy, int samples = 20) {
    app::ClosedLoopParts parts;
    parts.plant = &plant;
    parts.reference = &reference;
    parts.controller = &controller;
    parts.recordsLp = true;
    parts.onLpFailure = policy;
    parts.stopRequest = &stop;
    std::ostringstream log;
    return app::runClosedLoop(parts, 1e-3, samples, log);
  }
};


}  // namespace

TEST(RunEnds, AFailingPlantStepKeepsTheSamplesUpToIt) {
  Loop loop(5, -1, -1);
  const app::RunResult r = loop.run(app::LpFailurePolicy::kHold);
  EXPECT_EQ(r.end, app::RunEnd::kFailed);
  EXPECT_EQ(r.endSample, 5);
  EXPECT_DOUBLE_EQ(r.endTime, 0.005);
  EXPECT_NE(r.endMessage.find("sample 5"), std::string::npos) << r.endMessage;
  ASSERT_EQ(r.record->numSamples(), 6);  // samples 0..5: sample 5's state is good, its step failed
  EXPECT_EQ(r.record->input()(0, 5), 5.5);
  EXPECT_EQ(r.record->lpStatus().size(), 6u);
}

TEST(RunEnds, AThrowingControllerEndsTheRunKeepingThatSampleWithTheHeldInput) {
  // E.g. a state of 1e21 whose LP row bound the solvers refuse: before, the exception reached
  // runScenario's catch and every sample was lost.
  Loop loop(-1, -1, -1);
  loop.controller.throwAt = 4;
  const app::RunResult r = loop.run(app::LpFailurePolicy::kHold);
  EXPECT_EQ(r.end, app::RunEnd::kFailed);
  EXPECT_EQ(r.endSample, 4);
  EXPECT_EQ(r.endMessage, "the controller failed at sample 4 (t = 0.004 s): lp::Simplex: row R0 bounds [1e+21, inf] invalid");
  ASSERT_EQ(r.record->numSamples(), 5);
  EXPECT_EQ(r.record->input()(0, 4), 3.5);  // sample 3's input, held
  EXPECT_EQ(r.record->lpStatus()[4], lp::Status::kNumericalFailure);
  EXPECT_EQ(r.failedLps, 0);  // not an LP status: the run failed (exit 4)
  EXPECT_EQ(loop.plant.sampleIndex(), 4);  // not stepped from sample 4
}

TEST(RunEnds, AnLpOnItsTimeBoundEndsTheRunAsFailedWhateverThePolicy) {
  for (app::LpFailurePolicy policy : {app::LpFailurePolicy::kHold, app::LpFailurePolicy::kSoft}) {
    Loop loop(-1, 6, -1);
    loop.controller.failStatus = lp::Status::kTimeLimit;
    const app::RunResult r = loop.run(policy);
    EXPECT_EQ(r.end, app::RunEnd::kFailed);
    EXPECT_EQ(r.endSample, 6);
    EXPECT_NE(r.endMessage.find("the LP at sample 6 (t = 0.006 s) reached no optimum within its time limit"),
              std::string::npos) << r.endMessage;
    EXPECT_NE(r.endMessage.find("--lp-time-limit"), std::string::npos) << r.endMessage;
    ASSERT_EQ(r.record->numSamples(), 7);
    EXPECT_EQ(r.record->input()(0, 6), 5.5);  // held
  }
}

TEST(RunEnds, ASolveCutShortByTheStopRequestEndsTheRunInterrupted) {
  for (int at : {6, 19}) {  // 19: the last sample, which is otherwise never cut short
    Loop loop(-1, at, at);
    loop.controller.failStatus = lp::Status::kInterrupted;
    const app::RunResult r = loop.run(app::LpFailurePolicy::kHold);
    EXPECT_EQ(r.end, app::RunEnd::kInterrupted) << at;
    EXPECT_EQ(r.signal, SIGTERM);
    EXPECT_EQ(r.endSample, at);
    EXPECT_EQ(r.failedLps, 0) << "an interrupted solve is not an LP failure";
    ASSERT_EQ(r.record->numSamples(), at + 1);
    EXPECT_EQ(r.record->input()(0, at), 0.5 + at - 1);  // held
    EXPECT_EQ(r.record->lpStatus()[at], lp::Status::kInterrupted);
  }
}

TEST(RunEnds, AStopRequestAlsoEndsTheLpSolveInProgress) {
  // The flag given to the prepared run reaches the horizon controller's LP: set before the run,
  // sample 0's solve ends before its first pivot (a cold chain --order 1000 --horizon 200 LP
  // otherwise ran for minutes after SIGTERM).
  std::unique_ptr<app::PreparedScenario> p =
      app::prepareScenario("chain", {{"order", "50"}, {"horizon", "20"}, {"duration", "0.01"}});
  volatile std::sig_atomic_t flag = SIGTERM;
  p->stopWhen(&flag);
  std::ostringstream log;
  const app::RunResult r = p->run(log, nullptr);
  EXPECT_EQ(r.end, app::RunEnd::kInterrupted);
  EXPECT_EQ(r.endSample, 0);
  ASSERT_EQ(r.record->numSamples(), 1);
  EXPECT_EQ(r.record->lpStatus()[0], lp::Status::kInterrupted);
  EXPECT_EQ(r.record->lpIterations()[0], 0);
}

TEST(RunEnds, AStateBeyondTheLpBoundLimitIsExit4KeepingTheSample) {
  const fs::path dir = freshTempPath("state-beyond-lp-limit");
  const lpctl_test::CliRun r = runLpctl({"mass", "--x0", "0,1e21", "--duration", "0.01", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_NE(r.err.find("run failed: the controller failed at sample 0 (t = 0 s): "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the files hold samples 0..0"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("000000000000000000000000"), std::string::npos) << "a %f-printed bound: " << r.err;
  ASSERT_EQ(lpctl_test::readCsv(dir / "mass.csv").size(), 2u);
  const nlohmann::json j = readJson(dir / "mass.json");
  EXPECT_EQ(j["exit_code"], 4);
  EXPECT_EQ(j["failed"], true);
  fs::remove_all(dir);
}

TEST(RunEnds, AnLpPastLpTimeLimitIsExit4NamingTheSample) {
  const fs::path dir = freshTempPath("lp-time-limit");
  // 1e-9 s: already over when sample 0's solve first reads the clock (before its first pivot).
  const lpctl_test::CliRun r =
      runLpctl({"mass", "--lp-time-limit", "1e-9", "--duration", "0.01", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  EXPECT_NE(r.err.find("the LP at sample 0 (t = 0 s) reached no optimum within its time limit"), std::string::npos)
      << r.err;
  ASSERT_EQ(lpctl_test::readCsv(dir / "mass.csv").size(), 2u);
  EXPECT_EQ(readJson(dir / "mass.json")["parameters"]["lp_time_limit_s"], 1e-9);
  fs::remove_all(dir);
}

TEST(RunEnds, StopPolicyEndsAtTheFirstFailedLpHoldGoesOn) {
  Loop hold(-1, 3, -1);
  app::RunResult r = hold.run(app::LpFailurePolicy::kHold);
  EXPECT_EQ(r.end, app::RunEnd::kCompleted);
  EXPECT_EQ(r.record->numSamples(), 20);
  EXPECT_EQ(r.failedLps, 1);
  EXPECT_EQ(r.record->input()(0, 3), 2.5);  // held: sample 2's input

  Loop stop(-1, 3, -1);
  r = stop.run(app::LpFailurePolicy::kStop);
  EXPECT_EQ(r.end, app::RunEnd::kStoppedOnLpFailure);
  EXPECT_EQ(r.endSample, 3);
  ASSERT_EQ(r.record->numSamples(), 4);  // the failed sample is the last row
  EXPECT_EQ(r.record->lpStatus()[3], lp::Status::kInfeasible);
  EXPECT_EQ(r.record->input()(0, 3), 2.5);
}

TEST(RunEnds, AStopRequestEndsAfterTheSampleInProgress) {
  Loop loop(-1, -1, 7);
  const app::RunResult r = loop.run(app::LpFailurePolicy::kHold);
  EXPECT_EQ(r.end, app::RunEnd::kInterrupted);
  EXPECT_EQ(r.signal, SIGTERM);
  EXPECT_EQ(r.endSample, 7);
  EXPECT_EQ(r.record->numSamples(), 8);
  EXPECT_EQ(loop.plant.sampleIndex(), 7);  // sample 7 recorded, not stepped
}

TEST(RunEnds, IntegratorFailureIsExit4WithTheCsvUpToIt) {
  const fs::path dir = freshTempPath("integrator-failure");
  const lpctl_test::CliRun r = runLpctl({"arm-circle", "--period", "1e-6", "--duration", "0.003", "--out", dir.string(),
                                            // past the circle's torque check (~1e13 N·m needed)
                                            "--umax", "1e20"});
  EXPECT_EQ(r.code, app::kExitRunFailure) << r.err;
  // The failure is the last line of stderr, one line (the LP of sample 0 is reported before it).
  const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  EXPECT_NE(last.find("run failed: arm: sample 0"), std::string::npos) << r.err;
  EXPECT_NE(last.find("the files hold samples 0..0"), std::string::npos) << r.err;
  const auto rows = lpctl_test::readCsv(dir / "arm-circle.csv");
  ASSERT_EQ(rows.size(), 2u);  // header and sample 0, the last good one
  const nlohmann::json j = readJson(dir / "arm-circle.json");
  EXPECT_EQ(j["exit_code"], 4);
  EXPECT_EQ(j["failed"], true);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["samples_recorded"], 1);
  EXPECT_EQ(j["end"]["reason"], "failed");
  EXPECT_EQ(j["end"]["last_sample"], 0);
  EXPECT_NE(j["end"]["message"].get<std::string>().find("sample 0"), std::string::npos) << j["end"];
  EXPECT_EQ(j["parameters"]["samples"], 4);  // what was asked for
  EXPECT_EQ(countTemporaries(dir), 0);
  fs::remove_all(dir);
}

TEST(RunEnds, OnInfeasibleStopIsExit3WithTheCsvUpToTheFailedSample) {
  const fs::path dir = freshTempPath("stop");
  // The position bound 0.05 m is unreachable from x(0) = 0 with x2 = 5 m/s.
  lpctl_test::CliRun r = runLpctl({"mass", "--xmax", "0.05,50", "--duration", "1", "--on-infeasible", "stop", "--out", dir.string()});
  EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
  EXPECT_NE(r.err.find("--on-infeasible stop"), std::string::npos) << r.err;
  const nlohmann::json j = readJson(dir / "mass.json");
  const long rows = static_cast<long>(lpctl_test::readCsv(dir / "mass.csv").size()) - 1;
  EXPECT_EQ(j["samples_recorded"], rows);
  EXPECT_LT(rows, 1001);
  EXPECT_EQ(j["end"]["reason"], "stopped_on_lp_failure");
  EXPECT_EQ(j["end"]["last_sample"], rows - 1);
  EXPECT_EQ(j["lp"]["non_optimal"], 1);
  EXPECT_EQ(j["parameters"]["on_infeasible"], "stop");
  EXPECT_EQ(j["exit_code"], 3);
  // hold (default) runs through, as before.
  r = runLpctl({"mass", "--xmax", "0.05,50", "--duration", "1", "--out", dir.string(), "--name", "hold"});
  EXPECT_EQ(r.code, app::kExitLpFailure) << r.err;
  EXPECT_EQ(readJson(dir / "hold.json")["samples_recorded"], 1001);
  EXPECT_EQ(readJson(dir / "hold.json")["end"]["reason"], "completed");
  fs::remove_all(dir);
}

// The real binary, signalled while it runs the loop: exit 128 + signal, both files complete up
// to the sample it was in, "interrupted": true.
TEST(RunEnds, SigintAndSigtermFinishTheSampleAndWriteCompleteFiles) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = freshTempPath("signal");
    fs::create_directories(dir);
    const fs::path out = dir / "out";
    // ~2e6 samples: seconds of loop, far longer than the 0.3 s before the signal. A signal
    // before the binary has installed its handlers (a slow start: a loaded machine, the
    // sanitizer build) meets the default action: then again, waiting twice as long (to 4.8 s).
    int code = 0;
    for (int waitMs = 300;; waitMs *= 2) {
      fs::remove_all(out);
      const pid_t pid = lpctl_test::spawnLpctl({"mass", "--duration", "2000", "--out", out.string()}, dir / "stdout", dir / "stderr");
      ASSERT_GT(pid, 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(waitMs));
      ::kill(pid, sig);
      code = lpctl_test::waitForExit(pid);
      if (code != 1000 + sig || waitMs >= 4800) break;
    }
    const std::string err = readFile(dir / "stderr");
    EXPECT_EQ(code, 128 + sig) << err;
    EXPECT_NE(err.find(sig == SIGINT ? "SIGINT" : "SIGTERM"), std::string::npos) << err;
    const nlohmann::json j = readJson(out / "mass.json");
    const auto rows = lpctl_test::readCsv(out / "mass.csv");
    ASSERT_GE(rows.size(), 2u);
    for (const auto& row : rows) ASSERT_EQ(row.size(), rows.front().size());
    EXPECT_EQ(j["interrupted"], true);
    EXPECT_EQ(j["exit_code"], 128 + sig);
    EXPECT_EQ(j["samples_recorded"], static_cast<long>(rows.size()) - 1);
    EXPECT_LT(j["samples_recorded"].get<long>(), 2000001);
    EXPECT_EQ(j["end"]["signal"], sig == SIGINT ? "SIGINT" : "SIGTERM");
    EXPECT_EQ(j["end"]["last_sample"], j["samples_recorded"].get<long>() - 1);
    EXPECT_EQ(countTemporaries(out), 0);
    fs::remove_all(dir);
  }
}

// Signals at many moments of a run with a short loop and a long file write (chain n = 1000:
// ~20 MB of CSV): whatever the moment, no temporary stays and the pair is consistent. A signal
// during the loop ends it (143, "interrupted"); one after the loop, while the files are written,
// lets the write finish (0, complete files): that case must occur, it is the file-write window.
TEST(RunEnds, ASignalAtAnyMomentLeavesNoTemporary) {
  const fs::path dir = freshTempPath("signal-write");
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  const std::vector<std::string> args{"chain", "--order", "1000", "--duration", "0.5", "--out", out.string()};
  const auto lines = [](const fs::path& p) {
    const std::string text = readFile(p);
    return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
  };
  // One undisturbed run gives the time scale of this machine now.
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(lpctl_test::waitForExit(lpctl_test::spawnLpctl(args, dir / "stdout", dir / "stderr")), 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int interrupted = 0, completed = 0, outside = 0;
  const auto signalAfter = [&](double seconds) {
    fs::remove_all(out);
    const pid_t pid = lpctl_test::spawnLpctl(args, dir / "stdout", dir / "stderr");
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    ::kill(pid, SIGTERM);
    const int code = lpctl_test::waitForExit(pid);
    EXPECT_EQ(countTemporaries(out), 0) << "signal after " << seconds << " s";
    if (code == 143) {
      ++interrupted;
      const nlohmann::json j = readJson(out / "chain.json");
      EXPECT_EQ(j["interrupted"], true);
      EXPECT_EQ(j["samples_recorded"], lines(out / "chain.csv") - 1);
    } else if (code == 0) {
      ++completed;
      EXPECT_EQ(readJson(out / "chain.json")["samples_recorded"], 501);
      EXPECT_EQ(lines(out / "chain.csv"), 502);
    } else {
      // The default action: before the handlers were installed (no files) or after they were
      // restored (files complete by then).
      ++outside;
      EXPECT_EQ(code, 1000 + SIGTERM);
      EXPECT_TRUE(!fs::exists(out / "chain.json") || readJson(out / "chain.json")["samples_recorded"] == 501);
    }
  };
  constexpr int kMoments = 24;
  for (int i = 0; i < kMoments; ++i) signalAfter(wall * i / kMoments);
  // The write is the last part of the run; where it is a small part (the sanitizer build's loop
  // is slower), the even moments may all miss it: then moments closer together at the end.
  for (int i = 0; i < 2 * kMoments && completed == 0; ++i) signalAfter(wall * (0.6 + 0.45 * i / (2 * kMoments)));
  std::cout << "run " << wall << " s; signals: " << interrupted << " in the loop, " << completed
            << " while writing, " << outside << " outside the handlers\n";
  EXPECT_GT(completed, 0) << "no signal landed in the file write";
  fs::remove_all(dir);
}
