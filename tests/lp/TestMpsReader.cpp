// Tests of lp::readMps: the section semantics against hand-written models, fixed versus free format
// on the same content, every error path on malformed strings (message "<source>:<line>: ..."), and
// that every instance in tests/data parses identically in fixed and free mode.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "lp/model/MpsReader.h"

namespace {

using lp::kInf;
using lp::Model;
using lp::MpsFormat;
using lp::MpsInfo;

const std::string kDataDir = LPCTL_TEST_DATA_DIR;

// Entry (row, col) of the model's matrix, 0 if not stored.
double entry(const Model& m, int row, int col) {
  const int p = m.A.find(row, col);
  return p < 0 ? 0.0 : m.A.value[p];
}

int rowOf(const Model& m, const std::string& name) {
  for (int i = 0; i < m.numRows(); ++i)
    if (m.rowName(i) == name) return i;
  ADD_FAILURE() << "no row " << name;
  return -1;
}
int colOf(const Model& m, const std::string& name) {
  for (int j = 0; j < m.numCols(); ++j)
    if (m.colName(j) == name) return j;
  ADD_FAILURE() << "no column " << name;
  return -1;
}

// Exact equality of two models (names, bounds, costs, offset, every matrix entry).
void expectSameModel(const Model& a, const Model& b) {
  ASSERT_EQ(a.numRows(), b.numRows());
  ASSERT_EQ(a.numCols(), b.numCols());
  ASSERT_EQ(a.A.numNonzeros(), b.A.numNonzeros());
  EXPECT_EQ(a.objectiveOffset, b.objectiveOffset);
  for (int i = 0; i < a.numRows(); ++i) {
    EXPECT_EQ(a.rowName(i), b.rowName(i));
    EXPECT_EQ(a.rowLower[i], b.rowLower[i]) << a.rowName(i);
    EXPECT_EQ(a.rowUpper[i], b.rowUpper[i]) << a.rowName(i);
  }
  for (int j = 0; j < a.numCols(); ++j) {
    EXPECT_EQ(a.colName(j), b.colName(j));
    EXPECT_EQ(a.cost[j], b.cost[j]) << a.colName(j);
    EXPECT_EQ(a.colLower[j], b.colLower[j]) << a.colName(j);
    EXPECT_EQ(a.colUpper[j], b.colUpper[j]) << a.colName(j);
    ASSERT_EQ(a.A.colStart[j + 1], b.A.colStart[j + 1]);
    for (int p = a.A.colStart[j]; p < a.A.colStart[j + 1]; ++p)
      EXPECT_EQ(a.A.value[p], entry(b, a.A.rowIndex[p], j)) << a.colName(j);
  }
}

// The classic small example (also tests/data/smalllp.mps), fixed columns.
const char* kSmallFixed =
    "NAME          TESTPROB\n"
    "ROWS\n"
    " N  COST\n"
    " L  LIM1\n"
    " G  LIM2\n"
    " E  MYEQN\n"
    "COLUMNS\n"
    "    XONE      COST                 1   LIM1                 1\n"
    "    XONE      LIM2                 1\n"
    "    YTWO      COST                 4   LIM1                 1\n"
    "    YTWO      MYEQN               -1\n"
    "    ZTHREE    COST                 9   LIM2                 1\n"
    "    ZTHREE    MYEQN                1\n"
    "RHS\n"
    "    RHS1      LIM1                 5   LIM2                10\n"
    "    RHS1      MYEQN                7\n"
    "BOUNDS\n"
    " UP BND1      XONE                 4\n"
    " LO BND1      YTWO                -1\n"
    " UP BND1      YTWO                 1\n"
    "ENDATA\n";

// The same model in free format with irregular spacing and tabs.
const char* kSmallFree =
    "NAME TESTPROB\n"
    "ROWS\n"
    " N COST\n"
    "\tL LIM1\n"
    " G   LIM2\n"
    " E MYEQN\n"
    "COLUMNS\n"
    " XONE COST 1 LIM1 1\n"
    " XONE LIM2 1\n"
    " YTWO COST 4 LIM1 1\n"
    " YTWO MYEQN -1\n"
    " ZTHREE COST 9 LIM2 1\n"
    " ZTHREE MYEQN 1\n"
    "RHS\n"
    " RHS1 LIM1 5 LIM2 10\n"
    " MYEQN 7\n"  // set name omitted: allowed in free format
    "BOUNDS\n"
    " UP BND1 XONE 4\n"
    " LO YTWO -1\n"
    " UP BND1 YTWO 1\n"
    "ENDATA\n";

TEST(MpsReader, SmallFixedModelMatchesHandTranscription) {
  MpsInfo info;
  const Model m = lp::readMpsFromString(kSmallFixed, "small", MpsFormat::kAuto, &info);
  EXPECT_EQ(info.formatUsed, MpsFormat::kFixed);
  EXPECT_EQ(info.objectiveRowName, "COST");
  EXPECT_EQ(m.name, "TESTPROB");
  ASSERT_EQ(m.numRows(), 3);
  ASSERT_EQ(m.numCols(), 3);
  EXPECT_EQ(m.rowName(0), "LIM1");
  EXPECT_EQ(m.rowName(2), "MYEQN");
  EXPECT_EQ(m.rowLower[0], -kInf);
  EXPECT_EQ(m.rowUpper[0], 5.0);
  EXPECT_EQ(m.rowLower[1], 10.0);
  EXPECT_EQ(m.rowUpper[1], kInf);
  EXPECT_EQ(m.rowLower[2], 7.0);
  EXPECT_EQ(m.rowUpper[2], 7.0);
  EXPECT_EQ(m.cost, (std::vector<double>{1, 4, 9}));
  EXPECT_EQ(m.colLower, (std::vector<double>{0, -1, 0}));
  EXPECT_EQ(m.colUpper, (std::vector<double>{4, 1, kInf}));
  EXPECT_EQ(m.A.numNonzeros(), 6);
  EXPECT_EQ(entry(m, 0, 0), 1.0);
  EXPECT_EQ(entry(m, 1, 0), 1.0);
  EXPECT_EQ(entry(m, 2, 0), 0.0);
  EXPECT_EQ(entry(m, 0, 1), 1.0);
  EXPECT_EQ(entry(m, 2, 1), -1.0);
  EXPECT_EQ(entry(m, 1, 2), 1.0);
  EXPECT_EQ(entry(m, 2, 2), 1.0);
  EXPECT_EQ(m.objectiveOffset, 0.0);
}

TEST(MpsReader, FreeFormatReadsTheSameModel) {
  MpsInfo info;
  const Model free = lp::readMpsFromString(kSmallFree, "free", MpsFormat::kAuto, &info);
  EXPECT_EQ(info.formatUsed, MpsFormat::kFree);
  expectSameModel(lp::readMpsFromString(kSmallFixed, "fixed"), free);
  // Forcing fixed on a free file is an error, not a silent misread.
  EXPECT_THROW(lp::readMpsFromString(kSmallFree, "free", MpsFormat::kFixed), std::invalid_argument);
}

// One fixed-format data line: fields placed at 1-based columns 2, 5, 15, 25, 40, 50.
std::string fixedLine(const std::vector<std::string>& fields) {
  static const int kStart[6] = {1, 4, 14, 24, 39, 49};
  std::string line;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    line.resize(kStart[f], ' ');
    line += fields[f];
  }
  return line + "\n";
}

