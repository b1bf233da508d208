// Issue 14, app side of the bound policy (lp/tracking/TrackingLp.h): --umax beyond
// lp::kMaxFiniteInputBound (1e6) but below lp::kInfiniteBound (1e20) is rejected up front (exit 2
// naming --umax, no output folder); from 1e20 on it means no input bound, so an inactive huge bound
// gives exactly the u of an inactive small one, in every solver and formulation. The issue's
// commands: `lpctl mass --duration 0.05 --umax 1e300 --formulation standard` applied u = 0 N
// (in-house, GLPK; GLPK compact too) instead of |u| up to 0.2474 N; --solver clp aborted from 1e101 on and
// applied u = 1e50 N at --umax 1e50.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "TestCliSupport.h"
#include "app/cli/ExitCodes.h"
#include "app/run/Recorder.h"
#include "app/run/RunScenario.h"

namespace fs = std::filesystem;

namespace {

// u(k) of `lpctl mass --duration 0.05 --umax UMAX --formulation F --solver S`, in memory.
Eigen::MatrixXd massInputs(const std::string& umax, const std::string& formulation,
                           const std::string& solver) {
  app::RunRequest request;
  request.keepRecord = true;
  const app::RunOutcome o = app::runScenario(
      "mass", {{"duration", "0.05"}, {"umax", umax}, {"formulation", formulation}, {"solver", solver}},
      request);
  EXPECT_EQ(o.exitCode, app::kExitOk) << umax << " " << formulation << " " << solver << ": " << o.message;
  if (!o.record) return {};
  return o.record->input();
}

}  // namespace

TEST(InputBoundPolicy, HugeUmaxActsLikeAnInactiveBoundInEverySolverAndForm) {
  for (const char* formulation : {"standard", "compact"}) {
    for (const char* solver : {"simplex", "glpk", "clp"}) {
      SCOPED_TRACE(std::string(formulation) + " " + solver);
      const Eigen::MatrixXd reference = massInputs("10", formulation, solver);
      ASSERT_EQ(reference.cols(), 51);
      EXPECT_NEAR(reference.cwiseAbs().maxCoeff(), 0.2474, 5e-5);  // the issue's |u|, N (t = 0.05 s)
      for (const char* umax : {"1e20", "1e50", "1e101", "1e300"}) {
        const Eigen::MatrixXd u = massInputs(umax, formulation, solver);
        ASSERT_EQ(u.cols(), reference.cols()) << umax;
        // The bound is inactive at --umax 10 already: the LP is the same, so is u (to the LP's
        // tolerance; before, u was 0 N or 1e50 N here).
        EXPECT_LE((u - reference).cwiseAbs().maxCoeff(), 1e-9) << "--umax " << umax;
      }
    }
  }
}

TEST(InputBoundPolicy, UmaxBetweenTheFiniteLimitAndInfinityIsExitCode2NamingTheOption) {
  const fs::path out = lpctl_test::freshTempPath("umax-policy");
  for (const char* umax : {"1.000001e6", "1e7", "1e12", "1e16", "9.99e19"}) {
    for (const char* solver : {"simplex", "clp"}) {
      const lpctl_test::CliRun r = lpctl_test::runLpctl(
          {"mass", "--duration", "0.05", "--umax", umax, "--solver", solver, "--out", out.string()});
      EXPECT_EQ(r.code, app::kExitBadInput) << umax << " " << solver << ": " << r.err;
      EXPECT_NE(r.err.find("--umax"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find("1e+06"), std::string::npos) << r.err;  // names the limit
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_FALSE(fs::exists(out)) << umax;
    }
  }
  // The limits themselves are accepted: 1e6 is a finite bound, 1e20 none.
  for (const char* umax : {"1e6", "1e20"}) {
    const lpctl_test::CliRun r =
        lpctl_test::runLpctl({"mass", "--duration", "0.01", "--umax", umax, "--out", out.string()});
    EXPECT_EQ(r.code, app::kExitOk) << umax << ": " << r.err;
  }
  fs::remove_all(out);
}

TEST(InputBoundPolicy, RuntimeStudyUmaxFollowsTheSamePolicy) {
  const fs::path out = lpctl_test::freshTempPath("umax-study");
  const lpctl_test::CliRun bad = lpctl_test::runLpctl(
      {"runtime-study", "--umax", "1e12", "--orders", "1", "--samples", "5", "--out", out.string()});
  EXPECT_EQ(bad.code, app::kExitBadInput) << bad.err;
  EXPECT_NE(bad.err.find("--umax"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out));
}
