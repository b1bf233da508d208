#include "app/cli/Options.h"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "lp/solver/Solver.h"

namespace app {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::string dashed(const std::string& name) { return "--" + name; }

// The entries of a comma-separated list, trimmed; throws on an empty list or an empty entry.
std::vector<std::string> splitList(const std::string& text, const std::string& option,
                                   const char* what) {
  if (trim(text).empty())
    throw std::invalid_argument(option + ": expected a comma-separated list of " + what +
                                ", got an empty value");
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        trim(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (item.empty())
      throw std::invalid_argument(option + ": '" + text + "' has an empty entry (expected " + what +
                                  " separated by commas)");
    items.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

const char* ruleText(NumberRule rule) {
  switch (rule) {
    case NumberRule::kAny: return "";
    case NumberRule::kPositive: return "> 0";
    case NumberRule::kNonNegative: return ">= 0";
  }
  return "";
}

bool satisfies(double v, NumberRule rule) {
  switch (rule) {
    case NumberRule::kAny: return true;
    case NumberRule::kPositive: return std::isfinite(v) && v > 0.0;
    case NumberRule::kNonNegative: return std::isfinite(v) && v >= 0.0;
  }
  return false;
}

bool hasRange(const OptionSpec& s) {
  return s.min != std::numeric_limits<long>::min() || s.max != std::numeric_limits<long>::max();
}

std::string rangeText(const OptionSpec& s) {
  return std::to_string(s.min) + ".." + std::to_string(s.max);
}

bool hasNumberRange(const OptionSpec& s) {
  return s.minNumber != -std::numeric_limits<double>::infinity() ||
         s.maxNumber != std::numeric_limits<double>::infinity();
}

std::string numberRangeText(const OptionSpec& s) {
  return "in [" + numberText(s.minNumber) + ", " + numberText(s.maxNumber) + "]";
}

void checkNumber(const OptionSpec& s, double v, int entry) {
  const std::string unit = s.unit.empty() ? "" : " (" + s.unit + ")";
  if (satisfies(v, s.rule) && hasNumberRange(s) && !(v >= s.minNumber && v <= s.maxNumber))
    throw std::invalid_argument(dashed(s.name) + (entry == 0 ? "" : " entry " + std::to_string(entry)) +
                                " must be " + numberRangeText(s) + unit + ", got " + numberText(v) +
                                (s.note.empty() ? "" : " (" + s.note + ")"));
  if (satisfies(v, s.rule)) return;
  if (entry == 0)
    throw std::invalid_argument(dashed(s.name) + " must be a finite number " + ruleText(s.rule) +
                                unit + ", got " + numberText(v));
  throw std::invalid_argument(dashed(s.name) + " entry " + std::to_string(entry) +
                              " must be a finite number " + ruleText(s.rule) + unit + ", got " +
                              numberText(v));
}

void checkInteger(const OptionSpec& s, long v, int entry) {
  if (v >= s.min && v <= s.max) return;
  if (entry == 0)
    throw std::invalid_argument(dashed(s.name) + " must be an integer in " + rangeText(s) +
                                ", got " + std::to_string(v));
  throw std::invalid_argument(dashed(s.name) + ": every entry must be an integer in " +
                              rangeText(s) + ", got " + std::to_string(v));
}

bool parseFlag(const std::string& textIn, const std::string& option) {
  const std::string t = trim(textIn);
  if (t == "true" || t == "1" || t == "yes" || t == "on") return true;
  if (t == "false" || t == "0" || t == "no" || t == "off") return false;
  throw std::invalid_argument(option + ": '" + textIn + "' is not a switch value (expected true or false)");
}

}  // namespace

const char* toString(OptionKind kind) {
  switch (kind) {
    case OptionKind::kNumber: return "number";
    case OptionKind::kInteger: return "integer";
    case OptionKind::kNumberList: return "number list";
    case OptionKind::kIntegerList: return "integer list";
    case OptionKind::kText: return "text";
    case OptionKind::kTextList: return "text list";
    case OptionKind::kFlag: return "flag";
  }
  return "unknown";
}

std::string helpText(const OptionSpec& s) {
  std::string h = s.help;
  if (!s.unit.empty()) h += " (" + s.unit + ")";
  const bool list = s.kind == OptionKind::kNumberList || s.kind == OptionKind::kIntegerList;
  if (s.rule != NumberRule::kAny) h += std::string(list ? ", every entry " : ", ") + ruleText(s.rule);
  if (hasRange(s)) h += std::string(list ? ", integers in " : ", integer in ") + rangeText(s);
  if (hasNumberRange(s)) h += std::string(list ? ", every entry " : ", ") + numberRangeText(s);
  if (!s.note.empty()) h += "; " + s.note;
  return h;
}

bool OptionValues::has(const std::string& name) const { return values_.count(name) > 0; }
bool OptionValues::given(const std::string& name) const {
  const auto it = values_.find(name);
  return it != values_.end() && it->second.given;
}
const OptionValues::Value& OptionValues::at(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error("option --" + name + " has no value (not declared, or no default)");
  return it->second;
}
const std::string& OptionValues::text(const std::string& name) const { return at(name).text; }
double OptionValues::number(const std::string& name) const { return at(name).number; }
long OptionValues::integer(const std::string& name) const { return at(name).integer; }
const std::vector<double>& OptionValues::numbers(const std::string& name) const {
  return at(name).numbers;
}
const std::vector<long>& OptionValues::integers(const std::string& name) const {
  return at(name).integers;
}
const std::vector<std::string>& OptionValues::words(const std::string& name) const {
  return at(name).words;
}
bool OptionValues::flag(const std::string& name) const { return has(name) && at(name).flag; }

OptionValues parseOptions(const std::vector<OptionSpec>& specs, const OptionMap& given,
                          const std::string& command) {
  for (const auto& entry : given) {  // (a lambda may not capture a structured binding in C++17)
    const std::string& name = entry.first;
    if (std::none_of(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == name; }))
      throw std::invalid_argument("unknown option --" + name + " (see lpctl " + command + " --help)");
  }
  OptionValues out;
  for (const OptionSpec& s : specs) {
    const auto it = given.find(s.name);
    const bool isGiven = it != given.end();
    if (!isGiven && s.defaultText.empty() && s.kind != OptionKind::kFlag) continue;
    OptionValues::Value v;
    v.given = isGiven;
    v.text = isGiven ? it->second : s.defaultText;
    const std::string option = dashed(s.name);
    switch (s.kind) {
      case OptionKind::kNumber:
        v.number = parseNumber(v.text, option);
        checkNumber(s, v.number, 0);
        break;
      case OptionKind::kInteger:
        v.integer = parseInteger(v.text, option);
        checkInteger(s, v.integer, 0);
        break;
      case OptionKind::kNumberList:
        v.numbers = parseNumberList(v.text, option);
        for (std::size_t i = 0; i < v.numbers.size(); ++i)
          checkNumber(s, v.numbers[i], static_cast<int>(i) + 1);
        break;
      case OptionKind::kIntegerList:
        for (const std::string& item : splitList(v.text, option, "integers")) {
          try {
            v.integers.push_back(parseInteger(item, option));
          } catch (const std::invalid_argument&) {
            throw std::invalid_argument(option + ": entry '" + item + "' of '" + v.text +
                                        "' is not an integer (expected integers separated by commas)");
          }
          checkInteger(s, v.integers.back(), static_cast<int>(v.integers.size()));
        }
        break;
      case OptionKind::kText: break;
      case OptionKind::kTextList: v.words = splitList(v.text, option, "names"); break;
      case OptionKind::kFlag: v.flag = isGiven && parseFlag(v.text, option); break;
    }
    out.values_.emplace(s.name, std::move(v));
  }
  return out;
}

std::vector<std::string> optionWords(const std::string& joined) {
  std::vector<std::string> w;
  std::istringstream in(joined);
  for (std::string line; std::getline(in, line, kValueSeparator);) w.push_back(line);
  return w;
}

std::string oneLine(const std::string& message) {
  std::string out;
  std::size_t pos = 0;
  while (pos < message.size()) {
    std::size_t end = message.find('\n', pos);
    if (end == std::string::npos) end = message.size();
    std::size_t a = message.find_first_not_of(" \t\r", pos), b = end;
    while (b > pos && (message[b - 1] == ' ' || message[b - 1] == '\t' || message[b - 1] == '\r')) --b;
    if (a != std::string::npos && a < b) out += (out.empty() ? "" : "; ") + message.substr(a, b - a);
    pos = end + 1;
  }
  return out;
}

std::string numberText(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  return std::string(buf, res.ptr);
}

double parseNumber(const std::string& textIn, const std::string& option) {
  const std::string text = trim(textIn);
  errno = 0;
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || std::isnan(v) ||
      (errno == ERANGE && std::isinf(v) && text.find("inf") == std::string::npos))
    throw std::invalid_argument(option + ": '" + textIn + "' is not a number (expected e.g. 0.001)");
  return v;
}

