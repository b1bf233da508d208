#include "app/output/Plot.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/output/CsvColumns.h"
#include "app/output/OutputFiles.h"
#include "app/output/Png.h"
#include "app/output/Svg.h"

namespace app {

namespace {

constexpr const char* kOptimal = "optimal";  // lp_status of a sample whose LP ended optimal
const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::vector<std::string> splitHeader(const std::string& line) {
  std::vector<std::string> cols;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    cols.push_back(line.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  if (!cols.empty() && !cols.back().empty() && cols.back().back() == '\r') cols.back().pop_back();
  return cols;
}

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A JSON number list as text: "10,10,1,1", or "all 1 (400)" when more than four entries are all the same, or the
// first four and a count.
std::string listText(const nlohmann::json& list) {
  if (!list.is_array() || list.empty()) return "?";
  const auto at = [&](std::size_t i) { return list[i].is_number() ? numberText(list[i].get<double>()) : "inf"; };
  bool same = true;
  for (std::size_t i = 1; i < list.size(); ++i) same = same && at(i) == at(0);
  if (same && list.size() > 4) return "all " + at(0) + " (" + std::to_string(list.size()) + ")";
  std::string r;
  for (std::size_t i = 0; i < list.size() && i < 4; ++i) r += (i ? "," : "") + at(i);
  if (list.size() > 4) r += ",... (" + std::to_string(list.size()) + ")";
  return r;
}

std::vector<double> boundList(const nlohmann::json& list, double infinity) {
  std::vector<double> v;
  if (!list.is_array()) return v;
  for (const auto& e : list) v.push_back(e.is_number() ? e.get<double>() : infinity);
  return v;
}

std::string parameterLine(const nlohmann::json& p, const std::string& inputUnit) {
  std::string r;
  const auto add = [&](const std::string& item) { r += (r.empty() ? "" : ", ") + item; };
  if (p.contains("umax") && p["umax"].is_number()) {
    const double u = p["umax"].get<double>();
    add(u >= 1e20 ? std::string("no input bound") : "u_max " + numberText(u) + (inputUnit.empty() ? "" : " " + inputUnit));
  }
  if (p.contains("weights")) add("weights " + listText(p["weights"]));
  if (p.contains("lqr_q_diagonal")) add("LQR Q diag " + listText(p["lqr_q_diagonal"]));
  if (p.contains("lqr_r") && p["lqr_r"].is_number()) add("R " + numberText(p["lqr_r"].get<double>()));
  if (p.contains("clip") && p["clip"].is_boolean()) add(p["clip"].get<bool>() ? "clipped" : "not clipped");
  if (p.contains("horizon") && p["horizon"].is_number()) {
    std::string h = "horizon " + numberText(p["horizon"].get<double>());
    if (p.contains("prediction_dt_s") && p["prediction_dt_s"].is_number())
      h += " x " + numberText(p["prediction_dt_s"].get<double>()) + " s";
    if (p.contains("discretization") && p["discretization"].is_string()) h += " " + p["discretization"].get<std::string>();
    add(h);
  } else if (p.contains("weights")) {
    add("horizon 1");
  }
  if (p.contains("solver") && p["solver"].is_string()) add("solver " + p["solver"].get<std::string>());
  if (p.contains("formulation") && p["formulation"].is_string()) add(p["formulation"].get<std::string>());
  if (p.contains("reference_at") && p["reference_at"].is_string()) add("reference at " + p["reference_at"].get<std::string>());
  if (p.contains("wall_y_m") && p["wall_y_m"].is_number()) add("wall y " + numberText(p["wall_y_m"].get<double>()) + " m");
  return r;
}

}  // namespace

RunInfo runInfoBeside(const std::string& csvPath) {
  std::filesystem::path json(csvPath);
  json.replace_extension(".json");
  RunInfo u;
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(json, ec);
  if (ec || !std::filesystem::exists(st)) return u;  // no summary beside the CSV: figures without units
  // A folder (or a FIFO, a device) where the summary belongs is a mistake to name, not a
  // summary to skip: reading it fails (a folder: "basic_filebuf::underflow ... Is a directory").
  if (!std::filesystem::is_regular_file(st))
    throw std::invalid_argument("'" + json.string() + "' (beside " + csvPath + ") is " +
                                (std::filesystem::is_directory(st) ? "a folder" : "not a regular file") +
                                ": expected the run's JSON summary NAME.json (a file) or nothing there");
  std::ifstream f(json);
  if (!f) return u;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  } catch (const std::exception&) {  // a read error (the stream's), not a parse error
    return u;
  }
  if (j.is_discarded() || !j.is_object()) return u;
  const auto unitsOf = [&](const char* list) {
    std::vector<std::string> units;
    const auto it = j.find(list);
    if (it == j.end() || !it->is_array()) return units;
    for (const auto& e : *it)
      units.push_back(e.is_object() && e.contains("unit") && e["unit"].is_string() ? e["unit"].get<std::string>() : "");
    return units;
  };
  u.stateUnits = unitsOf("tracking_error");
  const std::vector<std::string> inputs = unitsOf("input");
  u.input = inputs.empty() ? "" : inputs.front();
  if (j.contains("scenario") && j["scenario"].is_string()) u.scenario = j["scenario"].get<std::string>();
  if (j.contains("exit_code") && j["exit_code"].is_number_integer()) u.exitCode = j["exit_code"].get<int>();
  if (j.contains("parameters") && j["parameters"].is_object()) {
    const nlohmann::json& p = j["parameters"];
    if (p.contains("umax") && p["umax"].is_number() && p["umax"].get<double>() < 1e20) u.umax = p["umax"].get<double>();
    if (p.contains("samples") && p["samples"].is_number_integer()) u.samplesPlanned = p["samples"].get<long>();
    const double inf = std::numeric_limits<double>::infinity();
    if (p.contains("x_min")) u.xMin = boundList(p["x_min"], -inf);
    if (p.contains("x_max")) u.xMax = boundList(p["x_max"], inf);
    u.parameters = parameterLine(p, u.input);
  }
  return u;
}

namespace {

std::string withUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

std::string unitOf(const RunInfo& info, std::size_t state) {
  return state < info.stateUnits.size() ? info.stateUnits[state] : std::string();
}

// Indices of the (at most `count`) states with the largest max |x_i - xd_i|, largest first.
std::vector<std::size_t> worstStates(const TrajectoryColumns& c, std::size_t count) {
  std::vector<std::pair<double, std::size_t>> worst;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    double m = 0.0;
    for (std::size_t k = 0; k < c.t.size(); ++k) {
      const double e = std::fabs(c.x[i][k] - c.xd[i][k]);
      if (std::isfinite(e)) m = std::max(m, e);
    }
    worst.emplace_back(m, i);
  }
  std::stable_sort(worst.begin(), worst.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::size_t> r;
  for (std::size_t i = 0; i < worst.size() && i < count; ++i) r.push_back(worst[i].second);
  return r;
}

std::vector<SvgPanel> runPanels(const TrajectoryColumns& c, const RunInfo& info) {
  std::vector<SvgPanel> panels;
  const double inf = std::numeric_limits<double>::infinity();

  SvgPanel track = linePanel("Tracking: x1 and its reference xd1", "t (s)", withUnit("x1", unitOf(info, 0)));
  track.series.push_back({"xd1 (reference)", "#888888", c.t, c.xd1, true});
  track.series.push_back({"x1 (measured)", kColors[0], c.t, c.x1, false});
  const std::string u0 = unitOf(info, 0).empty() ? "" : " " + unitOf(info, 0);
  if (!info.xMin.empty() && info.xMin[0] > -inf) track.levels.push_back({"x1 >= " + numberText(info.xMin[0]) + u0, info.xMin[0], "#d62728"});
  if (!info.xMax.empty() && info.xMax[0] < inf) track.levels.push_back({"x1 <= " + numberText(info.xMax[0]) + u0, info.xMax[0], "#d62728"});
  panels.push_back(track);

  SvgPanel err = linePanel("Tracking error x1 - xd1", "t (s)", withUnit("x1 - xd1", unitOf(info, 0)));
  std::vector<double> e(c.t.size());
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = c.x1[k] - c.xd1[k];
  err.series.push_back({"x1 - xd1", kColors[1], c.t, e, false});
  panels.push_back(err);

  if (c.x.size() >= 3) {
    SvgPanel worst = linePanel("Tracking error of the worst-tracked states (largest max |x_i - xd_i|)", "t (s)",
                               "x_i - xd_i (state units)");
    std::size_t n = 0;
    for (std::size_t i : worstStates(c, 4)) {
      std::vector<double> ei(c.t.size());
      for (std::size_t k = 0; k < ei.size(); ++k) ei[k] = c.x[i][k] - c.xd[i][k];
      const std::string name = std::to_string(i + 1);
      worst.series.push_back({withUnit("x" + name + " - xd" + name, unitOf(info, i)), kColors[n++ % 6], c.t, ei, false});
    }
    panels.push_back(worst);
  }

  SvgPanel in = linePanel("Input u", "t (s)", withUnit("u", info.input));
  for (std::size_t i = 0; i < c.u.size(); ++i)
    in.series.push_back({csv::input(static_cast<int>(i) + 1), kColors[(2 + i) % 6], c.t, c.u[i], false});
  if (info.umax < inf) {
    const std::string unit = info.input.empty() ? "" : " " + info.input;
    in.levels.push_back({"u <= " + numberText(info.umax) + unit, info.umax, "#d62728"});
    in.levels.push_back({"u >= " + numberText(-info.umax) + unit, -info.umax, "#d62728"});
  }
  panels.push_back(in);

  if (!c.eeX.empty()) {
    SvgPanel path = linePanel("End effector path and the circle", "x (m)", "y (m)");
    path.equalAspect = true;
    path.height = 520.0;
    path.series.push_back({"circle (reference)", "#888888", c.eeXRef, c.eeYRef, true});
    path.series.push_back({"end effector", kColors[0], c.eeX, c.eeY, false});
    if (!c.wallY.empty() && std::isfinite(c.wallY.front()))
      path.levels.push_back({"wall y = " + numberText(c.wallY.front()) + " m", c.wallY.front(), "#d62728"});
    panels.push_back(path);

    SvgPanel pe = linePanel("End-effector position error |p - p_ref|", "t (s)", "error (m)");
    std::vector<double> d(c.t.size());
    const bool z = c.eeZ.size() == d.size() && c.eeZRef.size() == d.size();  // robots: 3-D
    for (std::size_t k = 0; k < d.size(); ++k)
      d[k] = z ? std::hypot(c.eeX[k] - c.eeXRef[k], c.eeY[k] - c.eeYRef[k], c.eeZ[k] - c.eeZRef[k])
               : std::hypot(c.eeX[k] - c.eeXRef[k], c.eeY[k] - c.eeYRef[k]);
    pe.series.push_back({"|p - p_ref|", kColors[1], c.t, d, false});
    panels.push_back(pe);
  }
  if (!c.lpTimeMicros.empty()) {
    SvgPanel lp = linePanel("LP solve time per sample", "t (s)", "LP solve time (us)");
    lp.logY = true;  // per-sample times span 1 us .. 1 ms (a pivot burst among zero-pivot solves)
    lp.series.push_back({csv::kLpTimeMicros, kColors[3], c.t, c.lpTimeMicros, false});
    panels.push_back(lp);
  }
  return panels;
}

}  // namespace

TrajectoryColumns readTrajectoryCsv(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st))  // an ifstream opens a folder and reads nothing
    throw std::invalid_argument("plot: '" + path + "' is a folder (expected a lpctl CSV file)");
  // A device never ends (/dev/zero was read for ever, the memory growing); a pipe does.
  if (std::filesystem::is_character_file(st) || std::filesystem::is_block_file(st) || std::filesystem::is_socket(st))
    throw std::invalid_argument("plot: '" + path + "' is a device (expected a lpctl CSV file)");
  std::ifstream f(path);
  if (!f)
    throw std::invalid_argument("plot: cannot read '" + path + "' (" + std::strerror(errno) + ")");
  std::string line;
  if (!std::getline(f, line))
    throw std::invalid_argument("plot: '" + path + "' is empty (expected a lpctl CSV with a header)");
  const std::vector<std::string> cols = splitHeader(line);
  auto find = [&](const std::string& name) -> int {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int it = find(csv::kTime), ix1 = find(csv::state(1)), ixd1 = find(csv::reference(1));
  std::vector<int> iu;
  for (int i = 1; find(csv::input(i)) >= 0; ++i) iu.push_back(find(csv::input(i)));
  if (it < 0 || ix1 < 0 || ixd1 < 0 || iu.empty())
    throw std::invalid_argument("plot: '" + path +
                                "' has no columns t, x1, xd1 and u1 (expected the CSV of a lpctl run)");
  const int iex = find(csv::kEndEffectorX), iey = find(csv::kEndEffectorY),
            iexr = find(csv::kEndEffectorXRef), ieyr = find(csv::kEndEffectorYRef);
  const bool endEffector = iex >= 0 && iey >= 0 && iexr >= 0 && ieyr >= 0;
  const int ilp = find(csv::kLpTimeMicros), iwall = find(csv::kWallY), istatus = find(csv::kLpStatus);
  std::vector<std::pair<int, int>> states;  // (x_i, xd_i) columns for i >= 2
  for (int i = 2;; ++i) {
    const int ix = find(csv::state(i)), ixd = find(csv::reference(i));
    if (ix < 0 || ixd < 0) break;
    states.emplace_back(ix, ixd);
  }

  // Column index -> destination vector (nullptr: skip).
  std::vector<std::vector<double>*> dest(cols.size(), nullptr);
  TrajectoryColumns c;
  c.u.resize(iu.size());
  dest[it] = &c.t;
  dest[ix1] = &c.x1;
  dest[ixd1] = &c.xd1;
  for (std::size_t i = 0; i < iu.size(); ++i) dest[iu[i]] = &c.u[i];
  if (endEffector) {
    dest[iex] = &c.eeX;
    dest[iey] = &c.eeY;
    dest[iexr] = &c.eeXRef;
    dest[ieyr] = &c.eeYRef;
    const int iez = find(csv::kEndEffectorZ), iezr = find(csv::kEndEffectorZRef);
    if (iez >= 0 && iezr >= 0) {
      dest[iez] = &c.eeZ;
      dest[iezr] = &c.eeZRef;
    }
  }
  if (ilp >= 0) dest[ilp] = &c.lpTimeMicros;
  if (iwall >= 0) dest[iwall] = &c.wallY;
  c.x.resize(states.size() + 1);
  c.xd.resize(states.size() + 1);
  for (std::size_t i = 0; i < states.size(); ++i) {
    dest[states[i].first] = &c.x[i + 1];
    dest[states[i].second] = &c.xd[i + 1];
  }
  // lpctl writes a non-finite number only in u (a diverging run's last input, e.g. LQR u = -K e
  // with an overflowing e: the run then fails at that sample); t, x, x_d, the end effector, the
  // wall and the LP time are always finite, so a non-finite one there is not a lpctl CSV.
  std::vector<bool> finiteOnly(cols.size(), true);
  for (int i : iu) finiteOnly[i] = false;
  int lastNeeded = istatus;
  for (std::size_t i = 0; i < dest.size(); ++i)
    if (dest[i] != nullptr) lastNeeded = std::max(lastNeeded, static_cast<int>(i));
  if (istatus >= 0) c.lpNonOptimal = 0;

  long lineNo = 1;
  while (std::getline(f, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    const std::size_t cells = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (cells > cols.size())
      throw std::invalid_argument("plot: " + path + ":" + std::to_string(lineNo) + ": row has " +
                                  std::to_string(cells) + " cells, the header " + std::to_string(cols.size()) +
                                  " columns (expected one cell per column)");
    const char* p = line.c_str();
    for (int col = 0; col <= lastNeeded; ++col) {
      const char* end = std::strchr(p, ',');
      if (end == nullptr) end = p + std::strlen(p);
      if (col == istatus) {
        if (static_cast<std::size_t>(end - p) != std::strlen(kOptimal) || std::strncmp(p, kOptimal, end - p) != 0)
          ++c.lpNonOptimal;
      } else if (dest[col] != nullptr) {
        char* stop = nullptr;
        const double v = std::strtod(p, &stop);
        if (stop != end && !(stop + 1 == end && *stop == '\r'))
          throw std::invalid_argument("plot: " + path + ":" + std::to_string(lineNo) + ": column " +
                                      cols[col] + " is not a number");
        if (finiteOnly[col] && !std::isfinite(v))
          throw std::invalid_argument("plot: " + path + ":" + std::to_string(lineNo) + ": column " +
                                      cols[col] + " is " + numberText(v) +
                                      " (lpctl writes it finite; only u may be non-finite)");
        dest[col]->push_back(v);
      }
      if (*end == '\0' && col < lastNeeded)
        throw std::invalid_argument("plot: " + path + ":" + std::to_string(lineNo) + ": row has only " +
                                    std::to_string(col + 1) + " of " + std::to_string(cols.size()) +
                                    " columns");
      p = end + 1;
    }
  }
  if (c.t.empty()) throw std::invalid_argument("plot: '" + path + "' has a header but no rows");
  c.x[0] = c.x1;
  c.xd[0] = c.xd1;
  return c;
}

std::string runFigureSvg(const std::string& csvPath) {
  const TrajectoryColumns c = readTrajectoryCsv(csvPath);
  const RunInfo info = runInfoBeside(csvPath);
  std::string title = std::filesystem::path(csvPath).filename().string();
  if (!info.scenario.empty()) title = info.scenario + " (" + title + ")";
  if (!info.parameters.empty()) title += "\n" + info.parameters;
  std::ostringstream svg;
  writeSvg(svg, title, runPanels(c, info));
  return svg.str();
}

void plotCsvToSvg(const std::string& csvPath, const std::string& svgPath) {
  const std::string svg = runFigureSvg(csvPath);
  writeFileAtomically(svgPath, [&](std::ostream& o) { o << svg; });
}

void plotRun(const std::string& csvPath, const std::string& svgPath, const std::string& pngPath) {
  writeSvgAndPng(runFigureSvg(csvPath), svgPath, pngPath);
}

std::string figurePathOf(const std::string& csvPath, const std::string& extension) {
  std::string p = csvPath;
  if (p.size() > 4 && (p.compare(p.size() - 4, 4, ".csv") == 0 || p.compare(p.size() - 4, 4, ".svg") == 0))
    p.resize(p.size() - 4);
  return p + extension;
}

}  // namespace app