TEST(MpsReader, FixedFormatNamesMayContainSpaces) {
  const std::string text = "NAME          SPACES\n"
                           "ROWS\n" +
                           fixedLine({"N", "OBJ ROW"}) + fixedLine({"L", "MY ROW 1"}) +
                           "COLUMNS\n" +
                           fixedLine({"", "X ONE", "OBJ ROW", "-1", "MY ROW 1", "2"}) +
                           fixedLine({"", "Y  TWO", "MY ROW 1", "3"}) +
                           "RHS\n" +
                           fixedLine({"", "RHS SET", "MY ROW 1", "6"}) +
                           "BOUNDS\n" +
                           fixedLine({"UP", "BND", "Y  TWO", "1.5"}) +
                           "ENDATA\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "spaces", MpsFormat::kAuto, &info);
  EXPECT_EQ(info.formatUsed, MpsFormat::kFixed);
  EXPECT_EQ(info.objectiveRowName, "OBJ ROW");
  ASSERT_EQ(m.numRows(), 1);
  ASSERT_EQ(m.numCols(), 2);
  EXPECT_EQ(m.rowName(0), "MY ROW 1");
  EXPECT_EQ(m.colName(0), "X ONE");
  EXPECT_EQ(m.colName(1), "Y  TWO");
  EXPECT_EQ(m.cost[0], -1.0);
  EXPECT_EQ(entry(m, 0, 0), 2.0);
  EXPECT_EQ(entry(m, 0, 1), 3.0);
  EXPECT_EQ(m.rowUpper[0], 6.0);
  EXPECT_EQ(m.colUpper[1], 1.5);
  // The same text cannot be read as free format (token counts are wrong).
  EXPECT_THROW(lp::readMpsFromString(text, "spaces", MpsFormat::kFree), std::invalid_argument);
}

