#include "trajectories/TimeSeriesCsv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace trajectories {

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos
                                                                       : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + what);
}

std::string expectedHeaders(const std::vector<std::vector<std::string>>& accepted) {
  std::string s;
  for (std::size_t i = 0; i < accepted.size(); ++i) {
    if (i > 0) s += i + 1 == accepted.size() ? " or " : ", ";
    s += "\"" + joinHeader(accepted[i]) + "\"";
  }
  return s;
}

}  // namespace

std::string joinHeader(const std::vector<std::string>& header) {
  std::string s;
  for (std::size_t i = 0; i < header.size(); ++i) s += (i ? "," : "") + header[i];
  return s;
}

TimeSeriesTable parseTimeSeriesCsv(std::istream& in, const std::string& sourceName,
                                   const std::vector<std::vector<std::string>>& acceptedHeaders) {
  if (acceptedHeaders.empty()) throw std::invalid_argument("parseTimeSeriesCsv: no header given");
  TimeSeriesTable table;
  std::string line;
  int lineNo = 0;
  if (!std::getline(in, line)) {
    fail(sourceName, 1, "empty file, expected the header " + expectedHeaders(acceptedHeaders));
  }
  ++lineNo;
  // A UTF-8 byte-order mark (spreadsheet exports) is not part of the first name.
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
  const std::vector<std::string> header = splitCells(line);
  for (const auto& h : acceptedHeaders) {
    if (h == header) table.header = h;
  }
  if (table.header.empty()) {
    fail(sourceName, lineNo,
         "header \"" + trim(line) + "\" (" + std::to_string(header.size()) +
             " columns), expected " + expectedHeaders(acceptedHeaders));
  }
  const std::size_t cols = table.header.size();
  std::vector<double> row(cols);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    ++lineNo;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != cols) {
      fail(sourceName, lineNo,
           std::to_string(cells.size()) + " cells, expected " + std::to_string(cols) + " (" +
               joinHeader(table.header) + ")");
    }
    for (std::size_t c = 0; c < cols; ++c) {
      const std::string& cell = cells[c];
      char* end = nullptr;
      errno = 0;
      const double v = cell.empty() ? 0.0 : std::strtod(cell.c_str(), &end);
      // ERANGE with a finite result is an underflow to a subnormal/zero: harmless; overflow
      // gives ±HUGE_VAL (inf) and is caught as non-finite below.
      if (cell.empty() || end != cell.c_str() + cell.size()) {
        fail(sourceName, lineNo,
             "column " + table.header[c] + ": \"" + cell + "\" is not a number, expected a " +
                 "decimal number such as 0.25 or -1e-3");
      }
      if (!std::isfinite(v)) {
        fail(sourceName, lineNo,
             "column " + table.header[c] + ": \"" + cell + "\" is not finite, expected a finite " +
                 "number");
      }
      row[c] = v;
    }
    if (!rows.empty() && !(row[0] > rows.back()[0])) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "time t=" << row[0] << " s is not after the previous row's t=" << rows.back()[0]
          << " s (line " << table.lines.back() << "), expected strictly increasing times";
      fail(sourceName, lineNo, msg.str());
    }
    rows.push_back(row);
    table.lines.push_back(lineNo);
  }
  if (in.bad()) fail(sourceName, lineNo, "read error");
  if (rows.empty()) {
    fail(sourceName, lineNo,
         "no data rows after the header, expected at least one row of " + joinHeader(table.header));
  }
  table.times.resize(rows.size());
  table.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols - 1));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    table.times[r] = rows[r][0];
    for (std::size_t c = 1; c < cols; ++c) {
      table.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c - 1)) = rows[r][c];
    }
  }
  return table;
}

TimeSeriesTable readTimeSeriesCsv(const std::string& path,
                                  const std::vector<std::vector<std::string>>& acceptedHeaders) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  // An ifstream opens a folder and reads nothing ("empty file"); a device never ends (/dev/zero
  // was read for ever, the memory growing). A pipe is read to its end.
  if (std::filesystem::is_directory(st) || std::filesystem::is_character_file(st) ||
      std::filesystem::is_block_file(st) || std::filesystem::is_socket(st))
    throw std::invalid_argument(path + ": is " + (std::filesystem::is_directory(st) ? "a folder" : "a device") +
                                ", expected a CSV file with the header " + expectedHeaders(acceptedHeaders));
  std::ifstream in(path);
  if (!in) {
    throw std::invalid_argument(path + ": cannot open the file (" + std::strerror(errno) +
                                "), expected a readable CSV file with the header " +
                                expectedHeaders(acceptedHeaders));
  }
  return parseTimeSeriesCsv(in, path, acceptedHeaders);
}

}  // namespace trajectories
