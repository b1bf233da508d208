#include "app/studies/SweepGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/scenarios/Registry.h"

namespace app {

namespace {

constexpr std::size_t kMaxAxisValues = 100000;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

bool isList(OptionKind kind) {
  return kind == OptionKind::kNumberList || kind == OptionKind::kIntegerList ||
         kind == OptionKind::kTextList;
}

bool isNumber(OptionKind kind) { return kind == OptionKind::kNumber || kind == OptionKind::kInteger; }

std::string twelveDigits(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

}  // namespace

std::size_t SweepGrid::size() const {
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::string> SweepGrid::pointValues(std::size_t index) const {
  if (index >= size())
    throw std::out_of_range("sweep point " + std::to_string(index) + " is past the grid's " +
                            std::to_string(size()) + " points");
  std::vector<std::string> values(axes.size());
  for (std::size_t a = axes.size(); a-- > 0;) {  // the last axis is the fastest
    values[a] = axes[a].values[index % axes[a].values.size()];
    index /= axes[a].values.size();
  }
  return values;
}

OptionMap SweepGrid::pointOptions(std::size_t index) const {
  OptionMap options = base;
  const std::vector<std::string> values = pointValues(index);
  for (std::size_t a = 0; a < axes.size(); ++a) options[axes[a].name] = values[a];
  return options;
}

std::vector<std::string> rangeValues(const std::string& range, const std::string& option) {
  const std::vector<std::string> parts = split(range, ':');
  if (parts.size() != 3)
    throw std::invalid_argument(option + ": '" + range + "' is not LO:HI:STEP");
  const double lo = parseNumber(parts[0], option), hi = parseNumber(parts[1], option),
               step = parseNumber(parts[2], option);
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(step) || step <= 0.0 || hi < lo)
    throw std::invalid_argument(option + ": '" + range +
                                "' needs finite LO <= HI and STEP > 0");
  const double count = std::floor((hi - lo) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxAxisValues))
    throw std::invalid_argument(option + ": '" + range + "' has " + numberText(count) +
                                " values (at most " + std::to_string(kMaxAxisValues) + ")");
  std::vector<std::string> values;
  for (long i = 0; i < static_cast<long>(count); ++i)
    values.push_back(twelveDigits(lo + static_cast<double>(i) * step));
  return values;
}

// Whether a list option's values text separates whole lists by ';' ("1,1;10,1"): it has ',' and
// ';', every ';'-part has the same number of ','-entries and is a valid value of the option. The
// other spelling ("10;1,1;1": ';' inside a list) has parts of unequal length.
static bool listsSeparatedBySemicolons(const std::string& text, const OptionSpec& spec,
                                       const std::string& scenario) {
  if (text.find(';') == std::string::npos || text.find(',') == std::string::npos) return false;
  const std::vector<std::string> texts = split(text, ';');
  for (const std::string& t : texts) {
    if (split(t, ',').size() != split(texts.front(), ',').size()) return false;
    try {
      parseOptions({spec}, {{spec.name, t}}, scenario);
    } catch (const std::invalid_argument&) {
      return false;
    }
  }
  return true;
}

SweepAxis parseVary(const std::string& text, const std::vector<OptionSpec>& scenarioOptions,
                    const std::string& scenario) {
  const std::string option = "--vary '" + text + "'";
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(option + ": expected NAME=LO:HI:STEP or NAME=V1,V2,...");
  SweepAxis axis;
  axis.name = text.substr(0, eq);
  const std::string valuesText = text.substr(eq + 1);
  const auto spec = std::find_if(scenarioOptions.begin(), scenarioOptions.end(),
                                 [&](const OptionSpec& s) { return s.name == axis.name; });
  if (spec == scenarioOptions.end() && axis.name == "plot")
    throw std::invalid_argument(option + ": --plot belongs to the lpctl " + scenario +
                                " command (one run's figure), not to a point: it cannot vary (sweep --plot "
                                "draws the sweep's figure)");
  if (spec == scenarioOptions.end())
    throw std::invalid_argument(option + ": " + scenario + " has no option --" + axis.name +
                                " (see lpctl " + scenario + " --help)");
  if (axis.name == "out" || axis.name == "name")
    throw std::invalid_argument(option + ": --" + axis.name +
                                " belongs to the sweep (its folder and point names), it cannot vary");
  axis.unit = spec->unit;
  if (valuesText.empty()) throw std::invalid_argument(option + ": no values after '='");
  // A ':' makes a range, except in a text option (a path may hold one).
  if (valuesText.find(':') != std::string::npos && spec->kind != OptionKind::kText) {
    if (!isNumber(spec->kind))
      throw std::invalid_argument(option + ": a LO:HI:STEP range needs a number option, --" +
                                  axis.name + " is a " + toString(spec->kind));
    axis.values = rangeValues(valuesText, option);
  } else if (isList(spec->kind) && listsSeparatedBySemicolons(valuesText, *spec, scenario)) {
    // The lists themselves separated by ';' ("weights=1,1;10,1": 1,1 and 10,1) ...
    axis.values = split(valuesText, ';');
  } else {
    // ... otherwise ',' separates the values and ';' the entries of one list
    // ("weights=10;1,1;1": 10,1 and 1,1).
    for (std::string v : split(valuesText, ',')) {
      if (isList(spec->kind)) std::replace(v.begin(), v.end(), ';', ',');
      axis.values.push_back(v);
    }
  }
  axis.numeric = isNumber(spec->kind);
  std::set<std::string> seen;
  for (const std::string& v : axis.values) {
    if (!seen.insert(v).second)
      throw std::invalid_argument(option + ": the value '" + v + "' is listed twice");
    try {
      parseOptions({*spec}, {{axis.name, v}}, scenario);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(option + ": " + e.what());
    }
  }
  return axis;
}

SweepGrid makeSweepGrid(const std::string& scenario, const OptionMap& base,
                        const std::vector<std::string>& varyTexts) {
  const ScenarioDescriptor* d = findScenario(scenario);
  if (d == nullptr)
    throw std::invalid_argument("unknown scenario '" + scenario + "' (expected one of " +
                                scenarioNames() + ")");
  const std::vector<OptionSpec> specs = scenarioOptions(*d);
  SweepGrid grid;
  grid.scenario = scenario;
  grid.base = base;
  parseOptions(specs, base, scenario);  // unknown or malformed shared options
  if (varyTexts.empty())
    throw std::invalid_argument("--vary: give at least one (NAME=LO:HI:STEP or NAME=V1,V2,...)");
  for (const std::string& text : varyTexts) {
    SweepAxis axis = parseVary(text, specs, scenario);
    if (base.count(axis.name))
      throw std::invalid_argument("--vary '" + text + "': --" + axis.name +
                                  " is also given as a fixed option");
    for (const SweepAxis& other : grid.axes)
      if (other.name == axis.name)
        throw std::invalid_argument("--vary '" + text + "': --" + axis.name + " is varied twice");
    grid.axes.push_back(std::move(axis));
    // Checked as each axis joins, so the product (at most 1e5 * 1e5 here) cannot wrap around
    // size_t: four axes of 65536 values would otherwise multiply to 2^64 = 0 points.
    if (grid.size() > kMaxAxisValues)
      throw std::invalid_argument("--vary: the grid has " + std::to_string(grid.size()) +
                                  " points (at most " + std::to_string(kMaxAxisValues) + ")");
  }
  return grid;
}

Json sweepGridJson(const SweepGrid& grid) {
  Json j = Json::object();
  j["scenario"] = grid.scenario;
  j["options"] = Json::object();
  for (const auto& [name, value] : grid.base) j["options"][name] = value;
  j["vary"] = Json::array();
  for (const SweepAxis& a : grid.axes)
    j["vary"].push_back({{"name", a.name}, {"unit", a.unit}, {"numeric", a.numeric}, {"values", a.values}});
  j["points"] = grid.size();
  return j;
}

SweepGrid sweepGridFromJson(const Json& j, const std::string& source) {
  try {
    SweepGrid grid;
    grid.scenario = j.at("scenario").get<std::string>();
    for (const auto& [name, value] : j.at("options").items()) grid.base[name] = value.get<std::string>();
    for (const Json& a : j.at("vary")) {
      SweepAxis axis;
      axis.name = a.at("name").get<std::string>();
      axis.unit = a.at("unit").get<std::string>();
      axis.numeric = a.at("numeric").get<bool>();
      axis.values = a.at("values").get<std::vector<std::string>>();
      if (axis.values.empty()) throw std::invalid_argument("axis " + axis.name + " has no values");
      grid.axes.push_back(std::move(axis));
      if (grid.size() > kMaxAxisValues)  // as in makeSweepGrid: before the product could wrap
        throw std::invalid_argument("more than " + std::to_string(kMaxAxisValues) + " points");
    }
    if (j.at("points").get<std::size_t>() != grid.size())
      throw std::invalid_argument("'points' differs from the axes' product");
    return grid;
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": not a sweep grid description (" + e.what() + ")");
  }
}

}  // namespace app