TEST(MpsReader, ObjectiveRhsBecomesNegatedOffset) {
  const char* text =
      "NAME\n"
      "ROWS\n"
      " N obj\n"
      " G r\n"
      "COLUMNS\n"
      " x obj 2 r 1\n"
      "RHS\n"
      " rhs obj 3.5 r 1\n"
      "ENDATA\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "offset", MpsFormat::kFree, &info);
  EXPECT_EQ(info.objectiveRhs, 3.5);
  EXPECT_EQ(m.objectiveOffset, -3.5);
  EXPECT_EQ(m.rowLower[0], 1.0);
}

TEST(MpsReader, RangesFollowTheStandardSignRules) {
  const char* text =
      "NAME ranges\n"
      "ROWS\n"
      " N obj\n"
      " E eqpos\n"
      " E eqneg\n"
      " E eqzero\n"
      " L le\n"
      " G ge\n"
      " E plain\n"
      "COLUMNS\n"
      " x obj 1 eqpos 1\n"
      " x eqneg 1 eqzero 1\n"
      " x le 1 ge 1\n"
      " x plain 1\n"
      "RHS\n"
      " rhs eqpos 10 eqneg 10\n"
      " rhs eqzero 10 le 10\n"
      " rhs ge 10 plain 10\n"
      "RANGES\n"
      " rng eqpos 4 eqneg -4\n"
      " rng eqzero 0 le -3\n"
      " rng ge -2\n"
      "ENDATA\n";
  const Model m = lp::readMpsFromString(text, "ranges");
  ASSERT_EQ(m.numRows(), 6);
  EXPECT_EQ(m.rowLower[0], 10.0);  // E, R > 0: [rhs, rhs + R]
  EXPECT_EQ(m.rowUpper[0], 14.0);
  EXPECT_EQ(m.rowLower[1], 6.0);  // E, R < 0: [rhs + R, rhs]
  EXPECT_EQ(m.rowUpper[1], 10.0);
  EXPECT_EQ(m.rowLower[2], 10.0);  // E, R = 0
  EXPECT_EQ(m.rowUpper[2], 10.0);
  EXPECT_EQ(m.rowLower[3], 7.0);  // L: [rhs - |R|, rhs]
  EXPECT_EQ(m.rowUpper[3], 10.0);
  EXPECT_EQ(m.rowLower[4], 10.0);  // G: [rhs, rhs + |R|]
  EXPECT_EQ(m.rowUpper[4], 12.0);
  EXPECT_EQ(m.rowLower[5], 10.0);  // no range
  EXPECT_EQ(m.rowUpper[5], 10.0);
}

