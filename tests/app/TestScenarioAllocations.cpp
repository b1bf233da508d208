// Issue 20: no heap allocation per sample in any controller or estimator, on the whole closed
// loop of every simulation scenario (the robots': tests/app/TestRobotAllocations.cpp). Counted:
// PreparedScenario::run() over samples [n1, n2) (the difference of two run lengths, after the
// first samples have sized the LP's storage), against what Simbody allocates on its own when a
// bare plant of the same kind replays the loop's Simbody work from the same start with the same
// inputs (so the integrator takes the same steps): one model per sample, one end-effector
// position and Jacobian per wall linearisation, one step. The loop's count must equal it: our
// own code (reference, measurement noise, disturbance, Kalman filter, one-step LP, horizon LP,
// LQR, soft fallback, recording) adds nothing.
//
// Simbody's own, measured (Simbody 3.7, 1 ms samples; printed by each case): Plant::step
// (PointMass, TwoLinkArm) 7 per derivative evaluation inside calcAccelerationIgnoringConstraints
// (dynamics/detail/OperatorDynamics.h; 2 inside realize(Stage::Acceleration) with
// ForwardDynamics::kRealize), 35 per sample (5-stage Merson step); TwoLinkArm::model (and
// modelAt, at the Kalman estimate) 20, inside calcM and calcResidualForceIgnoringConstraints (10
// each); the arm's end-effector Jacobian for arm-wall's wall 4, inside multiplyByStationJacobian
// (2 per column): mass 35, arm 55, arm-wall 59 per sample. The integrator chain is not Simbody
// and allocates nothing. So arm-wall's controller allocates 4 per sample, all Simbody's (8 on a
// sample where --on-infeasible soft also solves the soft LP, which linearises the wall again).
//
// Not per sample, and not counted: --on-infeasible soft builds its soft-bounded LP at the first
// sample that needs it (arm-wall --horizon 1: 354 allocations at sample 643). Building it any
// earlier would scale the LP and set its tie-break from another sample's data, so change its
// answers; the count here starts after that sample. Nor the loop's log lines of the first 20
// LP failures or fallbacks (app/run/ClosedLoop.h), written to the caller's stream.
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/LoopAllocations.h"
#include "app/output/CsvColumns.h"
#include "app/run/RunScenario.h"
#include "dynamics/InputDisturbance.h"
#include "dynamics/PointMass.h"
#include "dynamics/TwoLinkArm.h"

