// trajectories::readTimeSeriesCsv — the strict reader of the time-series CSV files the user gives
// lpctl (joint references t,q1..qn[,qd1..qdn], task paths t,x,y,z, and the like): a header line,
// then one row per time.
//
// Format accepted:
//   - The first line is the header; it must equal one of the accepted headers exactly (names are
//     case-sensitive, in order; a leading UTF-8 byte-order mark is ignored); the first column
//     is the time t (s).
//   - Every following non-empty line is a row of exactly as many cells as the header, separated
//     by commas. Spaces and tabs around a cell are ignored, as is a trailing '\r' (CRLF files).
//     Empty lines (after that trimming) are skipped, wherever they are.
//   - Each cell is a number read by std::strtod on exactly that cell (the whole cell must be
//     consumed: "1.5x", "" and "1,5" as one cell are errors); lpctl never sets a locale, so the
//     decimal point is '.'. Values must be finite (no inf/nan).
//   - Times strictly increase from row to row. At least one row.
// Every error throws std::invalid_argument with one line "FILE:LINE: what was wrong, expected …"
// (LINE 1-based; "FILE: …" without a line when the file cannot be opened).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace trajectories {

struct TimeSeriesTable {
  std::vector<std::string> header;  // the header that matched, "t" first
  std::vector<double> times;        // s, strictly increasing, size N ≥ 1
  Eigen::MatrixXd values;           // N × (header.size() − 1): the columns after t
  std::vector<int> lines;           // the file line of each row (for later error messages)
};

// acceptedHeaders: the complete headers allowed (each starting with "t"), e.g. {"t","q1","q2"} and
// {"t","q1","q2","qd1","qd2"}. sourceName names the input in messages (the file path).
TimeSeriesTable parseTimeSeriesCsv(std::istream& in, const std::string& sourceName,
                                   const std::vector<std::vector<std::string>>& acceptedHeaders);

// Opens path and parses it as above; a file that cannot be opened is reported as
// "PATH: cannot open the file (…)", a folder or a device (which never ends: /dev/zero) as
// "PATH: is a folder/device, …". A pipe is read to its end.
TimeSeriesTable readTimeSeriesCsv(const std::string& path,
                                  const std::vector<std::vector<std::string>>& acceptedHeaders);

// "t,q1,q2" — a header as it is written in a file (for messages).
std::string joinHeader(const std::vector<std::string>& header);

}  // namespace trajectories
