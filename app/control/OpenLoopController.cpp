#include "app/control/OpenLoopController.h"

#include <cmath>
#include <stdexcept>

#include "trajectories/TimeSeriesCsv.h"

namespace app {

InputSchedule readInputSchedule(const std::string& path, int numInputs) {
  std::vector<std::string> header{"t"};
  for (int i = 1; i <= numInputs; ++i) header.push_back("u" + std::to_string(i));
  trajectories::TimeSeriesTable table;
  try {
    table = trajectories::readTimeSeriesCsv(path, {header});
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--input-file ") + e.what());
  }
  InputSchedule s;
  s.times = std::move(table.times);
  s.inputs = table.values.transpose();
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
