#include "app/studies/SweepTable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "app/run/RunScenario.h"

namespace app {

namespace {

std::string cell(double v) { return std::isfinite(v) ? numberText(v) : std::string(std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf")); }

// JSON keeps non-finite numbers as null; read them back as +inf (an error or time that overflowed).
double numberOrInf(const Json& j) {
  return j.is_null() ? std::numeric_limits<double>::infinity() : j.get<double>();
}

std::vector<double> numbersOrInf(const Json& j) {
  std::vector<double> v;
  for (const Json& e : j) v.push_back(numberOrInf(e));
  return v;
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// Cells of one CSV line (quotes as written by quoted()); false for an unterminated quote.
bool splitCsvLine(const std::string& line, std::vector<std::string>* cells) {
  cells->assign(1, std::string());
  bool inQuotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (inQuotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells->back() += '"';
        ++i;
      } else if (c == '"') {
        inQuotes = false;
      } else {
        cells->back() += c;
      }
    } else if (c == '"') {
      inQuotes = true;
    } else if (c == ',') {
      cells->emplace_back();
    } else if (c != '\r') {
      cells->back() += c;
    }
  }
  return !inQuotes;
}

}  // namespace

std::string unitSuffix(const std::string& unit) {
  std::string s;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(unit[i]);
    if (c == ' ') continue;
    if (c >= 0x80) continue;  // '·' and other non-ASCII: dropped ("N·m" -> "Nm")
    s += static_cast<char>(c);
  }
  return s;
}

std::string axisUnit(const std::string& unit, const std::vector<std::string>& stateUnits,
                     const std::string& inputUnit) {
  const auto squared = [](const std::string& u) { return u.find('/') == std::string::npos ? u + "^2" : "(" + u + ")^2"; };
  if (unit == "input units") return inputUnit;
  if (unit == "input units^2") return squared(inputUnit);
  if ((unit != "state units" && unit != "state units^2") || stateUnits.empty()) return unit;
  const bool square = unit == "state units^2";
  std::vector<std::string> distinct;
  for (const std::string& u : stateUnits)
    if (std::find(distinct.begin(), distinct.end(), u) == distinct.end()) distinct.push_back(u);
  std::string s;
  for (std::size_t i = 0; i < distinct.size(); ++i) s += (i ? ";" : "") + (square ? squared(distinct[i]) : distinct[i]);
  return s;
}

SweepRow sweepRow(std::size_t index, const std::vector<std::string>& values, const RunOutcome& o) {
  SweepRow r;
  r.index = index;
  r.values = values;
  r.exitCode = o.exitCode;
  r.message = o.message;
  r.hasFigures = o.exitCode == 0 || o.exitCode == 3;
  if (!r.hasFigures) return r;
  const RunSummary& s = o.summary;
  r.stateUnits = o.stateUnits;
  r.inputUnit = o.inputUnits.empty() ? "" : o.inputUnits.front();
  for (const ErrorStats& e : s.stateError) {
    r.stateErrorMax.push_back(e.max);
    r.stateErrorRms.push_back(e.rms);
  }
  r.hasEndEffector = s.hasEndEffector;
  r.endEffectorErrorMax = s.endEffectorError.max;
  r.endEffectorErrorRms = s.endEffectorError.rms;
  r.maxAbsU = s.maxAbsU;
  r.effort = 0.0;
  for (double e : s.inputEffort) r.effort += e;
  r.samplesAtBound = s.samplesAtInputBound;
  r.hasLp = s.hasLp;
  r.lpNonOptimal = s.lpNonOptimal;
  r.lpMedianMicros = s.lpMedianMicros;
  r.lpMaxMicros = s.lpMaxMicros;
  return r;
}

Json sweepRowJson(const SweepRow& r) {
  Json j = Json::object();
  j["point"] = r.index;
  j["values"] = r.values;
  j["exit_code"] = r.exitCode;
  j["message"] = r.message;
  if (!r.hasFigures) return j;
  j["state_units"] = r.stateUnits;
  j["input_unit"] = r.inputUnit;
  j["state_error_max"] = r.stateErrorMax;
  j["state_error_rms"] = r.stateErrorRms;
  if (r.hasEndEffector) {
    j["end_effector_error_max_m"] = r.endEffectorErrorMax;
    j["end_effector_error_rms_m"] = r.endEffectorErrorRms;
  }
  j["max_abs_u"] = r.maxAbsU;
  j["effort"] = r.effort;
  j["samples_at_input_bound"] = r.samplesAtBound;
  if (r.hasLp) {
    j["lp_non_optimal"] = r.lpNonOptimal;
    j["lp_median_us"] = r.lpMedianMicros;
    j["lp_max_us"] = r.lpMaxMicros;
  }
  return j;
}

SweepRow sweepRowFromJson(const Json& j, const std::string& source) {
  try {
    SweepRow r;
    r.index = j.at("point").get<std::size_t>();
    r.values = j.at("values").get<std::vector<std::string>>();
    r.exitCode = j.at("exit_code").get<int>();
    r.message = j.at("message").get<std::string>();
    r.hasFigures = j.contains("max_abs_u");
    if (!r.hasFigures) return r;
    r.stateUnits = j.at("state_units").get<std::vector<std::string>>();
    r.inputUnit = j.at("input_unit").get<std::string>();
    r.stateErrorMax = numbersOrInf(j.at("state_error_max"));
    r.stateErrorRms = numbersOrInf(j.at("state_error_rms"));
    r.hasEndEffector = j.contains("end_effector_error_max_m");
    if (r.hasEndEffector) {
      r.endEffectorErrorMax = numberOrInf(j.at("end_effector_error_max_m"));
      r.endEffectorErrorRms = numberOrInf(j.at("end_effector_error_rms_m"));
    }
    r.maxAbsU = numberOrInf(j.at("max_abs_u"));
    r.effort = numberOrInf(j.at("effort"));
    r.samplesAtBound = j.at("samples_at_input_bound").get<int>();
    r.hasLp = j.contains("lp_non_optimal");
    if (r.hasLp) {
      r.lpNonOptimal = j.at("lp_non_optimal").get<int>();
      r.lpMedianMicros = numberOrInf(j.at("lp_median_us"));
      r.lpMaxMicros = numberOrInf(j.at("lp_max_us"));
    }
    if (r.stateErrorMax.size() != r.stateUnits.size() || r.stateErrorRms.size() != r.stateUnits.size())
      throw std::invalid_argument("state_units and the error lists differ in length");
    return r;
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + ": not a sweep point file (" + e.what() + ")");
  }
}

int SweepTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

bool isTimingColumn(const std::string& name) { return name == "lp_median_us" || name == "lp_max_us"; }

SweepTable sweepTable(const SweepGrid& grid, const std::vector<SweepRow>& rows) {
  // The widest point gives the state columns and their units; any point with the end effector
  // or an LP gives those columns.
  const SweepRow* widest = nullptr;
  bool endEffector = false, lp = false;
  for (const SweepRow& r : rows) {
    if (!r.hasFigures) continue;
    if (widest == nullptr || r.stateUnits.size() > widest->stateUnits.size()) widest = &r;
    endEffector = endEffector || r.hasEndEffector;
    lp = lp || r.hasLp;
  }
  const std::size_t n = widest == nullptr ? 0 : widest->stateUnits.size();
  const auto withUnit = [](const std::string& name, const std::string& unit) {
    const std::string u = unitSuffix(unit);
    return u.empty() ? name : name + "_" + u;
  };

  SweepTable t;
  t.header.push_back("point");
  for (const SweepAxis& a : grid.axes)
    t.header.push_back(withUnit(a.name, widest == nullptr ? a.unit : axisUnit(a.unit, widest->stateUnits, widest->inputUnit)));
  for (std::size_t i = 0; i < n; ++i) {
    const std::string x = "x" + std::to_string(i + 1);
    t.header.push_back(withUnit(x + "_err_max", widest->stateUnits[i]));
    t.header.push_back(withUnit(x + "_err_rms", widest->stateUnits[i]));
  }
  if (endEffector) {
    t.header.push_back("ee_err_max_m");
    t.header.push_back("ee_err_rms_m");
  }
  if (widest != nullptr) {
    t.header.push_back(withUnit("u_max_abs", widest->inputUnit));
    t.header.push_back(withUnit("effort", widest->inputUnit) + "_s");
    t.header.push_back("samples_at_bound");
  }
  if (lp) {
    t.header.push_back("lp_non_optimal");
    t.header.push_back("lp_median_us");
    t.header.push_back("lp_max_us");
  }
  t.header.push_back("exit_code");

  for (const SweepRow& r : rows) {
    std::vector<std::string> c;
    c.push_back(std::to_string(r.index));
    for (const std::string& v : r.values) c.push_back(v);
    for (std::size_t i = 0; i < n; ++i) {
      const bool has = r.hasFigures && i < r.stateErrorMax.size();
      c.push_back(has ? cell(r.stateErrorMax[i]) : "");
      c.push_back(has ? cell(r.stateErrorRms[i]) : "");
    }
    if (endEffector) {
      c.push_back(r.hasEndEffector ? cell(r.endEffectorErrorMax) : "");
      c.push_back(r.hasEndEffector ? cell(r.endEffectorErrorRms) : "");
    }
    if (widest != nullptr) {
      c.push_back(r.hasFigures ? cell(r.maxAbsU) : "");
      c.push_back(r.hasFigures ? cell(r.effort) : "");
      c.push_back(r.hasFigures ? std::to_string(r.samplesAtBound) : "");
    }
    if (lp) {
      c.push_back(r.hasLp ? std::to_string(r.lpNonOptimal) : "");
      c.push_back(r.hasLp ? cell(r.lpMedianMicros) : "");
      c.push_back(r.hasLp ? cell(r.lpMaxMicros) : "");
    }
    c.push_back(std::to_string(r.exitCode));
    t.rows.push_back(std::move(c));
  }
  return t;
}

void writeSweepCsv(std::ostream& out, const SweepTable& table) {
  const auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << quoted(cells[i]);
    out << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
}

SweepTable readSweepCsv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("cannot read '" + path + "' (" + std::strerror(errno) + ")");
  SweepTable t;
  std::string line;
  std::vector<std::string> cells;
  int lineNo = 0;
  while (std::getline(f, line)) {
    ++lineNo;
    if (!splitCsvLine(line, &cells))
      throw std::invalid_argument(path + " line " + std::to_string(lineNo) + ": unterminated quote");
    if (lineNo == 1) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size())
      throw std::invalid_argument(path + " line " + std::to_string(lineNo) + ": " +
                                  std::to_string(cells.size()) + " cells, the header has " +
                                  std::to_string(t.header.size()));
    t.rows.push_back(cells);
  }
  if (lineNo == 0) throw std::invalid_argument("'" + path + "' is empty (expected a sweep.csv header)");
  return t;
}

}  // namespace app
