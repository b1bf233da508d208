// lp::readMps (lp/model/MpsReader.h). Over 600 lines on purpose: one reader for fixed and free
// MPS whose section handlers (NAME, OBJSENSE, ROWS, COLUMNS, RHS, RANGES, BOUNDS) share the
// parser's state and its file:line error reporting; split up, the rules of one format would be
// spread over files that cannot be read alone.
#include "lp/model/MpsReader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace lp {
namespace {

// Values at or beyond this magnitude in RHS/RANGES/BOUNDS mean infinity (MPS convention).
constexpr double kMpsInfinity = 1e30;

// Internal error carrying the line number, so that the auto format choice can report the error
// from the format that got further into the file. Surfaces as std::invalid_argument.
struct MpsError : std::invalid_argument {
  MpsError(const std::string& what, int lineNo) : std::invalid_argument(what), line(lineNo) {}
  int line;
};

enum class Section { kNone, kName, kObjSense, kRows, kColumns, kRhs, kRanges, kBounds, kEndata };

const char* sectionName(Section s) {
  switch (s) {
    case Section::kNone: return "(start)";
    case Section::kName: return "NAME";
    case Section::kObjSense: return "OBJSENSE";
    case Section::kRows: return "ROWS";
    case Section::kColumns: return "COLUMNS";
    case Section::kRhs: return "RHS";
    case Section::kRanges: return "RANGES";
    case Section::kBounds: return "BOUNDS";
    case Section::kEndata: return "ENDATA";
  }
  return "?";
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitWhitespace(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

enum class RowType : char { kN = 'N', kE = 'E', kL = 'L', kG = 'G' };

struct ColumnData {
  std::string name;
  double cost = 0.0;
  bool hasCost = false;
  double lower = 0.0, upper = kInf;
  bool lowerExplicit = false;
  bool integer = false;         // in an INTORG/INTEND block, or a BV/UI/LI bound
  bool semiContinuous = false;  // an SC bound
  int lastBoundLine = 0;
  struct Entry {
    int row;
    double value;
    int line;
  };
  std::vector<Entry> entries;
};

struct RowData {
  std::string name;
  RowType type;
  int modelIndex;  // -1 for N rows
  double rhs = 0.0;
  bool hasRhs = false;
  int rhsLine = 0;  // line of the RHS or RANGES entry that set the bounds last
  double range = 0.0;
  bool hasRange = false;
};

// One COLUMNS/RHS/RANGES line: its first name and its (name, number text) pairs.
struct Record {
  std::string name;                                        // COLUMNS column, RHS/RANGES set
  std::vector<std::pair<std::string, std::string>> pairs;  // (row name, number text)
};

// `text` with every byte outside printable ASCII (controls, DEL, bytes >= 0x80) as \xHH: a
// message quotes the file's tokens, and a binary file's bytes would otherwise reach the terminal
// raw (MPS names are ASCII).
std::string printable(const std::string& text) {
  static const char* const kHex = "0123456789abcdef";
  std::string s;
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      s += ch;
    } else {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 0xf];
    }
  }
  return s;
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& source, MpsFormat format)
      : text_(text), source_(source), format_(format) {}

  Model parse(MpsInfo* info);

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw MpsError(source_ + ":" + std::to_string(lineNo_) + ": " + printable(what), lineNo_);
  }
  [[noreturn]] void failAt(int line, const std::string& what) const {
    throw MpsError(source_ + ":" + std::to_string(line) + ": " + printable(what), line);
  }

  void startSection(const std::string& line);
  void dataLine(const std::string& line);
  std::vector<std::string> fixedFields(const std::string& line);  // 6 fields, trimmed
  double number(const std::string& token, const std::string& what, bool infinityAllowed) const;

  void rowsLine(const std::string& line);
  void columnsLine(const std::string& line);
  void rhsOrRangesLine(const std::string& line, bool ranges);
  void boundsLine(const std::string& line);

  int rowIndex(const std::string& name) const;
  int columnIndex(const std::string& name) const;
  Model build();

  const std::string& text_;
  const std::string& source_;
  const MpsFormat format_;  // kFixed or kFree

  int lineNo_ = 0;
  Section section_ = Section::kNone;
  MpsInfo info_;
  std::string modelName_;
  bool objSenseSeen_ = false;

  std::vector<RowData> rows_;
  std::unordered_map<std::string, int> rowByName_;
  int objectiveRow_ = -1;
  int numModelRows_ = 0;

  std::vector<ColumnData> cols_;
  std::unordered_map<std::string, int> colByName_;
  int currentCol_ = -1;
  bool inIntegerMarker_ = false;

  // The first set name of each section; lines with other set names are ignored.
  bool rhsSetChosen_ = false, rangesSetChosen_ = false, boundsSetChosen_ = false;
  std::string rhsSet_, rangesSet_, boundsSet_;
};

