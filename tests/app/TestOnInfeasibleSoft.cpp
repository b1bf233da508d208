// --on-infeasible soft (README "Exit codes", app/control/SoftFallbackController.h): at a sample
// whose hard-bounded LP is infeasible the input of the same LP with L1-penalised state bounds is
// applied, the sample is logged and counted (CSV lp_soft_fallback, JSON
// lp.soft_fallback_samples), and the run is not an LP failure.
#include <algorithm>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "TestCsv.h"
#include "app/cli/ExitCodes.h"

namespace fs = std::filesystem;
using lpctl_test::readRunCsv;
using lpctl_test::runLpctl;

namespace {

double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// The mass starts on its reference at x1 = 0 moving at 5 m/s: the bound x1 <= 0.05 m is
// violated from about sample 10 on whatever the input (|u| <= 10 N cannot stop it in time), so
// the hard LP is infeasible once its prediction reaches there.
const std::vector<std::string> kUnreachableBound{"mass", "--horizon", "20", "--xmax", "0.05,50",
                                                 "--duration", "1"};

std::vector<std::string> with(std::vector<std::string> args, std::initializer_list<std::string> more) {
  args.insert(args.end(), more);
  return args;
}

}  // namespace

TEST(OnInfeasibleSoft, AppliesTheSoftLpsInputWhereTheHardLpIsInfeasible) {
  const fs::path dir = lpctl_test::freshTempPath("soft");
  const auto soft = runLpctl(with(kUnreachableBound, {"--on-infeasible", "soft", "--out", dir.string(), "--name", "soft"}));
  const auto hold = runLpctl(with(kUnreachableBound, {"--out", dir.string(), "--name", "hold"}));
  EXPECT_EQ(hold.code, app::kExitLpFailure) << hold.err;
  ASSERT_EQ(soft.code, app::kExitOk) << soft.err;
  EXPECT_NE(soft.err.find("LP infeasible at sample"), std::string::npos) << soft.err;
  EXPECT_NE(soft.err.find("applied the soft-bounded LP's input (--on-infeasible soft)"), std::string::npos) << soft.err;

  const lpctl_test::Csv s = readRunCsv(dir / "soft.csv"), h = readRunCsv(dir / "hold.csv");
  ASSERT_EQ(s.rows(), 1001u);
  const std::vector<double>& fellBack = s["lp_soft_fallback"];
  const double fallbacks = std::accumulate(fellBack.begin(), fellBack.end(), 0.0);
  EXPECT_GT(fallbacks, 100.0);
  // At 5 m/s the bound is 10 samples away, inside the horizon of 20: infeasible from sample 0.
  EXPECT_EQ(fellBack.front(), 1.0);
  for (const std::string& status : s.lpStatus) EXPECT_EQ(status, "optimal");
  // hold coasts at u = 0 from the first infeasible sample on; soft brakes at the input bound and
  // turns back, so the bound is left by far less.
  EXPECT_GT(maxOf(h["x1"]), 4.0);
  EXPECT_LT(maxOf(s["x1"]), 0.5 * maxOf(h["x1"]));
  EXPECT_NEAR(*std::min_element(s["u1"].begin(), s["u1"].end()), -10.0, 1e-9);

  const nlohmann::json j = lpctl_test::readJson(dir / "soft.json");
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_EQ(j["parameters"]["on_infeasible"], "soft");
  EXPECT_GT(j["parameters"]["soft_fallback_weight"].get<double>(), 1.0);
  EXPECT_EQ(j["lp"]["soft_fallback_samples"].get<double>(), fallbacks);
  EXPECT_EQ(j["lp"]["non_optimal"], 0);
  EXPECT_FALSE(lpctl_test::readJson(dir / "hold.json")["lp"].contains("soft_fallback_samples"));
  fs::remove_all(dir);
}

TEST(OnInfeasibleSoft, TheOneStepLpFallsBackToo) {
  // The report's one-step LP (no horizon option): its position prediction x1 + dt x2 does not
  // depend on u, so the soft LP cannot lower that violation; it must still give an optimal input
  // at every sample (the hard LP has none) and track the velocity, where hold coasts.
  const fs::path dir = lpctl_test::freshTempPath("soft1");
  const auto r = runLpctl({"mass", "--xmax", "0.05,50", "--duration", "1", "--on-infeasible", "soft", "--out", dir.string()});
  ASSERT_EQ(r.code, app::kExitOk) << r.err;
  const lpctl_test::Csv s = readRunCsv(dir / "mass.csv");
  EXPECT_GT(std::accumulate(s["lp_soft_fallback"].begin(), s["lp_soft_fallback"].end(), 0.0), 900.0);
  EXPECT_EQ(s["lp_soft_fallback"].front(), 0.0);  // x1 + dt x2 = 0.005 m at sample 0: feasible
  for (const std::string& status : s.lpStatus) EXPECT_EQ(status, "optimal");
  EXPECT_FALSE(lpctl_test::readJson(dir / "mass.json")["parameters"].contains("horizon"));  // still the one-step LP
  fs::remove_all(dir);
}

TEST(OnInfeasibleSoft, AFeasibleRunIsTheHoldRunPlusAZeroColumn) {
  const fs::path dir = lpctl_test::freshTempPath("soft-feasible");
  const std::vector<std::string> base{"arm-wall", "--duration", "0.5", "--out", dir.string()};
  ASSERT_EQ(runLpctl(with(base, {"--name", "hold"})).code, app::kExitOk);
  const auto r = runLpctl(with(base, {"--name", "soft", "--on-infeasible", "soft"}));
  ASSERT_EQ(r.code, app::kExitOk) << r.err;
  EXPECT_EQ(r.err.find("soft-bounded"), std::string::npos) << r.err;
  const lpctl_test::Csv s = readRunCsv(dir / "soft.csv"), h = readRunCsv(dir / "hold.csv");
  std::vector<std::string> names = s.names;
  names.erase(std::find(names.begin(), names.end(), "lp_soft_fallback"));
  EXPECT_EQ(names, h.names);
  for (const std::string& name : h.names) {
    if (name == "lp_time_us" || name == "lp_status") continue;
    EXPECT_EQ(s[name], h[name]) << name;
  }
  EXPECT_EQ(s.lpStatus, h.lpStatus);
  for (double v : s["lp_soft_fallback"]) EXPECT_EQ(v, 0.0);
  fs::remove_all(dir);
}
