// Bad input to every command and every option (README "Exit codes", exit code 2), generated from
// the option specs themselves (app::commands(): every scenario's descriptor options, lp,
// runtime-study, sweep, sweep-task, sweep-merge, plot, compare, report) so that a new option is
// covered without a new test line:
//   - by kind: non-numbers, empty values and lists, empty list entries, non-integers, NaN and
//     overflow; by rule: 0 and negatives for positive numbers, integers just outside [min, max];
//   - per option (the table below): words outside an option's set, wrong list lengths,
//     out-of-range plant parameters, names that cannot be file names;
//   - an unknown option for every command;
// each given on the command line and in a --config file. Every case must end with exit code 2,
// nothing on stdout, one line on stderr naming the option (or the file for a positional FILE),
// and no output folder or file created.
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "TestCliSupport.h"
#include "app/cli/Command.h"
#include "app/cli/ExitCodes.h"
#include "app/scenarios/Registry.h"

namespace fs = std::filesystem;
using app::OptionKind;
using app::OptionSpec;

namespace {

const std::string kRobotBad = std::string(LPCTL_TEST_DATA_DIR) + "/robot/bad/";

struct BadValue {
  std::string value;
  std::string why;
};

// Values every option of this kind and rule must refuse.
std::vector<BadValue> badValuesOf(const OptionSpec& s) {
  std::vector<BadValue> v;
  switch (s.kind) {
    case OptionKind::kNumber:
      v = {{"abc", "not a number"}, {"", "empty"}, {"nan", "NaN"}, {"1e999", "overflow"}, {"1,2", "a list"}};
      if (s.rule != app::NumberRule::kAny) v.push_back({"-1", "negative"});
      if (s.rule == app::NumberRule::kPositive) v.push_back({"0", "zero"});
      break;
    case OptionKind::kInteger:
      v = {{"2.5", "not an integer"}, {"x", "not a number"}, {"", "empty"}, {"1e3", "exponent"}};
      if (s.min != std::numeric_limits<long>::min()) v.push_back({std::to_string(s.min - 1), "below min"});
      if (s.max != std::numeric_limits<long>::max()) v.push_back({std::to_string(s.max + 1), "above max"});
      break;
    case OptionKind::kNumberList:
      v = {{"", "empty list"}, {"1,,2", "empty entry"}, {"1,x", "not a number"}, {",", "only a comma"}, {"nan", "NaN"}};
      break;
    case OptionKind::kIntegerList:
      v = {{"", "empty list"}, {"1,,2", "empty entry"}, {"1,x", "not a number"}, {"2.5", "not an integer"}};
      break;
    case OptionKind::kTextList:
      v = {{"", "empty list"}, {"a,,b", "empty entry"}};
      break;
    case OptionKind::kText:
    case OptionKind::kFlag:
      break;  // the per-option table
  }
  return v;
}

// Bad values only some options refuse: command -> option -> values ("*" = every command that
// has the option).
const std::map<std::string, std::map<std::string, std::vector<BadValue>>>& perOptionTable() {
  static const std::map<std::string, std::map<std::string, std::vector<BadValue>>> table{
      {"*",
       {{"formulation", {{"sparse", "unknown form"}, {"", "empty"}}},
        {"solver", {{"cplex", "unknown solver"}, {"", "empty"}}},
        {"solvers", {{"simplex,cplex", "unknown solver"}}},
        {"reference-at", {{"k+2", "not k or k+1"}, {"", "empty"}}},
        {"on-infeasible", {{"maybe", "not a policy"}, {"Soft", "words are lower case"}}},
        {"elbow", {{"up", "not positive or negative"}}},
        {"name", {{"a/b", "not a plain name"}, {"", "empty"}, {"..", "not a plain name"}, {std::string(250, 'n'), "too long"},
                  {"a\nb", "a newline (was a file compare could not be given)"}, {"a\tb", "a tab"}}},
        {"weights", {{"1,2,3,4,5,6,7", "wrong length"}, {"1,-1", "negative entry"}, {"1e13", "above 1e12"}}},
        {"input-weight", {{"1e13", "above 1e12"}}},
        {"rate-weight", {{"1e13", "above 1e12"}}},
        {"soft-state-bounds", {{"1e16", "above 1e15"}}},
        {"lp-time-limit", {{"2e6", "above 1e6 s"}}},
        {"xmin", {{"1,2,3,4,5,6,7", "wrong length"}, {"inf", "+inf lower bound"}}},
        {"xmax", {{"1,2,3,4,5,6,7", "wrong length"}, {"-inf", "-inf upper bound"}}},
        {"lqr-q", {{"1,2,3,4,5,6,7", "wrong length"}}},
        {"terminal-weight", {{"1,2,3,4,5,6,7", "wrong length"}, {"1e13", "above 1e12"}}},
        {"x0", {{"1,2,3,4,5,6,7", "wrong length"}, {"inf", "not finite"}}},
        {"x0-offset", {{"1,2,3,4,5,6,7", "wrong length"}}},
        {"discretization", {{"exact", "not euler or zoh"}, {"", "empty"}}},
        {"scenario", {{"juggle", "unknown scenario"}}},
        {"center", {{"1", "one number"}, {"1,2,3", "three numbers"}}},
        {"mass", {{"1e101", "above 1e100"}, {"1e-101", "below 1e-100"}}},
        {"l1", {{"1e308", "above 1e100"}}},
        {"l2", {{"1e-300", "below 1e-100"}}},
        {"m1", {{"1e101", "above 1e100"}}},
        {"m2", {{"1e101", "above 1e100"}}},
        {"accuracy", {{"1e-30", "below 1e-15"}}},
        {"no-clip", {{"maybe", "not a switch value"}}},
        {"out", {{"", "empty"}}},
        {"plot", {{"maybe", "not a switch value"}}},
        {"png", {{"maybe", "not a switch value"}}},
        {"quick", {{"maybe", "not a switch value"}}},
        {"disturbance", {{"wind:1", "unknown kind"}, {"const", "no value"}, {"const:1,2,3,4,5,6,7", "wrong length"},
                         {"sin:1", "one field for sin"}, {"random:-1", "negative STD"}, {"const:nan", "not a number"},
                         {"", "empty"}}},
        {"measure", {{"velocities", "not full or positions"}, {"", "empty"}}},
        {"estimator", {{"luenberger", "not none or kalman"}, {"", "empty"}}},
        {"seed", {{"-1", "negative"}}},
        {"kalman-r", {{"0", "zero"}, {"1e101", "above 1e100"}}},
        {"kalman-q", {{"1e-300", "below 1e-100"}}},
        {"kalman-qd", {{"1e300", "above 1e100"}}},
        {"noise-std", {{"1e300", "its square overflows"}, {"1e-60", "its square below 1e-100"}}},
        // The robots (issue 19): files under tests/data/robot/bad/ are named by their path.
        {"urdf", {{kRobotBad + "not-xml.urdf", "not XML"}, {kRobotBad + "unknown-joint-type.urdf", "unknown joint type"},
                  {kRobotBad + "negative-mass.urdf", "negative mass"}, {kRobotBad + "nan-mass.urdf", "non-finite mass"},
                  {kRobotBad + "inertia-triangle.urdf", "inertia breaks the triangle inequality"},
                  {kRobotBad + "inertia-negative.urdf", "inertia not positive definite"},
                  {kRobotBad + "zero-axis.urdf", "zero axis"}, {kRobotBad + "lower-above-upper.urdf", "lower > upper"},
                  {kRobotBad + "floating.urdf", "floating joint"}, {kRobotBad + "planar.urdf", "planar joint"},
                  {kRobotBad + "several-roots.urdf", "several roots"}, {kRobotBad + "two-parents.urdf", "a loop"},
                  {kRobotBad + "massless-leaf.urdf", "massless moving leaf"},
                  {kRobotBad + "nan-origin.urdf", "non-finite origin"},
                  {kRobotBad + "no-such-file.urdf", "missing file"}, {"", "empty"}}},
        {"gravity", {{"0,0", "two entries"}, {"0,0,0,0", "four entries"}, {"0,0,1e7", "above 1e6"}}},
        {"tip-link", {{"no_such_link", "not a link"}, {"", "empty (was the default tip)"}}},
        {"actuated", {{"no_such_joint", "not a joint"}, {"wrist_1_joint,wrist_1_joint", "named twice"}}},
        {"posture", {{"0,0,0", "wrong length"}, {"7,0,0,0,0,0", "outside the limits"}}},
        {"linearization", {{"exact", "not relinearized or taylor"}, {"", "empty"}}},
        {"controller", {{"pid", "not lp or open-loop"}}},
        {"path", {{"ellipse:1,2", "unknown kind"}, {"circle:0,0,0,-1", "negative radius"},
                  {"line:0,0,0,1,1,1,0", "zero duration"}, {kRobotBad + "path-wrong-columns.csv", "wrong columns"}}},
        {"wall", {{"no_such_link:0,0,1,0", "not a link"}, {"tool0:0,0,0,1", "zero normal"}, {"tool0", "no plane"},
                  {"", "empty (was no wall)"}}}},
      },
      // ur5-circle has a default --path (a --joint-reference there conflicts with it), and
      // --input-file is refused without --controller open-loop: their files only for robot.
      {"robot",
       {{"joint-reference", {{kRobotBad + "arm-wrong-columns.csv", "wrong columns"},
                             {kRobotBad + "arm-times-not-increasing.csv", "a 2-joint file for the UR5"},
                             {kRobotBad + "no-such.csv", "missing file"}, {"", "empty (was no reference)"}}},
        {"input-file", {{"/no-such-folder/input.csv", "without --controller open-loop"}, {"", "empty (was zero input)"}}}}},
      {"sweep",
       {{"vary", {{"umax", "no '='"}, {"umax=", "no values"}, {"order=1,2", "not an option of the scenario"},
                  {"umax=1:2", "not LO:HI:STEP"}, {"umax=1:2:0", "zero step"}, {"umax=1,1", "a value twice"},
                  {"umax=1:100001:1", "too many values"}, {"out=a,b", "a sweep's own option"},
                  {"plot=true,false", "the scenario command's switch"}}},
        {"emit", {{"pbs x", "not slurm"}, {"slurm", "no folder"}}},
        {"time-limit", {{"ten", "not Slurm's form"}, {"1:2:3:4", "four fields"}, {std::string(100000, '1'), "too long"}}},
        {"partition", {{"a b", "a blank"}, {"x\n#SBATCH --mem=1", "a second line"}, {"", "empty"}}},
        {"account", {{"$(id)", "shell characters"}, {"", "empty"}}}}},
      {"sweep-task", {{"dir", {{"/no-such-folder/sweep", "not a sweep folder"}}}}},
      {"sweep-merge", {{"dir", {{"/no-such-folder/sweep", "not a sweep folder"}}}}},
      {"compare",
       {{"files", {{"/no-such-folder/run.csv", "missing file"}}},
        {"run", {{"juggle", "unknown scenario"}, {"", "empty"}, {"mass --umax -1", "bad option of the run"},
                 {"mass --no-such-option 1", "unknown option of the run"}, {"mass --help", "help is not a run"},
                 {"mass --out elsewhere", "an --out of its own (was silently replaced by compare's)"}}}}},
      {"runtime-study",
       {{"dt", {{"1e308", "beyond the study's range"}, {"0", "zero"}, {"-1", "negative"}}},
        {"umax", {{"0", "zero"}, {"-1", "negative"}}},
        {"samples", {{"0", "below 1"}, {"1000001", "above the maximum"}}},
        {"replays", {{"0", "below 1"}, {"101", "above the maximum"}}},
        {"orders", {{"0,50", "order 0"}, {"1001", "above 1000"}}},
        {"scenario", {{"mass-lqr", "no LP controller"},
                      {"robot", "needs --urdf, which runtime-study does not take (was named as if it did)"}}}}},
  };
  return table;
}

struct Case {
  std::string command, option, value, why;
  bool viaConfig = false;
};

// Whether `option` takes the command's first positional argument ("file", "dir", "scenario", or
// "files..." for all of them).
bool isPositional(const app::Command& c, const std::string& option) {
  const std::string first = c.positional.substr(0, c.positional.find(' '));
  return first == option || first == option + "...";
}

// Whether the command writes into --out DIR (a folder) or --out FILE (plot).
bool hasOutFolder(const app::Command& c) {
  return c.name != "lp" && c.name != "plot" && c.name != "sweep-task" && c.name != "sweep-merge";
}

// The first scenario that has `option` (a sweep checks a scenario option against its scenario).
std::string scenarioWith(const std::string& option) {
  for (const app::ScenarioDescriptor& d : app::scenarios())
    for (const OptionSpec& s : app::scenarioOptions(d))
      if (s.name == option) return d.name;
  return "mass";  // one of the sweep's own options
}

// What a command needs besides the option under test before it looks at that option: a sweep its
// scenario and one axis (that does not vary the option), sweep-task its INDEX, sweep-task and
// sweep-merge a folder (that is not a sweep folder; their bad values of other options come first).
std::vector<std::string> requiredArgs(const app::Command& c, const std::string& option) {
  std::vector<std::string> a;
  if (c.name == "sweep") {
    if (option != "scenario") a.push_back(scenarioWith(option));
    if (option != "scenario" && option != "urdf" && scenarioWith(option) == "robot")
      a.push_back("--urdf=models/ur5.urdf");  // robot has no model of its own
    if (option != "vary") a.insert(a.end(), {"--vary", option == "umax" ? "duration=0.1,0.2" : "umax=1,2"});
  } else if (c.name == "robot" && option != "urdf") {
    a.push_back("--urdf=models/ur5.urdf");  // robot has no model of its own
  } else if (c.name == "sweep-task" || c.name == "sweep-merge") {
    if (option != "dir") a.push_back("--dir=/no-such-folder/sweep");
    if (c.name == "sweep-task" && option != "index") a.push_back("--index=0");
  }
  return a;
}

void expectRefused(const app::Command& command, const Case& k, const fs::path& scratch) {
  static int counter = 0;
  const fs::path out = scratch / ("out" + std::to_string(++counter));
  std::vector<std::string> args{k.command};
  const std::vector<std::string> required = requiredArgs(command, k.option);
  args.insert(args.end(), required.begin(), required.end());
  const bool outUnderTest = k.option == "out";
  if (!outUnderTest && hasOutFolder(command)) args.insert(args.end(), {"--out", out.string()});
  if (!outUnderTest && command.name == "plot") args.insert(args.end(), {"--out", (out / "x.svg").string()});
  if (k.viaConfig) {
    const fs::path ini = scratch / ("c" + std::to_string(counter) + ".ini");
    lpctl_test::writeFile(ini, k.option + " = " + k.value + "\n");
    args.insert(args.end(), {"--config", ini.string()});
  } else if (isPositional(command, k.option)) {
    args.push_back(k.value);
  } else {
    args.push_back("--" + k.option + "=" + k.value);
  }
  const lpctl_test::CliRun r = lpctl_test::runLpctl(args);
  std::string cmd;
  for (const auto& a : args) cmd += (a.size() > 60 ? a.substr(0, 60) + "..." : a) + " ";
  const std::string what = cmd + "(" + k.why + ")\nstderr: " + r.err;
  EXPECT_EQ(r.code, app::kExitBadInput) << what;
  EXPECT_EQ(r.out, "") << what;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what;
  // A positional FILE is named by its path; every other option by --name.
  // A robot's file (URDF, reference, input) by its path, as the reader names it.
  const bool robotFile = k.value.rfind(kRobotBad, 0) == 0;
  const std::string named = isPositional(command, k.option) || robotFile ? k.value : "--" + k.option;
  EXPECT_NE(r.err.find(named), std::string::npos) << what << "expected to name " << named;
  EXPECT_FALSE(fs::exists(out)) << what;
}

}  // namespace