// Whether `t` is a number as MPS files write them (header: "Numbers"): [sign] digits with at most
// one point and at least one digit, then optionally e|E [sign] digits; or [sign] inf | infinity in
// any case. strtod takes more (hex, hex floats, nan, "infinit..." prefixes), which MPS does not.
bool isMpsNumberText(const std::string& t) {
  std::size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  std::string word;
  for (std::size_t k = i; k < t.size(); ++k)
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(t[k])));
  if (word == "inf" || word == "infinity") return true;
  auto isDigit = [&](std::size_t k) { return k < t.size() && t[k] >= '0' && t[k] <= '9'; };
  bool digits = false;
  while (isDigit(i)) ++i, digits = true;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (isDigit(i)) ++i, digits = true;
  }
  if (!digits) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    if (!isDigit(i)) return false;
    while (isDigit(i)) ++i;
  }
  return i == t.size();
}

double Parser::number(const std::string& token, const std::string& what,
                      bool infinityAllowed) const {
  if (token.empty()) fail("missing number for " + what);
  if (!isMpsNumberText(token))
    fail("bad number '" + token + "' for " + what +
         " (expected a decimal number such as 12, -3.5 or 1e-4, or Inf/Infinity)");
  double v = std::strtod(token.c_str(), nullptr);  // the whole token: checked above
  if (std::fabs(v) >= kMpsInfinity) {
    if (!infinityAllowed)
      fail("number '" + token + "' for " + what + " is infinite (expected a finite value)");
    v = v > 0 ? kInf : -kInf;
  }
  return v;
}

std::vector<std::string> Parser::fixedFields(const std::string& line) {
  // 0-based [begin, end) of the six fields (1-based columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61).
  static const int kField[6][2] = {{1, 3}, {4, 12}, {14, 22}, {24, 36}, {39, 47}, {49, 61}};
  if (line.find('\t') != std::string::npos)
    fail("tab character in a fixed-format line (expected blanks between the fixed fields)");
  const int n = static_cast<int>(line.size());
  int prevEnd = 0;
  std::vector<std::string> out(6);
  for (int f = 0; f < 6; ++f) {
    for (int c = prevEnd; c < std::min(kField[f][0], n); ++c)
      if (line[c] != ' ')
        fail("character '" + std::string(1, line[c]) + "' in column " + std::to_string(c + 1) +
             " between fixed fields (expected fields in columns 2-3, 5-12, 15-22, 25-36, 40-47, "
             "50-61)");
    if (kField[f][0] < n)
      out[f] = trim(line.substr(kField[f][0], std::min(kField[f][1], n) - kField[f][0]));
    prevEnd = kField[f][1];
  }
  for (int c = 61; c < n; ++c)
    if (line[c] != ' ')
      fail("text beyond column 61 in a fixed-format line (expected at most 6 fields)");
  return out;
}

int Parser::rowIndex(const std::string& name) const {
  auto it = rowByName_.find(name);
  if (it == rowByName_.end())
    fail("unknown row '" + name + "' (expected a row declared in ROWS)");
  return it->second;
}

int Parser::columnIndex(const std::string& name) const {
  auto it = colByName_.find(name);
  if (it == colByName_.end())
    fail("unknown column '" + name + "' (expected a column declared in COLUMNS)");
  return it->second;
}

