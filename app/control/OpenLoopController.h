// app::OpenLoopController — `robot --controller open-loop` (issue 19): applies recorded inputs
// instead of closing the loop, to check a model against another simulator or to replay torques.
//
// The schedule is a CSV file with the header `t,u1..ur` (s, then the inputs in their units) and
// rows at strictly increasing times; each row's input is held from its t until the next row's t
// (the last row's for ever), and the input before the first row's t is zero. The controller
// samples the schedule at t_k: the input held over [t_k, t_k + dt] is the row with the largest
// t ≤ t_k (within 1e-9 of a sample time counts as on it: a row written at t = 0.003 s belongs to
// sample 3 of a 1 ms run). No file: zero input throughout. The bounds of the LP options are not
// applied: open loop is the plant's own response. It solves no LP (ControlStats::hasLp false).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "app/control/Controller.h"

namespace app {

// The rows of an input file, checked.
struct InputSchedule {
  std::vector<double> times;  // s, strictly increasing
  Eigen::MatrixXd inputs;     // r × rows: column j is held from times[j]
};

// Reads `path` for `numInputs` inputs (trajectories/TimeSeriesCsv.h's strict rules). Throws
// std::invalid_argument "--input-file PATH:LINE: ..." (one line) naming what was wrong and what
// was expected: a missing or unreadable file, an empty file, a header other than t,u1..ur, a row
// with another number of cells, a cell that is not a number, a non-finite value, a time not
// above the previous row's, no data row.
InputSchedule readInputSchedule(const std::string& path, int numInputs);

class OpenLoopController final : public Controller {
 public:
  // numInputs r ≥ 1; `schedule` of r inputs (empty times: zero input).
  OpenLoopController(InputSchedule schedule, int numInputs);
  std::string name() const override { return "open-loop"; }
  // u = the schedule's input at in.t; no allocation after the first call.
  ControlStats control(const ControlInput& in, Eigen::VectorXd* u) override;

 private:
  InputSchedule schedule_;
  int numInputs_;
  size_t next_ = 0;  // first row not yet reached (times are visited in increasing order)
};

}  // namespace app
