// The CSV of a run as the regression tests read it: numeric columns by name, the lp_status column
// as text (shared by TestRegression.cpp and TestHorizonScenarios.cpp).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lpctl_test {

// One run's CSV: numeric columns by name, and the lp_status column as text.
struct Csv {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> col;
  std::vector<std::string> lpStatus;
  std::size_t rows() const { return col.at("t").size(); }
  const std::vector<double>& operator[](const std::string& name) const {
    auto it = col.find(name);
    if (it == col.end()) throw std::runtime_error("CSV has no column " + name);
    return it->second;
  }
};

inline Csv readRunCsv(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path.string());
  std::stringstream all;
  all << f.rdbuf();
  const std::string text = all.str();
  Csv csv;
  std::size_t pos = text.find('\n');
  if (pos == std::string::npos) throw std::runtime_error("no header in " + path.string());
  {
    std::stringstream h(text.substr(0, pos));
    for (std::string name; std::getline(h, name, ',');) csv.names.push_back(name);
  }
  const int statusCol = static_cast<int>(
      std::find(csv.names.begin(), csv.names.end(), "lp_status") - csv.names.begin());
  std::vector<std::vector<double>*> cols;
  for (int i = 0; i < static_cast<int>(csv.names.size()); ++i)
    cols.push_back(i == statusCol ? nullptr : &csv.col[csv.names[i]]);
  const char* p = text.c_str() + pos + 1;
  const char* end = text.c_str() + text.size();
  while (p < end) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const char* q = p;
      while (q < end && *q != ',' && *q != '\n') ++q;
      if (cols[i]) {
        char* stop = nullptr;
        cols[i]->push_back(std::strtod(p, &stop));
        if (stop != q) throw std::runtime_error("bad number in " + path.string());
      } else {
        csv.lpStatus.emplace_back(p, q);
      }
      const bool lineEnd = q >= end || *q == '\n';
      p = q + 1;
      if (lineEnd != (i + 1 == cols.size()))
        throw std::runtime_error("ragged row in " + path.string());
    }
  }
  return csv;
}

}  // namespace lpctl_test