void Parser::startSection(const std::string& line) {
  const auto tokens = splitWhitespace(line);
  const std::string& word = tokens[0];
  Section next;
  if (word == "NAME") next = Section::kName;
  else if (word == "OBJSENSE") next = Section::kObjSense;
  else if (word == "ROWS") next = Section::kRows;
  else if (word == "COLUMNS") next = Section::kColumns;
  else if (word == "RHS") next = Section::kRhs;
  else if (word == "RANGES") next = Section::kRanges;
  else if (word == "BOUNDS") next = Section::kBounds;
  else if (word == "ENDATA") next = Section::kEndata;
  else
    fail("unknown section '" + word +
         "' (expected NAME, OBJSENSE, ROWS, COLUMNS, RHS, RANGES, BOUNDS or ENDATA; data lines "
         "must start with a blank)");
  if (static_cast<int>(next) <= static_cast<int>(section_))
    fail(std::string("section ") + sectionName(next) + " after " + sectionName(section_) +
         " (expected the order NAME, OBJSENSE, ROWS, COLUMNS, RHS, RANGES, BOUNDS, ENDATA, each "
         "at most once)");
  if (next >= Section::kColumns && section_ < Section::kRows)
    fail(std::string("section ") + sectionName(next) + " before ROWS (expected ROWS first)");
  section_ = next;
  if (next == Section::kName) {
    modelName_ = trim(line.substr(4));
  } else if (next == Section::kObjSense) {
    if (tokens.size() > 2) fail("extra text after OBJSENSE (expected MIN or MAX)");
    if (tokens.size() == 2) {
      const std::string& s = tokens[1];
      if (s == "MAX" || s == "MAXIMIZE" || s == "MAXIMISE") info_.maximise = true;
      else if (s != "MIN" && s != "MINIMIZE" && s != "MINIMISE")
        fail("unknown objective sense '" + s + "' (expected MIN or MAX)");
      objSenseSeen_ = true;
    }
  } else if (tokens.size() > 1 && next != Section::kEndata) {
    // Free-format writers may put e.g. "RHS" alone; anything after a section word is unexpected
    // except on NAME/OBJSENSE lines.
    fail("unexpected text '" + tokens[1] + "' after section " + sectionName(next) +
         " (expected the section name alone)");
  }
}

void Parser::rowsLine(const std::string& line) {
  std::string type, name;
  if (format_ == MpsFormat::kFixed) {
    const auto f = fixedFields(line);
    for (int k = 2; k < 6; ++k)
      if (!f[k].empty()) fail("unexpected field '" + f[k] + "' in ROWS (expected type and name)");
    type = f[0];
    name = f[1];
  } else {
    const auto t = splitWhitespace(line);
    if (t.size() != 2)
      fail("ROWS line has " + std::to_string(t.size()) + " fields (expected a type and a name)");
    type = t[0];
    name = t[1];
  }
  if (type.empty()) fail("missing row type in ROWS (expected N, E, L or G)");
  if (name.empty()) fail("missing row name in ROWS (expected a type and a name)");
  if (type.size() != 1 || (type[0] != 'N' && type[0] != 'E' && type[0] != 'L' && type[0] != 'G'))
    fail("unknown row type '" + type + "' for row '" + name + "' (expected N, E, L or G)");
  if (rowByName_.count(name)) fail("duplicate row '" + name + "' (expected unique row names)");
  RowData r;
  r.name = name;
  r.type = static_cast<RowType>(type[0]);
  r.modelIndex = -1;
  if (r.type == RowType::kN) {
    if (objectiveRow_ < 0) {
      objectiveRow_ = static_cast<int>(rows_.size());
      info_.objectiveRowName = name;
    } else {
      ++info_.ignoredFreeRows;
    }
  } else {
    r.modelIndex = numModelRows_++;
  }
  rowByName_.emplace(name, static_cast<int>(rows_.size()));
  rows_.push_back(std::move(r));
}