long parseInteger(const std::string& textIn, const std::string& option) {
  const std::string text = trim(textIn);
  errno = 0;
  char* end = nullptr;
  const long v = text.empty() ? 0 : std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw std::invalid_argument(option + ": '" + textIn + "' is not an integer");
  return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> v;
  for (const std::string& item : splitList(text, option, "numbers")) {
    try {
      v.push_back(parseNumber(item, option));
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(option + ": entry '" + item + "' of '" + text +
                                  "' is not a number (expected numbers separated by commas)");
    }
  }
  return v;
}

void requireKnownSolver(const std::string& name, const std::string& option) {
  const std::vector<std::string> solvers = lp::availableSolvers();
  if (std::find(solvers.begin(), solvers.end(), name) != solvers.end()) return;
  std::string list;
  for (const auto& known : solvers) list += (list.empty() ? "" : ", ") + known;
  throw std::invalid_argument(option + ": unknown solver '" + name + "' (expected one of " + list + ")");
}

lp::TrackingFormulation parseFormulation(const std::string& text, const std::string& option) {
  try {
    return lp::parseTrackingFormulation(text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(option + " '" + text + "': expected " +
                                lp::toString(lp::TrackingFormulation::kStandard) + " or " +
                                lp::toString(lp::TrackingFormulation::kCompact));
  }
}

}  // namespace app