TEST(MpsReader, BoundTypesAndTheNegativeUpperConvention) {
  const char* text =
      "NAME bounds\n"
      "ROWS\n"
      " N obj\n"
      " L r\n"
      "COLUMNS\n"
      " up obj 1 r 1\n"
      " lo r 1\n"
      " fx r 1\n"
      " fr r 1\n"
      " mi r 1\n"
      " pl r 1\n"
      " bv r 1\n"
      " negup r 1\n"
      " negupexplicit r 1\n"
      " infup r 1\n"
      "RHS\n"
      " rhs r 100\n"
      "BOUNDS\n"
      " UP b up 7\n"
      " LO b lo -3\n"
      " FX b fx 2.5\n"
      " FR b fr\n"
      " MI b mi\n"
      " UP b mi 4\n"
      " UP b pl 5\n"
      " PL b pl\n"
      " BV b bv\n"
      " UP b negup -2\n"
      " LO b negupexplicit -5\n"
      " UP b negupexplicit -2\n"
      " LO b infup 1\n"
      " UP b infup 1e30\n"
      "ENDATA\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "bounds", MpsFormat::kAuto, &info);
  auto bounds = [&](const std::string& name) {
    const int j = colOf(m, name);
    return std::make_pair(m.colLower[j], m.colUpper[j]);
  };
  EXPECT_EQ(bounds("up"), std::make_pair(0.0, 7.0));
  EXPECT_EQ(bounds("lo"), std::make_pair(-3.0, kInf));
  EXPECT_EQ(bounds("fx"), std::make_pair(2.5, 2.5));
  EXPECT_EQ(bounds("fr"), std::make_pair(-kInf, kInf));
  EXPECT_EQ(bounds("mi"), std::make_pair(-kInf, 4.0));
  EXPECT_EQ(bounds("pl"), std::make_pair(0.0, kInf));
  EXPECT_EQ(bounds("bv"), std::make_pair(0.0, 1.0));
  // UP < 0 on a default lower bound of 0: lower becomes -inf (GLPK/CLP/HiGHS convention), warned.
  EXPECT_EQ(bounds("negup"), std::make_pair(-kInf, -2.0));
  ASSERT_EQ(info.warnings.size(), 2u);  // negup, then the relaxation of the BV column
  EXPECT_NE(info.warnings[0].find("bounds:"), std::string::npos);
  EXPECT_NE(info.warnings[0].find("negup"), std::string::npos);
  EXPECT_NE(info.warnings[1].find("the LP relaxation is solved"), std::string::npos);
  EXPECT_EQ(info.numIntegerColumns, 1);  // bv
  // An explicit lower bound is kept.
  EXPECT_EQ(bounds("negupexplicit"), std::make_pair(-5.0, -2.0));
  EXPECT_EQ(bounds("infup"), std::make_pair(1.0, kInf));
}

TEST(MpsReader, MarkersExtraFreeRowsSecondSetsCommentsAndCrlf) {
  const std::string text =
      "* a comment line\r\n"
      "NAME          MIXED\r\n"
      "ROWS\r\n"
      " N  COST\r\n"
      " N  OTHER\r\n"
      " L  LIM\r\n"
      "COLUMNS\r\n"
      "    MARKER                 'MARKER'                 'INTORG'\r\n"
      "    X         COST                 1   LIM                  1\r\n"
      "    X         OTHER                5\r\n"
      "    MARKER                 'MARKER'                 'INTEND'\r\n"
      "*   comment inside a section\r\n"
      "\r\n"
      "    Y         COST                -1   LIM                  2\r\n"
      "RHS\r\n"
      "    RHS       LIM                  8   OTHER               99\r\n"
      "    RHS2      LIM                 50\r\n"
      "BOUNDS\r\n"
      " UP BND       X                    3\r\n"
      " UP BND2      X                    1\r\n"
      "ENDATA\r\n"
      "anything after ENDATA is ignored\r\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "mixed", MpsFormat::kAuto, &info);
  EXPECT_EQ(info.numIntegerColumns, 1);
  EXPECT_EQ(info.ignoredFreeRows, 1);
  ASSERT_EQ(m.numRows(), 1);
  ASSERT_EQ(m.numCols(), 2);
  EXPECT_EQ(m.A.numNonzeros(), 2);  // the OTHER entry is dropped
  EXPECT_EQ(m.rowUpper[0], 8.0);    // RHS2 is a second RHS set: ignored
  EXPECT_EQ(m.colUpper[0], 3.0);    // BND2 is a second bound set: ignored
  EXPECT_EQ(m.cost, (std::vector<double>{1, -1}));
}

