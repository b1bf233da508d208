// The receding-horizon controller's targets (app/control/HorizonController.h) go through a memo
// of the reference keyed by the exact time (trajectories/ReferenceMemo.h, issue 20): every
// sample's n × H targets must still be, bit for bit, the reference evaluated at the documented
// times t(j) = t_k + (j + δ)·Δt_pred (Δt_pred = dt: (k + j + δ)·dt), on the arm-offset set-up at
// Δt_pred = 10 ms, 5 ms and dt, while the reference itself is evaluated far less than H times a
// sample. The controller also keeps the last Δt_pred / dt samples' targets and copies column
// j + 1 of the sample that many before when its time is bitwise this column's (fillTargets'
// ring, issue 20, fifth round): the same check covers it, and a Δt_pred that is not a multiple
// of dt (the ring's column rarely matches: the memo answers) and one above the ring's bound
// (lp::kMaxTargetPeriod samples: no ring, the memo alone).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <Eigen/Dense>

#include "app/control/HorizonController.h"
#include "dynamics/TwoLinkArm.h"
#include "trajectories/TaskCircle.h"

namespace {

class CountingReference final : public trajectories::Reference {
 public:
  explicit CountingReference(const trajectories::Reference& inner) : inner_(inner) {}
  int size() const override { return inner_.size(); }
  void evaluate(double t, Eigen::VectorXd* xd) const override {
    ++calls;
    inner_.evaluate(t, xd);
  }
  mutable long long calls = 0;

 private:
  const trajectories::Reference& inner_;
};

// repeats: also check that the memo answered most times (the documented grids only).
void checkTargets(double predictionDt, bool atNextSample, bool repeats = true) {
  const trajectories::ArmCircleReference arm(trajectories::CircleSpec{}, trajectories::ArmGeometry{},
                                             trajectories::ElbowBranch::kPositive, 2.0);
  const CountingReference ref(arm);
  app::HorizonControllerSettings s;
  s.base.weights = Eigen::Vector4d(10.0, 10.0, 1.0, 1.0);
  s.base.uLower = Eigen::Vector2d::Constant(-50.0);
  s.base.uUpper = Eigen::Vector2d::Constant(50.0);
  s.base.xLower = Eigen::Vector4d::Constant(-100.0);
  s.base.xUpper = Eigen::Vector4d::Constant(100.0);
  s.base.referenceAtNextSample = atNextSample;
  s.horizon = 50;
  s.predictionDt = predictionDt;
  s.discretization = lp::Discretization::kZeroOrderHold;
  s.factoredInputs = true;
  app::HorizonController controller(s, 4, 2, ref, nullptr);
  app::HorizonTrace trace;
  controller.recordTrace(&trace);
  dynamics::TwoLinkArm plant;
  Eigen::VectorXd xd(4), xdNext(4), u = Eigen::VectorXd::Zero(2);
  arm.evaluate(0.0, &xd);
  plant.reset(xd + Eigen::Vector4d(0.05, 0.05, 0.0, 0.0), 0.0);
  dynamics::LinearModel model;
  const double dt = 1e-3;
  const int samples = 400;
  for (int k = 0; k < samples; ++k) {
    const double t = plant.time();
    arm.evaluate(t, &xd);
    arm.evaluate(t + dt, &xdNext);
    const Eigen::VectorXd x = plant.state();
    plant.model(&model);
    app::ControlInput in;
    in.t = t;
    in.x = &x;
    in.xd = &xd;
    in.xdNext = &xdNext;
    in.model = &model;
    in.dt = dt;
    controller.control(in, &u);
    ASSERT_EQ(controller.lastSolution().status, lp::Status::kOptimal) << "sample " << k;
    plant.step(u);
  }
  ASSERT_EQ(static_cast<int>(trace.targets.size()), samples);
  const double delay = atNextSample ? 1.0 : 0.0;
  const double dtPred = predictionDt > 0.0 ? predictionDt : dt;
  Eigen::VectorXd direct(4);
  for (int k = 0; k < samples; ++k)
    for (int j = 0; j < s.horizon; ++j) {
      const double t = k * dt;  // the arm's plant.time() is exactly k·dt
      const double tj = dtPred == dt ? (std::round(t / dt) + j + delay) * dt : t + (j + delay) * dtPred;
      arm.evaluate(tj, &direct);
      ASSERT_EQ(std::memcmp(trace.targets[k].col(j).data(), direct.data(), 4 * sizeof(double)), 0)
          << "Δt_pred " << dtPred << ", sample " << k << ", step " << j << ", t = " << tj;
    }
  std::printf("[targets] Δt_pred %g s: %lld reference evaluations over %d samples of H = %d\n",
              dtPred, ref.calls, samples, s.horizon);
  // At least 90 % of the H·samples times were repeats (measured: ~2 new times a sample).
  if (repeats) {
    EXPECT_LT(ref.calls, s.horizon * samples / 10);
  }
}

TEST(HorizonTargets, MemoisedTargetsAreTheReferencesAtTenMillisecondSteps) { checkTargets(1e-2, true); }
TEST(HorizonTargets, MemoisedTargetsAreTheReferencesAtFiveMillisecondSteps) { checkTargets(5e-3, true); }
TEST(HorizonTargets, MemoisedTargetsAreTheReferencesAtTheSampleTime) { checkTargets(0.0, false); }
TEST(HorizonTargets, KeptTargetsAreTheReferencesAtTheSampleTimeOneSampleOn) { checkTargets(0.0, true); }
TEST(HorizonTargets, TargetsAreTheReferencesAtStepsThatAreNotMultiplesOfTheSampleTime) {
  checkTargets(2.5e-3, true, /*repeats=*/false);
}
TEST(HorizonTargets, TargetsAreTheReferencesAtStepsAboveTheKeptRange) {
  checkTargets((lp::kMaxTargetPeriod + 6) * 1e-3, false, /*repeats=*/false);
}

}  // namespace
