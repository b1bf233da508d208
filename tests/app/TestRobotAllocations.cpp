// Issues 19 and 20: no heap allocation per sample in lpctl's own code on a robot's loop. A
// robot's sample allocates only inside Simbody, so the whole closed loop of a robot scenario must
// allocate per sample exactly what the same Simbody calls allocate on their own: the loop's
// per-sample count (from the difference of two run lengths) equals that of a bare MultibodyPlant
// doing the sample's Simbody work from the same start with the same inputs: one model, one
// position-and-Jacobian query of the tip per wall linearisation (--wall), one step. Measured
// (Simbody 3.7): MultibodyPlant::step 7 per derivative evaluation inside
// calcAccelerationIgnoringConstraints (about 35 per 1 ms sample; 2 per evaluation inside
// realize(Stage::Acceleration) with dynamics::ForwardDynamics::kRealize); model() on
// the UR5 32 (3n + 4 inside calcM, 10 inside calcResidualForceIgnoringConstraints), on the
// cart-pole's Taylor model 140 (its 9 accelerations: 5 calcM, 9 residuals); the tip's Jacobian
// 11 inside calcStationJacobian (UR5), 4 inside multiplyByStationJacobian (n <= 4). The CSV's
// tip position (ee_x..) needs no Jacobian and allocates none (it queried one until issue 20:
// 11 allocations per UR5 sample, 4 per cart-pole sample). Our own code: 0, asserted here.
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/LoopAllocations.h"
#include "app/run/RunScenario.h"
#include "dynamics/MultibodyPlant.h"
#include "dynamics/robot/UrdfReader.h"