TEST(MpsReader, ObjsenseMaxNegatesCostsAndOffset) {
  const char* text =
      "NAME\n"
      "OBJSENSE\n"
      "    MAX\n"
      "ROWS\n"
      " N obj\n"
      " L r\n"
      "COLUMNS\n"
      " x obj 3 r 1\n"
      "RHS\n"
      " rhs obj 2 r 4\n"
      "ENDATA\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "max", MpsFormat::kFree, &info);
  EXPECT_TRUE(info.maximise);
  EXPECT_EQ(m.cost[0], -3.0);
  EXPECT_EQ(m.objectiveOffset, 2.0);  // max 3x - 2  ==  -min(-3x + 2)
}

// A malformed input, the line the error must point at and a phrase the message must contain.
struct BadCase {
  const char* label;
  std::string text;
  int line;
  const char* phrase;
};

std::string withHeader(const std::string& body) {
  return "NAME bad\nROWS\n N obj\n L r1\n E r2\nCOLUMNS\n x obj 1 r1 1\n y r2 1\n" + body;
}

TEST(MpsReader, MalformedInputsNameLineAndExpectation) {
  const std::vector<BadCase> cases = {
      {"unknown section", withHeader("FOO\nENDATA\n"), 9, "unknown section 'FOO'"},
      {"unknown row in COLUMNS", "NAME\nROWS\n N obj\nCOLUMNS\n x nope 1\nENDATA\n", 5,
       "unknown row 'nope'"},
      {"unknown row in RHS", withHeader("RHS\n rhs r9 1\nENDATA\n"), 10, "unknown row 'r9'"},
      {"unknown column in BOUNDS", withHeader("BOUNDS\n UP b z 1\nENDATA\n"), 10,
       "unknown column 'z'"},
      {"bad number in COLUMNS", "NAME\nROWS\n N obj\nCOLUMNS\n x obj 1.2.3\nENDATA\n", 5,
       "bad number '1.2.3'"},
      {"nan in RHS", withHeader("RHS\n rhs r1 nan\nENDATA\n"), 10, "bad number 'nan'"},
      {"bad number in BOUNDS", withHeader("BOUNDS\n UP b x 1e\nENDATA\n"), 10, "bad number '1e'"},
      {"missing value", "NAME\nROWS\n N obj\nCOLUMNS\n x obj\nENDATA\n", 5, "expected"},
      {"missing bound value", withHeader("BOUNDS\n UP x\nENDATA\n"), 10, "expected"},
      {"duplicate row", "NAME\nROWS\n N obj\n L r\n G r\nCOLUMNS\nENDATA\n", 5,
       "duplicate row 'r'"},
      {"duplicate entry", withHeader(" y r2 2\nENDATA\n"), 9, "duplicate entry"},
      {"duplicate RHS", withHeader("RHS\n rhs r1 1\n rhs r1 2\nENDATA\n"), 11, "duplicate RHS"},
      {"unknown row type", "NAME\nROWS\n X r\nENDATA\n", 3, "unknown row type 'X'"},
      {"unknown bound type", withHeader("BOUNDS\n XX b x 1\nENDATA\n"), 10,
       "unknown bound type 'XX'"},
      {"lower above upper", withHeader("BOUNDS\n LO b x 5\n UP b x 3\nENDATA\n"), 11,
       "lower <= upper"},
      {"missing ENDATA", withHeader("RHS\n rhs r1 1\n"), 11, "expected ENDATA"},
      {"empty input", "", 1, "expected ENDATA"},
      {"section order", "NAME\nCOLUMNS\nROWS\nENDATA\n", 2, "before ROWS"},
      {"section twice", withHeader("RHS\nRHS\nENDATA\n"), 10, "section RHS after RHS"},
      {"data before section", " N obj\nENDATA\n", 1, "before any section"},
      {"wrong field count", withHeader(" z obj 1 r1\nENDATA\n"), 9, "expected"},
      {"unterminated marker",
       "NAME\nROWS\n N obj\nCOLUMNS\n M 'MARKER' 'INTORG'\n x obj 1\nENDATA\n", 7, "'INTEND'"},
      {"bad marker", "NAME\nROWS\n N obj\nCOLUMNS\n M 'MARKER' 'INTBEG'\nENDATA\n", 5,
       "unknown marker"},
      {"infinite matrix entry", "NAME\nROWS\n N obj\nCOLUMNS\n x obj 1e31\nENDATA\n", 5,
       "infinite"},
      {"objsense", "NAME\nOBJSENSE\n    UP\nROWS\nENDATA\n", 3, "expected MIN or MAX"},
      {"infinite equality RHS", withHeader("RHS\n rhs r2 1e30\nENDATA\n"), 10, "row 'r2'"},
      {"range on objective", withHeader("RANGES\n rng obj 1\nENDATA\n"), 10, "objective row"},
  };
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.label);
    try {
      lp::readMpsFromString(c.text, "bad.mps");
      ADD_FAILURE() << "no exception for: " << c.label;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      const std::string prefix = "bad.mps:" + std::to_string(c.line) + ":";
      EXPECT_EQ(msg.rfind(prefix, 0), 0u) << msg;
      EXPECT_NE(msg.find(c.phrase), std::string::npos) << msg;
    }
  }
}

