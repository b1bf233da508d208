#include "app/control/SoftFallbackController.h"

#include <stdexcept>
#include <utility>

#include "app/output/CsvColumns.h"

namespace app {

SoftFallbackController::SoftFallbackController(std::unique_ptr<Controller> primary,
                                               std::unique_ptr<Controller> fallback)
    : primary_(std::move(primary)), fallback_(std::move(fallback)) {
  if (!primary_ || !fallback_) throw std::invalid_argument("SoftFallbackController: null controller");
}

ControlStats SoftFallbackController::control(const ControlInput& in, Eigen::VectorXd* u) {
  lastFellBack_ = false;
  const ControlStats hard = primary_->control(in, u);
  if (!hard.hasLp || hard.status == lp::Status::kOptimal) return hard;
  ControlStats soft = fallback_->control(in, u);
  if (soft.status != lp::Status::kOptimal) {
    ControlStats failed = hard;  // the hard LP's reason; the loop holds the previous input
    failed.iterations += soft.iterations;
    failed.solveMicros += soft.solveMicros;
    return failed;
  }
  lastFellBack_ = true;
  soft.softFallback = true;
  soft.hardStatus = hard.status;
  soft.iterations += hard.iterations;
  soft.solveMicros += hard.solveMicros;
  return soft;
}

std::vector<std::string> SoftFallbackController::names() const { return {csv::kLpSoftFallback}; }

void SoftFallbackController::record(const SampleContext&, double* values) {
  values[0] = lastFellBack_ ? 1.0 : 0.0;
}

}  // namespace app
