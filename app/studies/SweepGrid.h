// app::SweepGrid — the grid of a parameter sweep (`lpctl sweep SCENARIO --vary ...`): the
// scenario, the options every point shares, and one axis per --vary, as pure functions.
//
// --vary forms (NAME is any option of the scenario, app::scenarioOptions):
//   NAME=LO:HI:STEP   numbers LO, LO+STEP, ... up to HI (HI included when it is on the grid within
//                     1e-9 STEP); each value is written with 12 significant digits, so 0.1 steps
//                     give 0.3, not 0.30000000000000004. Number and integer options only.
//   NAME=V1,V2,...    the listed values. A list-valued option (weights, x0-offset, ...) takes
//                     ';'-separated entries per value: --vary weights=10;1,1;1 is the two values
//                     "10,1" and "1,1".
// Every value is checked up front with the option's own rule (parseOptions); errors name the
// --vary text and the option. --out and --name are the sweep's, not a point's: they cannot vary;
// neither can --plot (the scenario command's figure switch, not a scenario option).
//
// Grid order: the Cartesian product with the FIRST --vary as the slowest axis (outer loop) and
// the last as the fastest, like nested loops written in the order given. Point index i in
// [0, size()) is that order's position.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "app/cli/Options.h"
#include "app/output/RunJson.h"

namespace app {

struct SweepAxis {
  std::string name;                 // option name, no "--"
  std::string unit;                 // the option's unit ("" = none)
  std::vector<std::string> values;  // as option text (lists comma-separated)
  bool numeric = false;             // every value one number (plots use a numeric axis)
};

struct SweepGrid {
  std::string scenario;
  OptionMap base;                // options shared by every point (not --out, --name)
  std::vector<SweepAxis> axes;   // in --vary order: axes[0] slowest

  std::size_t size() const;      // product of the axes' sizes (1 for no axis)
  // The axis values of point `index` (one per axis, in axis order). std::out_of_range past size().
  std::vector<std::string> pointValues(std::size_t index) const;
  // base + the point's axis values.
  OptionMap pointOptions(std::size_t index) const;
};

// LO:HI:STEP as values (see above). Throws std::invalid_argument naming `option` when a part is
// not a number, STEP <= 0, HI < LO, or there would be more than 100000 values.
std::vector<std::string> rangeValues(const std::string& range, const std::string& option);

// One --vary text against the scenario's options. Throws std::invalid_argument ("--vary 'x=1':
// ...") for a missing '=', an unknown option, --out/--name/--plot, an empty value, a range for a
// non-number option, or a value its option rejects.
SweepAxis parseVary(const std::string& text, const std::vector<OptionSpec>& scenarioOptions,
                    const std::string& scenario);

// The grid of `scenario` (checked: known, base options known to it and not also varied, axes
// distinct). Throws std::invalid_argument naming the input.
SweepGrid makeSweepGrid(const std::string& scenario, const OptionMap& base,
                        const std::vector<std::string>& varyTexts);

// The grid description file (DIR/sweep-grid.json) as JSON, and back (std::invalid_argument
// naming `source` for a malformed one).
Json sweepGridJson(const SweepGrid& grid);
SweepGrid sweepGridFromJson(const Json& j, const std::string& source);

}  // namespace app