// Numbers are decimal (sign, digits, point, exponent) or an infinity word (Inf, Infinity, any
// case): what MPS writers produce. strtod's other spellings (hex, hex floats, nan, prefixes of
// "infinity") are errors naming file:line, wherever the number stands.
TEST(MpsReader, NumbersAreDecimalOrInfinityWords) {
  auto rhsModel = [](const std::string& value) {
    return withHeader("RHS\n rhs r1 " + value + "\nENDATA\n");
  };
  const std::vector<std::pair<std::string, double>> good = {
      {"12", 12.0},        {"-3.5", -3.5},     {".5", 0.5},          {"1.", 1.0},
      {"+1e-4", 1e-4},     {"2.5E+03", 2500},  {"007", 7.0},         {"-0", 0.0},
      {"1e30", kInf},      {"Inf", kInf},      {"INFINITY", kInf},   {"+infinity", kInf},
      {"1E999", kInf}};
  for (const auto& [text, value] : good) {
    SCOPED_TRACE(text);
    const Model m = lp::readMpsFromString(rhsModel(text), "num.mps");
    EXPECT_EQ(m.rowUpper[0], value);  // r1 is an L row: its RHS is the upper bound
  }
  // -inf as the upper bound of an L row is rejected by the row check, so check it in BOUNDS.
  const Model lo = lp::readMpsFromString(withHeader("BOUNDS\n LO b x -Inf\nENDATA\n"), "num.mps");
  EXPECT_EQ(lo.colLower[colOf(lo, "x")], -kInf);
  const std::vector<std::string> bad = {"0x10", "0X1p3", "-0x1", "nan", "NaN", "-nan",
                                        "infinit", "infx", "1e", "e5", ".", "+", "1.2.3",
                                        "1d3", "1e+", "1,5", "--1", "1e5.0"};
  for (const std::string& text : bad) {
    SCOPED_TRACE(text);
    for (const std::string& mps :
         {rhsModel(text), withHeader("BOUNDS\n UP b x " + text + "\nENDATA\n"),
          withHeader("RANGES\n rng r1 " + text + "\nENDATA\n")}) {
      try {
        lp::readMpsFromString(mps, "num.mps");
        ADD_FAILURE() << "accepted " << text;
      } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind("num.mps:10:", 0), 0u) << msg;
        EXPECT_NE(msg.find("bad number '" + text + "'"), std::string::npos) << msg;
      }
    }
    try {  // in COLUMNS, line 5
      lp::readMpsFromString("NAME\nROWS\n N obj\nCOLUMNS\n x obj " + text + "\nENDATA\n", "num.mps");
      ADD_FAILURE() << "accepted " << text << " in COLUMNS";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind("num.mps:5: bad number", 0), 0u) << e.what();
    }
  }
  // An infinity word is a number, but not a finite matrix entry.
  try {
    lp::readMpsFromString("NAME\nROWS\n N obj\nCOLUMNS\n x obj Inf\nENDATA\n", "num.mps");
    ADD_FAILURE() << "accepted an infinite cost";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("infinite"), std::string::npos) << e.what();
  }
}

