// The scenario registry and runScenario(): every registered scenario documents its options (the
// help shows each default the run uses), runs briefly in-process without writing files, and
// reports bad option text as exit code 2 naming the option; a sweep can list the numeric options.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TestCliSupport.h"
#include "app/cli/ExitCodes.h"
#include "app/run/RunScenario.h"
#include "app/scenarios/ControllerOptions.h"
#include "app/scenarios/Registry.h"

namespace fs = std::filesystem;

TEST(ScenarioRegistry, ListsTheScenariosInHelpOrder) {
  EXPECT_EQ(app::scenarioNames(), "mass, mass-lqr, chain, arm-circle, mass-offset, arm-offset, arm-wall, chain-long, robot, ur5-circle, "
            "cartpole-balance");
  for (const app::ScenarioDescriptor& s : app::scenarios()) {
    EXPECT_EQ(app::findScenario(s.name), &s);
    EXPECT_FALSE(s.summary.empty()) << s.name;
    EXPECT_NE(s.controller, nullptr) << s.name;
  }
  EXPECT_EQ(app::findScenario("juggle"), nullptr);
}

TEST(ScenarioRegistry, EveryScenarioRunsAndDocumentsItsOptions) {
  for (const app::ScenarioDescriptor& s : app::scenarios()) {
    const std::vector<app::OptionSpec> options = app::scenarioOptions(s);
    std::set<std::string> names;
    for (const app::OptionSpec& o : options) EXPECT_TRUE(names.insert(o.name).second) << s.name << " --" << o.name;
    for (const char* group : {"dt", "duration", "umax", "accuracy", "out", "name"})
      EXPECT_EQ(names.count(group), 1u) << s.name << " --" << group;

    // The help lists every option, with the default the run uses.
    const lpctl_test::CliRun help = lpctl_test::runLpctl({s.name, "--help"});
    ASSERT_EQ(help.code, 0) << s.name;
    for (const app::OptionSpec& o : options) {
      EXPECT_NE(help.out.find("--" + o.name + " "), std::string::npos) << s.name << " --" << o.name;
      if (!o.defaultText.empty()) {
        EXPECT_NE(help.out.find("--" + o.name + " " + o.valueName + " (=" + o.defaultText + ")"),
                  std::string::npos)
            << s.name << " --" << o.name << "\n" << help.out;
      }
    }

    // In-process, 20 samples, no files: the outcome carries the summary and the report.
    const fs::path out = lpctl_test::freshTempPath("registry");
    app::RunRequest request;
    request.keepRecord = true;
    // `robot` has no model of its own (--urdf is required): the UR5 shipped in models/, in
    // ur5-circle's posture (from its default posture 0 the sample-0 LP hits the pivot limit:
    // RobotDefaults.Ur5HoldsItsDefaultPostureFromRest).
    app::OptionMap given{{"duration", "0.019"}, {"out", out.string()}};
    if (s.name == "robot") {
      given["urdf"] = "models/ur5.urdf";
      given["posture"] = "0,-1.5708,1.5708,-1.5708,-1.5708,0";
    }
    app::OptionMap withOrder = given;
    withOrder["order"] = "3";
    const app::RunOutcome o = app::runScenario(s.name, withOrder, request);
    if (o.exitCode == app::kExitBadInput && s.name != "chain" && s.name != "chain-long") {
      // Only the chain has --order: the others reject it, naming it.
      EXPECT_NE(o.message.find("--order"), std::string::npos) << o.message;
      const app::RunOutcome plain = app::runScenario(s.name, given, request);
      ASSERT_EQ(plain.exitCode, app::kExitOk) << s.name << ": " << plain.message;
      EXPECT_EQ(plain.summary.numSamples, 20);
      EXPECT_EQ(plain.report["scenario"], s.name);
      EXPECT_EQ(plain.report["name"], s.name);  // --name defaults to the scenario's name
      EXPECT_EQ(plain.report["parameters"]["samples"], 20);
      ASSERT_NE(plain.record, nullptr);
      EXPECT_EQ(plain.record->numSamples(), 20);
      EXPECT_EQ(plain.report["controller"], s.controller->kind());
      EXPECT_EQ(plain.report.contains("lp"), s.controller->solvesLp()) << s.name;
    } else {
      ASSERT_EQ(o.exitCode, app::kExitOk) << s.name << ": " << o.message;
      EXPECT_EQ(o.report["parameters"]["order"], 3);
      EXPECT_EQ(o.summary.stateError.size(), 3u);
    }
    EXPECT_FALSE(fs::exists(out)) << s.name << ": no files unless asked";
  }
}

TEST(ScenarioRegistry, ASweepListsNumericOptionsWithUnitsAndDefaults) {
  const app::ScenarioDescriptor* arm = app::findScenario("arm-circle");
  ASSERT_NE(arm, nullptr);
  std::map<std::string, app::OptionSpec> numeric;
  for (const app::OptionSpec& o : app::scenarioOptions(*arm))
    if (o.kind == app::OptionKind::kNumber || o.kind == app::OptionKind::kInteger ||
        o.kind == app::OptionKind::kNumberList)
      numeric.emplace(o.name, o);
  EXPECT_EQ(numeric.at("umax").defaultText, "50");
  EXPECT_EQ(numeric.at("umax").unit, "N m");
  EXPECT_EQ(numeric.at("dt").unit, "s");
  EXPECT_EQ(numeric.at("radius").defaultText, "0.5");
  EXPECT_EQ(numeric.at("weights").kind, app::OptionKind::kNumberList);
  EXPECT_EQ(numeric.at("weights").defaultText, "10,10,1,1");
  EXPECT_EQ(numeric.count("formulation"), 0u);

  // One point of a sweep over --umax: the summary without files.
  const app::RunOutcome tight = app::runScenario("mass", {{"umax", "4.5"}, {"duration", "2"}});
  ASSERT_EQ(tight.exitCode, app::kExitOk) << tight.message;
  EXPECT_GT(tight.summary.samplesAtInputBound, 0);
  EXPECT_LE(tight.summary.maxAbsU, 4.5);
  EXPECT_TRUE(tight.summary.hasLp);
  EXPECT_EQ(tight.summary.lpNonOptimal, 0);
  EXPECT_GT(tight.summary.lpMaxMicros, 0.0);
  EXPECT_TRUE(tight.csvPath.empty());
}

TEST(ScenarioRegistry, BadOptionTextIsExitCode2NamingTheOption) {
  const fs::path out = lpctl_test::freshTempPath("registry-bad");
  app::RunRequest files;
  files.writeFiles = true;
  const std::vector<std::pair<app::OptionMap, std::string>> cases = {
      {{{"dt", "fast"}}, "--dt"},
      {{{"dt", "0"}}, "--dt"},
      {{{"speed", "3"}}, "--speed"},
      {{{"weights", "1,2,3"}}, "--weights"},
      {{{"formulation", "dense"}}, "--formulation"},
  };
  for (auto [options, needle] : cases) {
    options["out"] = out.string();
    const app::RunOutcome o = app::runScenario("mass", options, files);
    EXPECT_EQ(o.exitCode, app::kExitBadInput) << needle;
    EXPECT_NE(o.message.find(needle), std::string::npos) << o.message;
    EXPECT_FALSE(fs::exists(out)) << needle;
  }
  const app::RunOutcome unknown = app::runScenario("juggle", {});
  EXPECT_EQ(unknown.exitCode, app::kExitBadInput);
  EXPECT_NE(unknown.message.find("juggle"), std::string::npos);
}
