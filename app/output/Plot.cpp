#include "app/output/Plot.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/output/CsvColumns.h"
#include "app/output/OutputFiles.h"
#include "app/output/Svg.h"

namespace app {

namespace {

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

// Units of x1 and u from the run's JSON summary beside the CSV (NAME.json), if it is there and
// readable; empty otherwise (the CSV itself carries no units).
struct RunUnits {
  std::string state, input;
};

RunUnits unitsBeside(const std::string& csvPath) {
  std::filesystem::path json(csvPath);
  json.replace_extension(".json");
  std::ifstream f(json);
  RunUnits u;
  if (!f) return u;
  const nlohmann::json j = nlohmann::json::parse(f, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return u;
  const auto unitOf = [&](const char* list) -> std::string {
    const auto it = j.find(list);
    if (it == j.end() || !it->is_array() || it->empty() || !(*it)[0].contains("unit")) return {};
    const nlohmann::json& unit = (*it)[0]["unit"];
    return unit.is_string() ? unit.get<std::string>() : std::string();
  };
  u.state = unitOf("tracking_error");
  u.input = unitOf("input");
  return u;
}

std::string withUnit(const std::string& label, const std::string& unit) {
  return unit.empty() ? label : label + " (" + unit + ")";
}

}  // namespace

TrajectoryColumns readTrajectoryCsv(const std::string& path) {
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
  const int ilp = find(csv::kLpTimeMicros);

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
  }
  if (ilp >= 0) dest[ilp] = &c.lpTimeMicros;
  int lastNeeded = 0;
  for (std::size_t i = 0; i < dest.size(); ++i)
    if (dest[i] != nullptr) lastNeeded = static_cast<int>(i);

  long lineNo = 1;
  while (std::getline(f, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    const char* p = line.c_str();
    for (int col = 0; col <= lastNeeded; ++col) {
      const char* end = std::strchr(p, ',');
      if (end == nullptr) end = p + std::strlen(p);
      if (dest[col] != nullptr) {
        char* stop = nullptr;
        const double v = std::strtod(p, &stop);
        if (stop != end && !(stop + 1 == end && *stop == '\r'))
          throw std::invalid_argument("plot: " + path + ":" + std::to_string(lineNo) + ": column " +
                                      cols[col] + " is not a number");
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
  return c;
}

void plotCsvToSvg(const std::string& csvPath, const std::string& svgPath) {
  const TrajectoryColumns c = readTrajectoryCsv(csvPath);
  const RunUnits units = unitsBeside(csvPath);
  std::vector<SvgPanel> panels;

  SvgPanel track;
  track.title = "Tracking: x1 and its reference xd1";
  track.xLabel = "t (s)";
  track.yLabel = withUnit("x1", units.state);
  track.series.push_back({"xd1 (reference)", "#888888", c.t, c.xd1, true});
  track.series.push_back({"x1 (measured)", kColors[0], c.t, c.x1, false});
  panels.push_back(track);

  SvgPanel err;
  err.title = "Tracking error x1 - xd1";
  err.xLabel = "t (s)";
  err.yLabel = withUnit("x1 - xd1", units.state);
  std::vector<double> e(c.t.size());
  for (std::size_t k = 0; k < e.size(); ++k) e[k] = c.x1[k] - c.xd1[k];
  err.series.push_back({"x1 - xd1", kColors[1], c.t, e, false});
  panels.push_back(err);

  SvgPanel in;
  in.title = "Input u";
  in.xLabel = "t (s)";
  in.yLabel = withUnit("u", units.input);
  for (std::size_t i = 0; i < c.u.size(); ++i)
    in.series.push_back({csv::input(static_cast<int>(i) + 1), kColors[(2 + i) % 6], c.t, c.u[i], false});
  panels.push_back(in);

  if (!c.eeX.empty()) {
    SvgPanel path;
    path.title = "End effector path and the circle";
    path.xLabel = "x (m)";
    path.yLabel = "y (m)";
    path.equalAspect = true;
    path.height = 520.0;
    path.series.push_back({"circle (reference)", "#888888", c.eeXRef, c.eeYRef, true});
    path.series.push_back({"end effector", kColors[0], c.eeX, c.eeY, false});
    panels.push_back(path);

    SvgPanel pe;
    pe.title = "End-effector position error |p - p_ref|";
    pe.xLabel = "t (s)";
    pe.yLabel = "error (m)";
    std::vector<double> d(c.t.size());
    for (std::size_t k = 0; k < d.size(); ++k) d[k] = std::hypot(c.eeX[k] - c.eeXRef[k], c.eeY[k] - c.eeYRef[k]);
    pe.series.push_back({"|p - p_ref|", kColors[1], c.t, d, false});
    panels.push_back(pe);
  }
  if (!c.lpTimeMicros.empty()) {
    SvgPanel lp;
    lp.title = "LP solve time per sample";
    lp.xLabel = "t (s)";
    lp.yLabel = "LP solve time (us)";
    lp.logY = true;  // per-sample times span 1 us .. 1 ms (a pivot burst among zero-pivot solves)
    lp.series.push_back({csv::kLpTimeMicros, kColors[3], c.t, c.lpTimeMicros, false});
    panels.push_back(lp);
  }
  const std::string title = std::filesystem::path(csvPath).filename().string();
  writeFileAtomically(svgPath, [&](std::ostream& o) { writeSvg(o, title, panels); });
}

}  // namespace app