// Integer columns (markers, BV, UI, LI) and semi-continuous ones (SC) are read as continuous
// columns of the LP relaxation, counted in MpsInfo and announced by a warning.
TEST(MpsReader, IntegerAndSemiContinuousColumnsAreRelaxedAndSaySo) {
  const std::string text =
      "NAME mip\n"
      "ROWS\n"
      " N obj\n"
      " L r\n"
      "COLUMNS\n"
      " M1 'MARKER' 'INTORG'\n"
      " x obj 1 r 1\n"
      " M2 'MARKER' 'INTEND'\n"
      " b obj 1 r 1\n"
      " u obj 1 r 1\n"
      " l obj 1 r 1\n"
      " s obj 1 r 1\n"
      " t obj 1 r 1\n"
      " c obj 1 r 1\n"
      "RHS\n"
      " rhs r 10\n"
      "BOUNDS\n"
      " BV bnd b\n"
      " UI bnd u 7\n"
      " LI bnd l 2\n"
      " UI bnd x 4\n"
      " LO bnd s 2\n"
      " SC bnd s 5\n"
      " SC bnd t\n"
      " UP bnd c 3\n"
      "ENDATA\n";
  MpsInfo info;
  const Model m = lp::readMpsFromString(text, "mip.mps", MpsFormat::kAuto, &info);
  auto bounds = [&](const std::string& name) {
    const int j = colOf(m, name);
    return std::make_pair(m.colLower[j], m.colUpper[j]);
  };
  EXPECT_EQ(bounds("x"), std::make_pair(0.0, 4.0));   // marker and UI: counted once
  EXPECT_EQ(bounds("b"), std::make_pair(0.0, 1.0));   // BV: [0, 1]
  EXPECT_EQ(bounds("u"), std::make_pair(0.0, 7.0));
  EXPECT_EQ(bounds("l"), std::make_pair(2.0, kInf));
  EXPECT_EQ(bounds("s"), std::make_pair(0.0, 5.0));   // s = 0 or 2 <= s <= 5: hull [0, 5]
  EXPECT_EQ(bounds("t"), std::make_pair(0.0, kInf));  // SC without value: no upper bound
  EXPECT_EQ(bounds("c"), std::make_pair(0.0, 3.0));   // continuous
  EXPECT_EQ(info.numIntegerColumns, 4);
  EXPECT_EQ(info.numSemiContinuousColumns, 2);
  EXPECT_TRUE(info.lpRelaxation());
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_EQ(info.warnings[0],
            "mip.mps: 4 integer columns (MARKER INTORG/INTEND, BV, UI, LI) and 2 semi-continuous "
            "columns (SC) are solved as continuous: the LP relaxation is solved");

  MpsInfo plain;
  lp::readMpsFromString(kSmallFixed, "small", MpsFormat::kAuto, &plain);
  EXPECT_FALSE(plain.lpRelaxation());
  EXPECT_TRUE(plain.warnings.empty());
}

TEST(MpsReader, TruncatedFilesAlwaysThrowNeverCrash) {
  // Every prefix of a valid file that cuts before ENDATA is rejected with a line number.
  const std::string full = kSmallFixed;
  const std::size_t endPos = full.find("ENDATA");
  for (std::size_t len = 0; len < endPos; len += 7) {
    EXPECT_THROW(lp::readMpsFromString(full.substr(0, len), "cut"), std::invalid_argument) << len;
  }
}

