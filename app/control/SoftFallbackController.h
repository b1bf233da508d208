// app::SoftFallbackController — `--on-infeasible soft`: a hard-bounded LP controller that, at a
// sample whose LP has no optimum (typically infeasible: the state already violates a bound the
// prediction cannot leave in one step, or the arm's wall), applies the input of the same LP with
// its state bounds and constraints L1-penalised instead (lp::HorizonLp's soft state bounds).
//
// Contract:
//   - The primary controller runs every sample. Only when its status is not optimal does the
//     fallback (a HorizonController on the same plant model, reference, bounds and input bounds,
//     with softStateBoundWeight > 0) solve the sample; if that is optimal its input is applied and
//     ControlStats says so (softFallback, hardStatus = the primary's status); status is then the
//     fallback's (optimal), iterations and solveMicros are both LPs' sums. If the fallback fails
//     too, the primary's stats are returned (the closed loop holds the previous input, as hold).
//   - The soft LP is the least-violating input: with a penalty weight well above the tracking
//     weights (kSoftFallbackWeightFactor × the largest tracking or terminal weight, at least
//     kSoftFallbackWeightFactor) the violation is minimised first, then the tracking error.
//   - As a SampleColumns it adds the CSV column lp_soft_fallback (1 at a sample whose input came
//     from the soft LP, else 0).
//   - Allocation: the fallback's LP is built at its first use (once per run, inside the loop);
//     the samples after that allocate no more than the two controllers do on their own.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/control/Controller.h"
#include "app/run/SampleColumns.h"

namespace app {

inline constexpr double kSoftFallbackWeightFactor = 1e3;

class SoftFallbackController final : public Controller, public SampleColumns {
 public:
  // Both non-null; the fallback must be a soft-bounded LP controller (never infeasible).
  SoftFallbackController(std::unique_ptr<Controller> primary, std::unique_ptr<Controller> fallback);
  std::string name() const override { return primary_->name(); }
  ControlStats control(const ControlInput& in, Eigen::VectorXd* u) override;
  SampleColumns* sampleColumns() override { return this; }
  void interruptSolvesWith(const volatile std::sig_atomic_t* flag) override {
    primary_->interruptSolvesWith(flag);
    fallback_->interruptSolvesWith(flag);
  }

  std::vector<std::string> names() const override;
  void record(const SampleContext& s, double* values) override;

 private:
  std::unique_ptr<Controller> primary_, fallback_;
  bool lastFellBack_ = false;
};

}  // namespace app
