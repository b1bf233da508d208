// lp::readMps — reads a linear program in MPS format (fixed or free) into an lp::Model.
//
// Sections: NAME, optional OBJSENSE (MIN/MAX), ROWS, COLUMNS, optional RHS, RANGES, BOUNDS, then
// ENDATA (required). Lines starting with '*' and blank lines are comments.
//
// Conventions (the ones GLPK, CLP and HiGHS follow):
// - ROWS: N/E/L/G. The first N row is the objective; entries, RHS and ranges of further N rows are
//   ignored (counted in MpsInfo::ignoredFreeRows).
// - COLUMNS: MARKER lines ('MARKER' with 'INTORG'/'INTEND') are accepted; integrality is ignored
//   (the model is continuous: its LP relaxation, see "Integer and semi-continuous columns" below).
//   Default column bounds are [0, +inf). A column may appear in several groups (entries are merged); the same
//   (row, column) entry twice is an error.
// - RHS: E row -> [rhs, rhs], L -> (-inf, rhs], G -> [rhs, +inf); default rhs 0. An RHS on the
//   objective row is a constant: model.objectiveOffset = -rhs (so the objective is cᵀx - rhs, as in
//   GLPK/CLP/HiGHS), also reported in MpsInfo::objectiveRhs. Only the first RHS/RANGES/BOUNDS set
//   name is used; lines of other sets are ignored; a line with an omitted (blank) set name
//   belongs to the set in use.
// - RANGES with value R: L -> [rhs-|R|, rhs], G -> [rhs, rhs+|R|], E -> [rhs, rhs+R] if R > 0,
//   [rhs+R, rhs] if R < 0, [rhs, rhs] if R == 0. RANGES on the objective row are an error, on
//   further N rows ignored. An infinite RHS that leaves a row without a finite bound it needs
//   (e.g. E row = +inf) is an error.
// - BOUNDS: UP, LO, FX, FR, MI (lower -inf), PL (upper +inf), BV ([0,1], integer), LI/UI (as LO/UP,
//   integer), SC (semi-continuous, x = 0 or lower <= x <= value: upper = value, +inf when the value
//   is omitted or infinite). UP with a negative value on a column whose lower bound is still the default 0 sets the
//   lower bound to -inf (the common convention; a warning is added to MpsInfo::warnings).
//   A resulting lower bound above the upper bound is an error naming the line of the last bound.
// - Numbers: decimal notation with an optional sign, point and exponent (12, -3.5, .5, 1., 1e-4,
//   2.5E+03), or an infinity word as MPS writers spell it (Inf, Infinity, any case, optional
//   sign). Anything else that strtod would take (hex 0x10, hex floats, nan) is an error naming
//   file:line. Numbers with |v| >= 1e30 (or an infinity word) in RHS, RANGES and BOUNDS mean
//   infinity; in COLUMNS they are an error. (The solvers read bounds from 1e20 on as infinite:
//   lp::solverBound.)
// - Integer and semi-continuous columns (markers, BV, UI, LI; SC) are solved as continuous: the
//   model is the LP relaxation, semi-continuous bounds relaxed to [min(lower, 0), max(upper, 0)].
//   MpsInfo counts them and adds the warning "<source>: ... the LP relaxation is solved".
// - OBJSENSE MAX negates the costs and the offset (the model always minimises); MpsInfo::maximise
//   records it so that a caller can report the objective with the original sign.
//
// Fixed format: fields in columns 2-3, 5-12, 15-22, 25-36, 40-47, 50-61 (1-based); names may contain
// spaces; the columns between fields must be blank. Free format: whitespace-separated tokens; names
// cannot contain spaces; the RHS/RANGES/BOUNDS set name may be omitted. MpsFormat::kAuto tries
// strict fixed first and falls back to free (a file that is valid in both reads the same either way
// unless names contain spaces, which only fixed allows).
//
// Errors: any malformed input (file not found, unknown section or section out of order, unknown row
// or column name, bad number, missing or extra fields, duplicate row or entry, missing ENDATA,
// bounds lower > upper) throws std::invalid_argument "<source>:<line>: <what was expected>".
// The reader is a single pass over the lines: it never loops and never reads past the text.
// Cost: O(file size) with hashed name look-ups.
#pragma once

#include <string>
#include <vector>

#include "lp/model/Model.h"

namespace lp {

enum class MpsFormat { kAuto, kFixed, kFree };

// Facts about a read file that do not fit in lp::Model.
struct MpsInfo {
  MpsFormat formatUsed = MpsFormat::kAuto;  // kFixed or kFree after a successful read
  std::string objectiveRowName;             // empty if the file has no N row
  double objectiveRhs = 0.0;                // RHS given on the objective row (offset = -this)
  bool maximise = false;                    // OBJSENSE MAX was given (costs were negated)
  // Columns declared integer (inside INTORG/INTEND markers, or with a BV, UI or LI bound) and
  // semi-continuous ones (SC bound); each column counted once. Both are solved as continuous.
  int numIntegerColumns = 0;
  int numSemiContinuousColumns = 0;
  // True when the model is the LP relaxation of a mixed-integer or semi-continuous program.
  bool lpRelaxation() const { return numIntegerColumns > 0 || numSemiContinuousColumns > 0; }
  int ignoredFreeRows = 0;                  // N rows after the first (dropped)
  std::vector<std::string> warnings;        // "<source>:<line>: ..." for convention-based choices
};

// Reads the file at `path`. Row and column names are stored in the model (rowNames/colNames).
Model readMps(const std::string& path, MpsFormat format = MpsFormat::kAuto, MpsInfo* info = nullptr);

// Reads MPS text; `sourceName` is used in error messages in place of a file name.
Model readMpsFromString(const std::string& text, const std::string& sourceName,
                        MpsFormat format = MpsFormat::kAuto, MpsInfo* info = nullptr);

}  // namespace lp