TEST(MpsReader, MissingFileNamesThePath) {
  const std::string path = kDataDir + "/does-not-exist.mps";
  try {
    lp::readMps(path);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(lp::readMps(kDataDir), std::invalid_argument);  // a directory
}

TEST(MpsReader, EveryDataInstanceParsesTheSameInFixedAndFree) {
  struct Dims {
    const char* file;
    int rows, cols;
  };
  // Sizes from shared/lp-instances/README.md (rows exclude the objective).
  const std::vector<Dims> dims = {
      {"smalllp.mps", 3, 3},      {"afiro.mps", 27, 32},      {"adlittle.mps", 56, 97},
      {"israel.mps", 174, 142},   {"standata.mps", 359, 1075}, {"scrs8.mps", 490, 1169},
      {"stair.mps", 356, 467},    {"etamacro.mps", 400, 688}, {"25fv47.mps", 821, 1571},
  };
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDataDir)) {
    if (entry.path().extension() != ".mps") continue;
    ++seen;
    SCOPED_TRACE(entry.path().string());
    const Model fixed = lp::readMps(entry.path().string(), MpsFormat::kFixed);
    const Model free = lp::readMps(entry.path().string(), MpsFormat::kFree);
    expectSameModel(fixed, free);
    EXPECT_NO_THROW(fixed.validate());
    for (const Dims& d : dims)
      if (entry.path().filename() == d.file) {
        EXPECT_EQ(fixed.numRows(), d.rows);
        EXPECT_EQ(fixed.numCols(), d.cols);
      }
  }
  EXPECT_GE(seen, static_cast<int>(dims.size()));
}

TEST(MpsReader, DataInstanceSpotChecks) {
  // afiro: hand-read from the file (R09 is E with RHS 0; X01 has no cost and enters R09 with -1).
  const Model afiro = lp::readMps(kDataDir + "/afiro.mps");
  const int r09 = rowOf(afiro, "R09"), x01 = colOf(afiro, "X01");
  EXPECT_EQ(afiro.rowLower[r09], 0.0);
  EXPECT_EQ(afiro.rowUpper[r09], 0.0);
  EXPECT_EQ(entry(afiro, r09, x01), -1.0);
  EXPECT_EQ(afiro.cost[x01], 0.0);
  const int x50 = rowOf(afiro, "X50");  // L row with RHS 310.
  EXPECT_EQ(afiro.rowLower[x50], -kInf);
  EXPECT_EQ(afiro.rowUpper[x50], 310.0);
  // etamacro: the first bound is FX DMELEC00 1.98.
  const Model eta = lp::readMps(kDataDir + "/etamacro.mps");
  const int d = colOf(eta, "DMELEC00");
  EXPECT_EQ(eta.colLower[d], 1.98);
  EXPECT_EQ(eta.colUpper[d], 1.98);
}

}  // namespace

namespace {

// Mutation fuzzing: random character edits, line deletions and duplications of afiro.mps must
// either read (a valid model) or throw std::invalid_argument with a "<source>:<line>:" message;
// anything else (another exception type, a crash, a hang) fails the test. Fixed seed.
TEST(MpsReader, MutatedFilesEitherReadOrThrowInvalidArgument) {
  std::ifstream in(kDataDir + "/afiro.mps");
  const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(original.size(), 1000u);
  std::mt19937_64 rng(424242);
  const std::string alphabet = " \t\n*-+.eE0123456789XRNLGUPFMIBV'";
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    std::string text = original;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t pos = rng() % text.size();
      switch (rng() % 4) {
        case 0: text[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.erase(pos, 1 + rng() % 12); break;
        case 2: text.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        default: {  // duplicate or drop a whole line
          const std::size_t b = text.rfind('\n', pos), eol = text.find('\n', pos);
          const std::size_t start = b == std::string::npos ? 0 : b + 1;
          const std::size_t end = eol == std::string::npos ? text.size() : eol + 1;
          const std::string line = text.substr(start, end - start);
          if (rng() % 2) text.insert(start, line);
          else text.erase(start, end - start);
        }
      }
      if (text.empty()) text = "X";
    }
    try {
      const Model m = lp::readMpsFromString(text, "fuzz");
      m.validate();
      ++accepted;
    } catch (const std::invalid_argument& e) {
      ++rejected;
      EXPECT_EQ(std::string(e.what()).rfind("fuzz:", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(rejected, 500);  // most edits break something
  EXPECT_GT(accepted, 10);   // some edits (e.g. in numbers) keep a valid file
}

}  // namespace
