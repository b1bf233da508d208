// app options — what every lpctl command accepts, declared once as data (OptionSpec) and parsed
// once from text (parseOptions): the command line, the INI config file and in-process callers
// (runScenario, a sweep) all hand over the same `name -> text` map.
//
// An OptionSpec states the option's kind, its default (as the text a user would type), its unit,
// its help and the rule its value must satisfy. The help text (`lpctl X --help`) is generated from
// it, so the default shown is the default used. Checks that involve one option only (a number,
// an integer in a range, entries >= 0) are made here, with a message naming the option; checks
// that need more (a list of n entries, lower <= upper) belong to the option group that owns the
// options (app/scenarios/*Options.h). Either way: std::invalid_argument, which the CLI turns into
// exit code 2 before any file exists.
#pragma once

#include <iterator>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lp/tracking/TrackingLp.h"

namespace app {

// Option name (without "--") -> value as text, as the command line or an INI file gives it.
using OptionMap = std::map<std::string, std::string>;

enum class OptionKind {
  kNumber,       // one number: finite or ±inf (no NaN), unless the rule says more
  kInteger,      // one integer (no exponent, no fraction)
  kNumberList,   // comma-separated numbers, e.g. 10,10,1,1 (blanks around entries allowed)
  kIntegerList,  // comma-separated integers
  kText,         // a word or path
  kTextList,     // comma-separated words, e.g. simplex,glpk
  kFlag,         // a switch: given on the command line = on; in a map "true"/"false" (1/0, yes/no, on/off)
};
const char* toString(OptionKind kind);  // "number", "integer", "number list", ...

// What every number of a kNumber / kNumberList option must be.
enum class NumberRule {
  kAny,          // anything parseNumber accepts (±inf included)
  kPositive,     // finite and > 0
  kNonNegative,  // finite and >= 0
};

struct OptionSpec {
  OptionSpec() = default;
  OptionSpec(std::string name_, OptionKind kind_, std::string defaultText_, std::string unit_,
             std::string help_)
      : name(std::move(name_)), kind(kind_), defaultText(std::move(defaultText_)),
        unit(std::move(unit_)), help(std::move(help_)) {}

  std::string name;           // "dt": --dt on the command line, `dt = ...` in a config file
  OptionKind kind = OptionKind::kNumber;
  std::string defaultText;    // the value when not given, as typed; "" = none (the option is absent)
  std::string unit;           // "s", "kg", "N m" (ASCII, shown in the help); "" = none
  std::string help;           // what it means (the help adds the unit, the rule and `note`)
  std::string note;           // said after the rule, e.g. "the default is 2 pi"; "" = nothing
  NumberRule rule = NumberRule::kAny;           // kNumber, kNumberList (every entry)
  // kNumber, kNumberList (every entry): also within [minNumber, maxNumber] (e.g. a plant
  // parameter's [1e-100, 1e100]); the defaults leave the rule alone.
  double minNumber = -std::numeric_limits<double>::infinity();
  double maxNumber = std::numeric_limits<double>::infinity();
  long min = std::numeric_limits<long>::min();  // kInteger, kIntegerList (every entry): [min, max]
  long max = std::numeric_limits<long>::max();
  std::string valueName = "VALUE";              // placeholder in the help: --dt VALUE
  // Command line only (kText): `repeatable` may be given several times (--vary a=1 --vary b=2),
  // `multitoken` takes the words up to the next option (--emit slurm DIR); either way the command
  // receives the words joined by '\n' (kValueSeparator).
  bool repeatable = false;
  bool multitoken = false;
};

// Joins the words of a repeatable or multitoken option in an OptionMap.
inline constexpr char kValueSeparator = '\n';
// The words of a repeatable or multitoken option's joined text.
std::vector<std::string> optionWords(const std::string& joined);

// The help text of one option: help, " (unit)", the rule (", > 0", ", integer in 1..1000"),
// "; note". The default is shown by the help table itself ("(=0.001)").
std::string helpText(const OptionSpec& spec);

// A titled group of options, as the help lists them.
struct OptionSection {
  std::string title;
  std::vector<OptionSpec> options;
};

// Typed values of one command's options: every option that was given or has a default.
class OptionValues {
 public:
  bool has(const std::string& name) const;    // given or defaulted
  bool given(const std::string& name) const;  // given (command line, config file, map)
  const std::string& text(const std::string& name) const;  // as given or defaulted
  double number(const std::string& name) const;                  // kNumber
  long integer(const std::string& name) const;                   // kInteger
  const std::vector<double>& numbers(const std::string& name) const;  // kNumberList
  const std::vector<long>& integers(const std::string& name) const;   // kIntegerList
  const std::vector<std::string>& words(const std::string& name) const;  // kTextList
  bool flag(const std::string& name) const;                      // kFlag (false when absent)

 private:
  struct Value {
    std::string text;
    bool given = false;
    double number = 0.0;
    long integer = 0;
    std::vector<double> numbers;
    std::vector<long> integers;
    std::vector<std::string> words;
    bool flag = false;
  };
  const Value& at(const std::string& name) const;  // std::logic_error for an undeclared name
  std::map<std::string, Value> values_;
  friend OptionValues parseOptions(const std::vector<OptionSpec>&, const OptionMap&,
                                   const std::string&);
};

// Parses `given` against `specs` (defaults filled in, every rule checked, in spec order).
// Throws std::invalid_argument naming the option: a name not in specs ("unknown option --x (see
// lpctl <command> --help)"), a malformed value, a value against its rule.
OptionValues parseOptions(const std::vector<OptionSpec>& specs, const OptionMap& given,
                          const std::string& command);

// Parsing helpers. Each throws std::invalid_argument naming `option` and what was expected.
double parseNumber(const std::string& text, const std::string& option);  // finite or ±inf, no NaN
long parseInteger(const std::string& text, const std::string& option);
// Comma-separated numbers ("1,2.5,-3"; blanks around entries allowed, no empty entries).
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

// Lookups by name over anything with a `name` member (commands, scenarios): the element or
// nullptr, and "a, b, c".
template <class Range>
auto findByName(const Range& range, const std::string& name) -> decltype(&*std::begin(range)) {
  for (const auto& item : range)
    if (item.name == name) return &item;
  return nullptr;
}
template <class Range>
std::string joinNames(const Range& range) {
  std::string list;
  for (const auto& item : range) list += (list.empty() ? "" : ", ") + item.name;
  return list;
}

// The shortest text that reads back as v, %g style ("0.001", "6.283185307179586", "2e+08",
// "inf"): defaults and values in messages.
std::string numberText(double v);

// `message` as one line (each line break and the blanks around it become "; "; a trailing one
// goes): every error lpctl prints is one line, whatever a library put in its exception text.
std::string oneLine(const std::string& message);

// Checks of names that several commands accept, in one place:
// unless `name` is one of lp::availableSolvers(), throws naming `option` and the known solvers;
void requireKnownSolver(const std::string& name, const std::string& option);
// lp::parseTrackingFormulation with the message naming `option` ("--formulation 'x': expected
// standard or compact").
lp::TrackingFormulation parseFormulation(const std::string& text, const std::string& option);

}  // namespace app