namespace {

using lpctl_test::LoopRun;
using lpctl_test::runLoop;

enum class PlantKind { kMass, kArm, kChain };

// Simbody's allocations in samples [from, to) of the loop's Simbody work replayed on a bare plant.
long simbodyAllocations(PlantKind kind, const std::string& disturbance, bool wall, const LoopRun& loop,
                        int from, int to) {
  if (kind == PlantKind::kChain) return 0;  // not Simbody: nothing to replay
  std::unique_ptr<dynamics::Plant> plant;
  dynamics::TwoLinkArm* arm = nullptr;
  if (kind == PlantKind::kMass) {
    plant = std::make_unique<dynamics::PointMass>();
  } else {
    auto a = std::make_unique<dynamics::TwoLinkArm>();
    arm = a.get();
    plant = std::move(a);
  }
  if (!disturbance.empty())
    plant->setDisturbance(dynamics::parseInputDisturbance(disturbance, plant->numInputs(), 1, "--disturbance"));
  plant->reset(loop.x.col(0), 0.0);
  dynamics::LinearModel m;
  Eigen::VectorXd u(plant->numInputs());
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  long counted = 0;
  for (int k = 0; k < to; ++k) {
    EXPECT_LE((plant->state() - loop.x.col(k)).lpNorm<Eigen::Infinity>(), 1e-12) << "replay left the loop at " << k;
    u = loop.u.col(k);
    const long before = lpctl_test::appAllocations();
    plant->model(&m);
    const int linearisations = !wall ? 0 : loop.softFallback.size() && loop.softFallback[k] != 0.0 ? 2 : 1;
    for (int q = 0; q < linearisations; ++q) {
      sum += arm->endEffectorPosition();
      sum += arm->endEffectorJacobian().row(1).transpose();
    }
    plant->step(u);
    if (k >= from) counted += lpctl_test::appAllocations() - before;
  }
  EXPECT_TRUE(sum.allFinite());
  return counted;
}

struct Case {
  std::string scenario;
  app::OptionMap options;
  PlantKind plant;
  bool wall = false;
  int n1 = 240, n2 = 300;  // samples counted: n1 - 1 .. n2 - 2 (the last sample takes no step)
};

void expectOnlySimbodyAllocates(const Case& c) {
  std::string what = c.scenario;
  for (const auto& [name, value] : c.options) what += " --" + name + " " + value;
  SCOPED_TRACE(what);
  const LoopRun shorter = runLoop(c.scenario, c.options, c.n1), longer = runLoop(c.scenario, c.options, c.n2);
  const long loop = longer.allocations - shorter.allocations;
  const auto d = c.options.find("disturbance");
  const long simbody = simbodyAllocations(c.plant, d == c.options.end() ? "" : d->second, c.wall, longer,
                                          c.n1 - 1, c.n2 - 1);
  if (c.plant != PlantKind::kChain) {
    EXPECT_GT(simbody, 0);  // so the count is of something
  }
  std::printf("  %s: %.1f allocations per sample, all Simbody's\n", what.c_str(),
              static_cast<double>(simbody) / (c.n2 - c.n1));
  EXPECT_EQ(loop, simbody) << what << ": allocations over samples " << c.n1 << ".." << c.n2 - 1
                           << ": loop " << loop << ", Simbody's own in the same calls " << simbody;
}

const app::OptionMap kKalman{{"estimator", "kalman"}, {"measure", "positions"}, {"noise-std", "1e-4"}};

app::OptionMap with(app::OptionMap base, const app::OptionMap& more) {
  for (const auto& [k, v] : more) base[k] = v;
  return base;
}

TEST(ScenarioAllocations, TheMassLoopsAllocateOnlyInsideSimbody) {
  expectOnlySimbodyAllocates({"mass", {}, PlantKind::kMass});
  expectOnlySimbodyAllocates({"mass-offset", {}, PlantKind::kMass});  // horizon LP, H = 50
  expectOnlySimbodyAllocates({"mass-lqr", {}, PlantKind::kMass});
  expectOnlySimbodyAllocates({"mass-lqr", with(kKalman, {{"estimate-disturbance", "true"}, {"disturbance", "sin:0.5:3"}}), PlantKind::kMass});
  expectOnlySimbodyAllocates({"mass", with(kKalman, {{"estimate-disturbance", "true"}, {"disturbance", "const:0.5"}}), PlantKind::kMass});
  expectOnlySimbodyAllocates({"mass-offset", {{"on-infeasible", "soft"}}, PlantKind::kMass});
}

TEST(ScenarioAllocations, TheArmLoopsAllocateOnlyInsideSimbody) {
  expectOnlySimbodyAllocates({"arm-circle", {}, PlantKind::kArm});
  expectOnlySimbodyAllocates({"arm-circle", {{"disturbance", "sin:0.5:3"}}, PlantKind::kArm});
  expectOnlySimbodyAllocates({"arm-circle", {{"noise-std", "1e-4"}}, PlantKind::kArm});
  expectOnlySimbodyAllocates({"arm-offset", {}, PlantKind::kArm});  // horizon LP, factored inputs
  expectOnlySimbodyAllocates({"arm-offset", kKalman, PlantKind::kArm});
  expectOnlySimbodyAllocates(
      {"arm-offset", with(kKalman, {{"estimate-disturbance", "true"}, {"disturbance", "random:0.5"}}), PlantKind::kArm});
}

TEST(ScenarioAllocations, TheArmWallLoopsAllocateOnlyInsideSimbodysJacobian) {
  expectOnlySimbodyAllocates({"arm-wall", {}, PlantKind::kArm, true});
  expectOnlySimbodyAllocates({"arm-wall", kKalman, PlantKind::kArm, true});  // the wall at x̂
  expectOnlySimbodyAllocates({"arm-wall", {{"on-infeasible", "soft"}}, PlantKind::kArm, true});
  // One-step LP: the wall is infeasible from sample 643 on and the soft LP applies its input (built
  // at 643, see the header); counted after it and after the loop's log of the first 20 such
  // samples (lines into the caller's stream).
  expectOnlySimbodyAllocates({"arm-wall", {{"horizon", "1"}, {"on-infeasible", "soft"}}, PlantKind::kArm, true, 670, 730});
}

TEST(ScenarioAllocations, TheChainLoopsAllocateNothing) {
  expectOnlySimbodyAllocates({"chain", {}, PlantKind::kChain});  // one-step LP, n = 400
  expectOnlySimbodyAllocates({"chain", with(kKalman, {{"measure", "full"}, {"estimate-disturbance", "true"}, {"disturbance", "step:0.0525:1"}}), PlantKind::kChain});
  // chain-long's horizon LP (m = 200) reallocated its factor at samples 727, 1491, ... (issue 20).
  expectOnlySimbodyAllocates({"chain-long", {}, PlantKind::kChain, false, 240, 760});
}

}  // namespace
