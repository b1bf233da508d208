#include "app/control/OpenLoopController.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

// Cells of one CSV line (no quoting: lpctl's files have none), blanks around cells removed.
std::vector<std::string> cellsOf(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
    if (out.size() > 60) return out + "...";
  }
  return out;
}

}  // namespace

InputSchedule readInputSchedule(const std::string& path, int numInputs) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("--input-file " + path + ": cannot be read (expected a CSV file t,u1..ur)");
  std::string expected = "t";
  for (int i = 1; i <= numInputs; ++i) expected += ",u" + std::to_string(i);
  std::string line;
  long lineNo = 0;
  const auto where = [&] { return "--input-file " + path + ":" + std::to_string(lineNo) + ": "; };
  std::vector<double> times;
  std::vector<double> values;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\0') != std::string::npos)
      throw std::invalid_argument(where() + "a NUL byte: expected a text CSV file");
    const std::vector<std::string> cells = cellsOf(line);
    if (!header) {
      std::string got;
      for (size_t c = 0; c < cells.size(); ++c) got += (c ? "," : "") + cells[c];
      if (got != expected)
        throw std::invalid_argument(where() + "header '" + printable(line) + "': expected '" + expected + "'");
      header = true;
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;  // blank line
    if (static_cast<int>(cells.size()) != numInputs + 1)
      throw std::invalid_argument(where() + std::to_string(cells.size()) + " cells: expected " +
                                  std::to_string(numInputs + 1) + " (" + expected + ")");
    for (size_t c = 0; c < cells.size(); ++c) {
      const std::string& cell = cells[c];
      char* end = nullptr;
      errno = 0;
      const double v = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
      if (cell.empty() || end != cell.c_str() + cell.size())
        throw std::invalid_argument(where() + "cell " + std::to_string(c + 1) + " '" + printable(cell) +
                                    "' is not a number");
      if (!std::isfinite(v))
        throw std::invalid_argument(where() + "cell " + std::to_string(c + 1) + " '" + printable(cell) +
                                    "' is not finite: expected a finite number");
      if (c == 0) {
        if (!times.empty() && !(v > times.back()))
          throw std::invalid_argument(where() + "t = " + cell + " s is not after the previous row's " +
                                      std::to_string(times.back()) + " s: expected strictly increasing times");
        times.push_back(v);
      } else {
        values.push_back(v);
      }
    }
  }
  if (!header) throw std::invalid_argument("--input-file " + path + ": empty file (expected the header '" + expected + "')");
  if (times.empty()) throw std::invalid_argument("--input-file " + path + ": no data row after the header");
  InputSchedule s;
  s.times = std::move(times);
  s.inputs = Eigen::Map<const Eigen::MatrixXd>(values.data(), numInputs, static_cast<Eigen::Index>(s.times.size()));
  return s;
}

OpenLoopController::OpenLoopController(InputSchedule schedule, int numInputs)
    : schedule_(std::move(schedule)), numInputs_(numInputs) {
  if (numInputs < 1) throw std::invalid_argument("OpenLoopController: numInputs must be >= 1");
  if (!schedule_.times.empty() && schedule_.inputs.rows() != numInputs)
    throw std::invalid_argument("OpenLoopController: the schedule has " + std::to_string(schedule_.inputs.rows()) +
                                " inputs, expected " + std::to_string(numInputs));
}

ControlStats OpenLoopController::control(const ControlInput& in, Eigen::VectorXd* u) {
  if (u->size() != numInputs_) u->resize(numInputs_);
  // Rows reached by t_k (a row within 1e-9 s·(1 + |t|) of t_k counts as reached).
  const double reach = in.t + 1e-9 * (1.0 + std::abs(in.t));
  if (next_ > 0 && schedule_.times[next_ - 1] > reach) next_ = 0;  // time went back (a restart)
  while (next_ < schedule_.times.size() && schedule_.times[next_] <= reach) ++next_;
  if (next_ == 0) {
    u->setZero();
  } else {
    *u = schedule_.inputs.col(static_cast<Eigen::Index>(next_ - 1));
  }
  return ControlStats{};
}

}  // namespace app