void Parser::columnsLine(const std::string& line) {
  const auto tokens = splitWhitespace(line);
  // MARKER lines look alike in both formats: name 'MARKER' 'INTORG'|'INTEND'.
  if (tokens.size() >= 2 && tokens[1] == "'MARKER'") {
    if (tokens.size() != 3)
      fail("MARKER line has " + std::to_string(tokens.size()) +
           " fields (expected: name 'MARKER' 'INTORG' or 'INTEND')");
    if (tokens[2] == "'INTORG'") {
      if (inIntegerMarker_) fail("'INTORG' inside an integer block (expected 'INTEND' first)");
      inIntegerMarker_ = true;
    } else if (tokens[2] == "'INTEND'") {
      if (!inIntegerMarker_) fail("'INTEND' without 'INTORG' (expected 'INTORG' first)");
      inIntegerMarker_ = false;
    } else {
      fail("unknown marker '" + tokens[2] + "' (expected 'INTORG' or 'INTEND')");
    }
    return;
  }
  Record rec;
  if (format_ == MpsFormat::kFixed) {
    const auto f = fixedFields(line);
    if (!f[0].empty()) fail("unexpected field '" + f[0] + "' in columns 2-3 of a COLUMNS line");
    rec.name = f[1];
    if (f[2].empty() && f[3].empty()) fail("missing row name and value for column '" + f[1] + "'");
    rec.pairs.emplace_back(f[2], f[3]);
    if (!f[4].empty() || !f[5].empty()) rec.pairs.emplace_back(f[4], f[5]);
  } else {
    if (tokens.size() != 3 && tokens.size() != 5)
      fail("COLUMNS line has " + std::to_string(tokens.size()) +
           " fields (expected: column row value [row value])");
    rec.name = tokens[0];
    rec.pairs.emplace_back(tokens[1], tokens[2]);
    if (tokens.size() == 5) rec.pairs.emplace_back(tokens[3], tokens[4]);
  }
  if (rec.name.empty()) fail("missing column name in COLUMNS");
  if (currentCol_ < 0 || cols_[currentCol_].name != rec.name) {
    auto it = colByName_.find(rec.name);
    if (it != colByName_.end()) {
      currentCol_ = it->second;  // a column split over groups: merge
    } else {
      currentCol_ = static_cast<int>(cols_.size());
      ColumnData c;
      c.name = rec.name;
      cols_.push_back(std::move(c));
      colByName_.emplace(rec.name, currentCol_);
    }
  }
  ColumnData& col = cols_[currentCol_];
  if (inIntegerMarker_) col.integer = true;
  for (const auto& [rowName, valueText] : rec.pairs) {
    if (rowName.empty()) fail("missing row name for column '" + col.name + "'");
    const int r = rowIndex(rowName);
    const double v = number(valueText, "column '" + col.name + "', row '" + rowName + "'", false);
    if (r == objectiveRow_) {
      if (col.hasCost)
        fail("duplicate objective entry for column '" + col.name +
             "' (expected one entry per row and column)");
      col.cost = v;
      col.hasCost = true;
    } else if (rows_[r].type != RowType::kN) {
      col.entries.push_back({rows_[r].modelIndex, v, lineNo_});
    }
  }
}

void Parser::rhsOrRangesLine(const std::string& line, bool ranges) {
  const char* what = ranges ? "RANGES" : "RHS";
  Record rec;
  if (format_ == MpsFormat::kFixed) {
    const auto f = fixedFields(line);
    if (!f[0].empty())
      fail("unexpected field '" + f[0] + "' in columns 2-3 of a " + what + " line");
    rec.name = f[1];
    if (f[2].empty()) fail(std::string("missing row name in ") + what + " (expected set row value)");
    rec.pairs.emplace_back(f[2], f[3]);
    if (!f[4].empty() || !f[5].empty()) rec.pairs.emplace_back(f[4], f[5]);
  } else {
    const auto t = splitWhitespace(line);
    std::size_t k = 0;
    if (t.size() == 3 || t.size() == 5) rec.name = t[k++];
    else if (t.size() != 2 && t.size() != 4)
      fail(std::string(what) + " line has " + std::to_string(t.size()) +
           " fields (expected: [set] row value [row value])");
    for (; k + 1 < t.size(); k += 2) rec.pairs.emplace_back(t[k], t[k + 1]);
  }
  bool& chosen = ranges ? rangesSetChosen_ : rhsSetChosen_;
  std::string& set = ranges ? rangesSet_ : rhsSet_;
  if (!rec.name.empty()) {  // an omitted (blank) set name belongs to the one set in use
    if (!chosen) {
      chosen = true;
      set = rec.name;
    } else if (rec.name != set) {
      return;  // a second RHS/RANGES vector: ignored, as in the standard
    }
  }
  for (const auto& [rowName, valueText] : rec.pairs) {
    if (rowName.empty()) fail(std::string("missing row name in ") + what);
    const int r = rowIndex(rowName);
    RowData& row = rows_[r];
    const double v = number(valueText, std::string(what) + " of row '" + rowName + "'", true);
    if (ranges) {
      if (row.hasRange) fail("duplicate RANGES entry for row '" + rowName + "'");
      row.hasRange = true;
      row.range = v;
      row.rhsLine = lineNo_;
    } else {
      if (row.hasRhs) fail("duplicate RHS entry for row '" + rowName + "'");
      row.hasRhs = true;
      row.rhs = v;
      row.rhsLine = std::max(row.rhsLine, lineNo_);
    }
    if (ranges && r == objectiveRow_) fail("RANGES on the objective row '" + rowName + "'");
    if (!ranges && r == objectiveRow_ && std::isinf(v))
      fail("infinite RHS on the objective row '" + rowName + "' (expected a finite constant)");
    if (ranges && std::isinf(v) && row.type == RowType::kE)
      fail("infinite range on equality row '" + rowName + "' (expected a finite value)");
  }
}