namespace {

std::string modelPath(const std::string& file) { return std::string(LPCTL_SOURCE_DIR) + "/models/" + file; }

using lpctl_test::LoopRun;
using lpctl_test::runLoop;

// Simbody's allocations in samples [from, to) of the loop's own work replayed on a bare plant
// from the same start with the same inputs (so the integrator takes the same steps): the model
// at x(k), `tipQueries` position-and-Jacobian queries of the tip at x(k), the step.
long simbodyAllocations(const std::string& file, const LoopRun& loop, int tipQueries, int from, int to,
                        const dynamics::MultibodyPlantOptions& options = {}) {
  dynamics::MultibodyPlant plant(dynamics::readUrdfFile(modelPath(file)), options);
  const int tip = plant.description().leafFrames().front();
  plant.reset(loop.x.col(0), 0.0);
  dynamics::LinearModel m;
  Eigen::Vector3d p;
  Eigen::MatrixXd J;
  Eigen::VectorXd u(plant.numInputs());
  long counted = 0;
  for (int k = 0; k < to; ++k) {
    EXPECT_LE((plant.state() - loop.x.col(k)).lpNorm<Eigen::Infinity>(), 1e-12) << "replay left the loop at " << k;
    u = loop.u.col(k);
    const long before = lpctl_test::appAllocations();
    plant.model(&m);
    for (int q = 0; q < tipQueries; ++q) plant.framePositionAndJacobianInto(plant.state(), tip, &p, &J);
    plant.step(u);
    if (k >= from) counted += lpctl_test::appAllocations() - before;
  }
  return counted;
}

TEST(RobotAllocations, TheLoopAllocatesOnlyInsideSimbody) {
  // The one-step LP, holding the
  // UR5's posture under gravity from 0.01 rad off, the tool's position recorded every sample.
  const app::OptionMap options{{"horizon", "1"}, {"path", ""},
                               {"posture", "0,-1.5708,1.5708,-1.5708,-1.5708,0"},
                               {"x0-offset", "0.01,0.01,0.01,0.01,0.01,0.01,0,0,0,0,0,0"}};
  const int n1 = 40, n2 = 80;
  const LoopRun shorter = runLoop("ur5-circle", options, n1), longer = runLoop("ur5-circle", options, n2);
  const long loop = longer.allocations - shorter.allocations;  // samples n1 .. n2 - 1
  const long simbody = simbodyAllocations("ur5.urdf", longer, 0, n1 - 1, n2 - 1);
  EXPECT_GT(simbody, 0);  // Simbody does allocate (so the count is of something)
  EXPECT_EQ(loop, simbody) << "allocations over samples " << n1 << ".." << n2 - 1 << ": loop " << loop
                           << ", Simbody's own in the same calls " << simbody;
}

TEST(RobotAllocations, TheHorizonLoopOfUr5CircleAllocatesOnlyInsideSimbody) {
  // ur5-circle's own receding horizon (H = 10, factored inputs) on its circle.
  const app::OptionMap options{};
  const int n1 = 240, n2 = 280;  // after the first samples' pivots have sized the LP's storage
  const LoopRun shorter = runLoop("ur5-circle", options, n1), longer = runLoop("ur5-circle", options, n2);
  const long loop = longer.allocations - shorter.allocations;
  const long simbody = simbodyAllocations("ur5.urdf", longer, 0, n1 - 1, n2 - 1);
  EXPECT_GT(simbody, 0);
  EXPECT_EQ(loop, simbody) << "allocations over samples " << n1 << ".." << n2 - 1 << ": loop " << loop
                           << ", Simbody's own in the same calls " << simbody;
}

TEST(RobotAllocations, TheHorizonLoopWithATaskWallAllocatesOnlyInsideSimbody) {
  // ur5-circle's horizon loop with a task-space wall on the tool (z <= 0.5 m), linearised every
  // sample from one position-and-Jacobian query of the tool (issue 20: the row G = n^T J was
  // built through a temporary, 1 allocation per sample).
  const app::OptionMap options{{"wall", "tool0:0,0,1,0.5"}};
  const int n1 = 240, n2 = 280;
  const LoopRun shorter = runLoop("ur5-circle", options, n1), longer = runLoop("ur5-circle", options, n2);
  const long loop = longer.allocations - shorter.allocations;
  const long simbody = simbodyAllocations("ur5.urdf", longer, 1, n1 - 1, n2 - 1);
  EXPECT_GT(simbody, 0);
  EXPECT_EQ(loop, simbody) << "allocations over samples " << n1 << ".." << n2 - 1 << ": loop " << loop
                           << ", Simbody's own in the same calls " << simbody;
}

TEST(RobotAllocations, TheCartpoleTaylorModelLoopAllocatesOnlyInsideSimbody) {
  // cartpole-balance: the Taylor model's A changes every sample, so the horizon controller
  // discretises it anew every sample (issue 20: 26 allocations per sample through
  // lp::discretize and Eigen's exp(), now lp::Discretizer's held storage).
  dynamics::MultibodyPlantOptions plant;
  plant.linearization = dynamics::ModelLinearization::kTaylor;
  plant.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  plant.actuatedJoints = {0};  // the cart (the pole's joint has effort limit 0)
  // With the Kalman filter (time-varying: it discretises the Taylor model at x̂ every sample,
  // issue 20: 28 allocations per sample) the model is Simbody's at x̂, as many as at x.
  const app::OptionMap kalman{{"estimator", "kalman"}, {"measure", "positions"}, {"noise-std", "1e-4"},
                              {"estimate-disturbance", "true"}};
  for (const app::OptionMap& options : {app::OptionMap{}, kalman}) {
    const int n1 = 240, n2 = 280;
    const LoopRun shorter = runLoop("cartpole-balance", options, n1),
                  longer = runLoop("cartpole-balance", options, n2);
    const long loop = longer.allocations - shorter.allocations;
    const long simbody = simbodyAllocations("cartpole.urdf", longer, 0, n1 - 1, n2 - 1, plant);
    EXPECT_GT(simbody, 0);
    EXPECT_EQ(loop, simbody) << (options.empty() ? "" : "--estimator kalman: ") << "allocations over samples "
                             << n1 << ".." << n2 - 1 << ": loop " << loop << ", Simbody's own in the same calls "
                             << simbody;
  }
}

}  // namespace