TEST(BadInputTable, EveryOptionOfEveryCommandRefusesBadValues) {
  const fs::path scratch = lpctl_test::freshTempPath("bad-table");
  fs::create_directories(scratch);
  const auto& table = perOptionTable();
  int cases = 0;
  std::map<std::string, int> perCommand;
  for (const app::Command& command : app::commands()) {
    std::vector<OptionSpec> specs;
    for (const auto& section : command.sections) specs.insert(specs.end(), section.options.begin(), section.options.end());
    for (const OptionSpec& spec : specs) {
      std::vector<BadValue> values = badValuesOf(spec);
      for (const char* key : {"*", command.name.c_str()}) {
        // plot --out '' is documented: the CSV's name with .svg.
        if (command.name == "plot" && spec.name == "out") continue;
        const auto c = table.find(key);
        if (c == table.end()) continue;
        const auto o = c->second.find(spec.name);
        if (o != c->second.end()) values.insert(values.end(), o->second.begin(), o->second.end());
      }
      if (spec.name == "file") {
        values.push_back({(scratch / "no-such-file.csv").string(), "missing file"});
        values.push_back({scratch.string(), "a folder"});
      }
      for (const BadValue& b : values)
        for (bool viaConfig : {false, true}) {
          if (!viaConfig && spec.kind == OptionKind::kFlag) continue;  // a switch takes no value
          if (viaConfig && b.value.find('\n') != std::string::npos) continue;  // a config value is one line
          expectRefused(command, {command.name, spec.name, b.value, b.why, viaConfig}, scratch);
          ++cases;
          ++perCommand[command.name];
        }
    }
    // An unknown option, and an option of another command.
    expectRefused(command, {command.name, "no-such-option", "1", "unknown option"}, scratch);
    ++cases;
    // Unknown options spelled with Boost's message placeholders: boost 1.74 fills its message by
    // replacing "%canonical_option%" until none is left, so this name hung lpctl (fuzz_config).
    for (const char* name : {"a%canonical_option%b", "%option%", "x%prefix%%value%%original_token%"})
      for (bool viaConfig : {false, true}) {
        expectRefused(command, {command.name, name, "%canonical_option%", "placeholder in the name", viaConfig}, scratch);
        ++cases;
      }
  }
  for (const auto& [name, n] : perCommand) std::cout << name << ": " << n << " bad values\n";
  std::cout << cases << " cases in all\n";
  EXPECT_GT(cases, 300);
  // Every command has an entry (a command without options would still get the unknown option).
  EXPECT_EQ(perCommand.size(), app::commands().size());
  fs::remove_all(scratch);
}