void Parser::boundsLine(const std::string& line) {
  std::string type, set, colName, valueText;
  auto needsValue = [](const std::string& t) {
    return t == "UP" || t == "LO" || t == "FX" || t == "LI" || t == "UI";
  };
  // SC's value is optional (omitted: no upper bound); FR/MI/PL/BV take none (one is checked).
  auto knownType = [&](const std::string& t) {
    return needsValue(t) || t == "FR" || t == "MI" || t == "PL" || t == "BV" || t == "SC";
  };
  if (format_ == MpsFormat::kFixed) {
    const auto f = fixedFields(line);
    if (!f[4].empty() || !f[5].empty())
      fail("unexpected fields after the value in BOUNDS (expected: type set column value)");
    type = f[0];
    set = f[1];
    colName = f[2];
    valueText = f[3];
    if (type.empty()) fail("missing bound type in BOUNDS");
    if (!knownType(type))
      fail("unknown bound type '" + type + "' (expected UP, LO, FX, FR, MI, PL, BV, LI, UI or SC)");
  } else {
    const auto t = splitWhitespace(line);
    type = t[0];
    if (!knownType(type))
      fail("unknown bound type '" + type + "' (expected UP, LO, FX, FR, MI, PL, BV, LI, UI or SC)");
    if (needsValue(type)) {
      if (t.size() == 4) { set = t[1]; colName = t[2]; valueText = t[3]; }
      else if (t.size() == 3) { colName = t[1]; valueText = t[2]; }
      else
        fail("BOUNDS " + type + " line has " + std::to_string(t.size()) +
             " fields (expected: " + type + " [set] column value)");
    } else {
      if (t.size() == 2) { colName = t[1]; }
      else if (t.size() == 4) { set = t[1]; colName = t[2]; valueText = t[3]; }
      else if (t.size() == 3) {
        // "FR set column" or "FR column value": decide by which token is a known column.
        if (colByName_.count(t[2])) { set = t[1]; colName = t[2]; }
        else { colName = t[1]; valueText = t[2]; }
      } else {
        fail("BOUNDS " + type + " line has " + std::to_string(t.size()) +
             " fields (expected: " + type + " [set] column)");
      }
    }
  }
  if (colName.empty()) fail("missing column name in BOUNDS (expected: type set column value)");
  if (!set.empty()) {  // an omitted (blank) set name belongs to the one set in use
    if (!boundsSetChosen_) {
      boundsSetChosen_ = true;
      boundsSet_ = set;
    } else if (set != boundsSet_) {
      return;  // a second bound set: ignored
    }
  }
  ColumnData& col = cols_[columnIndex(colName)];
  const std::string what = type + " bound of column '" + colName + "'";
  double v = 0.0;
  if (needsValue(type)) v = number(valueText, what, true);
  else if (type == "SC") v = valueText.empty() ? kInf : number(valueText, what, true);
  else if (!valueText.empty()) number(valueText, what, true);  // checked, not used
  col.lastBoundLine = lineNo_;
  if (type == "BV" || type == "UI" || type == "LI") col.integer = true;
  if (type == "UP" || type == "UI") {
    if (v < 0 && col.lower == 0.0 && !col.lowerExplicit) {
      col.lower = -kInf;
      info_.warnings.push_back(source_ + ":" + std::to_string(lineNo_) + ": negative UP bound on '" +
                               colName + "' with default lower bound 0: lower bound set to -inf");
    }
    col.upper = v;
  } else if (type == "LO" || type == "LI") {
    col.lower = v;
    col.lowerExplicit = true;
  } else if (type == "FX") {
    col.lower = col.upper = v;
    col.lowerExplicit = true;
  } else if (type == "FR") {
    col.lower = -kInf;
    col.upper = kInf;
    col.lowerExplicit = true;
  } else if (type == "MI") {
    col.lower = -kInf;
    col.lowerExplicit = true;
  } else if (type == "PL") {
    col.upper = kInf;
  } else if (type == "BV") {
    col.lower = 0.0;
    col.upper = 1.0;
    col.lowerExplicit = true;
  } else if (type == "SC") {
    col.upper = v;
    col.semiContinuous = true;
  }
}

