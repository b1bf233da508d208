// app::plotSweep — `lpctl sweep ... --plot` / `lpctl sweep-merge DIR --plot`: DIR/sweep.svg from a
// sweep table (app/studies/SweepTable.h), drawn with the SVG writer of `lpctl plot`
// (app/output/Svg.h).
//   one varied parameter:  line panels over it: max tracking error per state (log axis; the
//                          arm: end effector), RMS error, max |u| and effort, samples at the input
//                          bound, LP solve time median and max (log axis). A failed point leaves
//                          a gap. A non-number parameter (a list, a solver) is drawn over the
//                          point number, its values in the x label.
//   two varied parameters: heat maps over (first, second) of the max and RMS error of the
//                          first state (the arm: the end effector), the effort and the samples at
//                          the input bound.
#pragma once

#include <string>

#include "app/studies/SweepGrid.h"
#include "app/studies/SweepTable.h"

namespace app {

// Throws std::invalid_argument for more than two or no varied parameters (checked up front by
// the sweep command), std::runtime_error when the SVG cannot be written.
void plotSweep(const SweepGrid& grid, const SweepTable& table, const std::string& svgPath);

}  // namespace app