void Parser::dataLine(const std::string& line) {
  switch (section_) {
    case Section::kNone:
      fail("data line before any section (expected NAME or ROWS)");
    case Section::kName:
      fail("data line in NAME (expected ROWS)");
    case Section::kObjSense: {
      const auto t = splitWhitespace(line);
      if (objSenseSeen_ || t.size() != 1) fail("unexpected line in OBJSENSE (expected MIN or MAX)");
      if (t[0] == "MAX" || t[0] == "MAXIMIZE" || t[0] == "MAXIMISE") info_.maximise = true;
      else if (t[0] != "MIN" && t[0] != "MINIMIZE" && t[0] != "MINIMISE")
        fail("unknown objective sense '" + t[0] + "' (expected MIN or MAX)");
      objSenseSeen_ = true;
      return;
    }
    case Section::kRows: rowsLine(line); return;
    case Section::kColumns: columnsLine(line); return;
    case Section::kRhs: rhsOrRangesLine(line, false); return;
    case Section::kRanges: rhsOrRangesLine(line, true); return;
    case Section::kBounds: boundsLine(line); return;
    case Section::kEndata: return;  // not reached: parsing stops at ENDATA
  }
}

Model Parser::build() {
  Model m;
  m.name = modelName_;
  const double sense = info_.maximise ? -1.0 : 1.0;
  m.rowLower.resize(numModelRows_);
  m.rowUpper.resize(numModelRows_);
  m.rowNames.resize(numModelRows_);
  for (const RowData& r : rows_) {
    if (r.modelIndex < 0) continue;
    double lo = r.rhs, up = r.rhs;
    if (r.type == RowType::kL) lo = -kInf;
    if (r.type == RowType::kG) up = kInf;
    if (r.hasRange) {
      const double R = r.range;
      if (r.type == RowType::kL) lo = r.rhs - std::fabs(R);
      else if (r.type == RowType::kG) up = r.rhs + std::fabs(R);
      else if (R > 0) up = r.rhs + R;
      else if (R < 0) lo = r.rhs + R;
    }
    if (std::isnan(lo) || std::isnan(up) || lo == kInf || up == -kInf || lo > up) {
      std::ostringstream os;
      os << "row '" << r.name << "' gets bounds [" << lo << ", " << up
         << "] from its RHS/RANGES (expected finite values where the row type needs a bound)";
      failAt(r.rhsLine, os.str());
    }
    m.rowLower[r.modelIndex] = lo;
    m.rowUpper[r.modelIndex] = up;
    m.rowNames[r.modelIndex] = r.name;
  }
  if (objectiveRow_ >= 0) {
    info_.objectiveRhs = rows_[objectiveRow_].rhs;
    if (info_.objectiveRhs != 0.0) m.objectiveOffset = -sense * info_.objectiveRhs;  // no -0
  }
  const int n = static_cast<int>(cols_.size());
  m.A.numRows = numModelRows_;
  m.A.numCols = n;
  m.A.colStart.assign(1, 0);
  for (ColumnData& c : cols_) {
    if (c.lower > c.upper || c.lower == kInf || c.upper == -kInf) {
      std::ostringstream os;
      os << "column '" << c.name << "' has bounds [" << c.lower << ", " << c.upper
         << "] (expected lower <= upper, lower < +inf, upper > -inf)";
      failAt(c.lastBoundLine, os.str());
    }
    if (c.integer) ++info_.numIntegerColumns;
    if (c.semiContinuous) {
      // x = 0 or lower <= x <= upper: the relaxation is the hull [min(lower, 0), max(upper, 0)].
      c.lower = std::min(c.lower, 0.0);
      c.upper = std::max(c.upper, 0.0);
      ++info_.numSemiContinuousColumns;
    }
    std::stable_sort(c.entries.begin(), c.entries.end(),
                     [](const ColumnData::Entry& a, const ColumnData::Entry& b) {
                       return a.row < b.row;
                     });
    for (std::size_t k = 1; k < c.entries.size(); ++k)
      if (c.entries[k].row == c.entries[k - 1].row)
        failAt(c.entries[k].line, "duplicate entry for column '" + c.name + "', row '" +
                                      m.rowNames[c.entries[k].row] +
                                      "' (expected one entry per row and column)");
    m.cost.push_back(sense * c.cost);
    m.colLower.push_back(c.lower);
    m.colUpper.push_back(c.upper);
    m.colNames.push_back(c.name);
    for (const auto& e : c.entries) {
      m.A.rowIndex.push_back(e.row);
      m.A.value.push_back(e.value);
    }
    m.A.colStart.push_back(m.A.numNonzeros());
  }
  if (info_.lpRelaxation()) {
    std::ostringstream os;
    os << source_ << ": " << info_.numIntegerColumns << " integer column"
       << (info_.numIntegerColumns == 1 ? "" : "s") << " (MARKER INTORG/INTEND, BV, UI, LI) and "
       << info_.numSemiContinuousColumns << " semi-continuous column"
       << (info_.numSemiContinuousColumns == 1 ? "" : "s")
       << " (SC) are solved as continuous: the LP relaxation is solved";
    info_.warnings.push_back(os.str());
  }
  m.validate();  // belt and braces: the checks above should make this pass
  return m;
}

Model Parser::parse(MpsInfo* info) {
  std::size_t pos = 0;
  bool ended = false;
  while (pos <= text_.size() && !ended) {
    std::size_t eol = text_.find('\n', pos);
    if (eol == std::string::npos) eol = text_.size();
    std::string line = text_.substr(pos, eol - pos);
    pos = eol + 1;
    ++lineNo_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '*') continue;
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[0] != ' ' && line[0] != '\t') {
      startSection(line);
      if (section_ == Section::kEndata) ended = true;
    } else {
      dataLine(line);
    }
  }
  if (!ended) fail("unexpected end of input (expected ENDATA)");
  if (section_ < Section::kEndata) fail("unexpected end of input (expected ENDATA)");
  if (inIntegerMarker_) fail("end of data inside an 'INTORG' block (expected 'INTEND')");
  Model m = build();
  info_.formatUsed = format_;
  if (info) *info = std::move(info_);
  return m;
}

}  // namespace

Model readMpsFromString(const std::string& text, const std::string& sourceName, MpsFormat format,
                        MpsInfo* info) {
  if (format != MpsFormat::kAuto) {
    try {
      return Parser(text, sourceName, format).parse(info);
    } catch (const MpsError& e) {
      throw std::invalid_argument(e.what());
    }
  }
  // Auto: strict fixed first (it is the only one that allows names with spaces); if it fails, free.
  // If both fail, the error of the format that got further is the more useful one.
  int fixedLine = 0;
  std::string fixedError;
  try {
    return Parser(text, sourceName, MpsFormat::kFixed).parse(info);
  } catch (const MpsError& e) {
    fixedLine = e.line;
    fixedError = e.what();
  }
  try {
    return Parser(text, sourceName, MpsFormat::kFree).parse(info);
  } catch (const MpsError& e) {
    if (e.line >= fixedLine) throw std::invalid_argument(e.what());
    throw std::invalid_argument(fixedError);
  }
}

Model readMps(const std::string& path, MpsFormat format, MpsInfo* info) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::invalid_argument(path + ": cannot open MPS file (expected an existing regular file)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open MPS file for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw std::invalid_argument(path + ": read error (expected a readable MPS file)");
  return readMpsFromString(buffer.str(), path, format, info);
}

}  // namespace lp
