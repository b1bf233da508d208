// dynamics::ModelLinearization::kTaylor (issue 19): the robot's model as the first-order Taylor
// expansion of its forward dynamics at the state and the input held. The exact forward dynamics
// f(x, u) = [q̇; M⁻¹(S u − c − G − D q̇)] comes from the relinearised model of the same plant at the
// same state (whose B u + g is exactly q̈ there), so the tests compare the two models of one
// plant: equal at the expansion point, second-order close around it, and the cart-pole's upright
// posture unstable in A (which the relinearised model cannot show).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "dynamics/MultibodyPlant.h"
#include "dynamics/robot/UrdfReader.h"

namespace {

using dynamics::LinearModel;
using dynamics::ModelLinearization;
using dynamics::MultibodyPlant;
using dynamics::MultibodyPlantOptions;

std::string modelPath(const std::string& file) { return std::string(LPCTL_SOURCE_DIR) + "/models/" + file; }

MultibodyPlant plantOf(const std::string& file, ModelLinearization lin) {
  MultibodyPlantOptions o;
  o.linearization = lin;
  if (file == "cartpole.urdf") o.actuatedJoints = {0};  // the pole's hinge is passive
  return MultibodyPlant(dynamics::readUrdfFile(modelPath(file)), o);
}

// ẋ = f(x, u) exactly: the relinearised model at x gives A x + B u + g with A = [0 I; 0 −M⁻¹D].
Eigen::VectorXd exactDerivative(const MultibodyPlant& exact, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  LinearModel m;
  exact.modelAt(x, &m);
  return m.A * x + m.B * u + m.g;
}

Eigen::VectorXd predicted(const LinearModel& m, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  return m.A * x + m.B * u + m.g;
}

struct Case {
  const char* file;
  Eigen::VectorXd x;
  Eigen::VectorXd u;
};

class TaylorModel : public ::testing::TestWithParam<int> {
 protected:
  Case caseOf(int i) {
    if (i == 0) {
      Eigen::VectorXd x(4), u(1);
      x << 0.1, 0.3, -0.2, 0.7;
      u << 3.0;
      return {"cartpole.urdf", x, u};
    }
    Eigen::VectorXd x(12), u(6);
    x << 0.2, -1.3, 1.4, -1.6, -1.5, 0.3, 0.4, -0.3, 0.5, 0.2, -0.6, 0.8;
    u << 10, -40, 20, 3, -2, 1;
    return {"ur5.urdf", x, u};
  }
};

TEST_P(TaylorModel, EqualsTheForwardDynamicsAtTheExpansionPoint) {
  const Case c = caseOf(GetParam());
  MultibodyPlant taylor = plantOf(c.file, ModelLinearization::kTaylor);
  const MultibodyPlant exact = plantOf(c.file, ModelLinearization::kRelinearized);
  taylor.reset(c.x, 0.0);
  // The expansion input is the one held over the last sample: step once with u, then expand at
  // the state reached.
  taylor.step(c.u);
  const Eigen::VectorXd x = taylor.state();
  LinearModel m;
  taylor.model(&m);
  const Eigen::VectorXd f = exactDerivative(exact, x, c.u);
  EXPECT_LE((predicted(m, x, c.u) - f).norm(), 1e-9 * (1.0 + f.norm())) << c.file;
  // B is the relinearised model's B at x (M⁻¹S is exact, no differences).
  LinearModel r;
  exact.modelAt(x, &r);
  EXPECT_LE((m.B - r.B).norm(), 1e-12 * r.B.norm()) << c.file;
}

TEST_P(TaylorModel, IsSecondOrderCloseAroundTheExpansionPoint) {
  const Case c = caseOf(GetParam());
  MultibodyPlant taylor = plantOf(c.file, ModelLinearization::kTaylor);
  const MultibodyPlant exact = plantOf(c.file, ModelLinearization::kRelinearized);
  taylor.reset(c.x, 0.0);
  taylor.step(c.u);
  const Eigen::VectorXd x = taylor.state();
  LinearModel m;
  taylor.model(&m);
  Eigen::VectorXd dir = Eigen::VectorXd::LinSpaced(x.size(), -1.0, 1.0);
  dir.normalize();
  double previous = 0.0;
  for (double step : {1e-2, 1e-3}) {
    const Eigen::VectorXd y = x + step * dir;
    const double err = (predicted(m, y, c.u) - exactDerivative(exact, y, c.u)).norm();
    // The relinearised model is only zeroth-order in x: its error is first order.
    LinearModel atX;
    exact.modelAt(x, &atX);
    const double relinErr = (predicted(atX, y, c.u) - exactDerivative(exact, y, c.u)).norm();
    EXPECT_LT(err, 0.1 * relinErr) << c.file << " step " << step;
    if (previous > 0.0) {
      EXPECT_LT(err, previous * 0.02) << c.file << ": not second order (step 1e-3)";
    }
    previous = err;
  }
}

INSTANTIATE_TEST_SUITE_P(CartpoleAndUr5, TaylorModel, ::testing::Values(0, 1));

TEST(TaylorModelCartpole, UprightPoleIsUnstableAndCouplesToTheCart) {
  MultibodyPlant taylor = plantOf("cartpole.urdf", ModelLinearization::kTaylor);
  taylor.reset(Eigen::VectorXd::Zero(4), 0.0);
  LinearModel m;
  taylor.model(&m);
  const Eigen::MatrixXd A = m.A;
  // x = [cart, pole, cart', pole']: gravity tips the pole away from upright (∂θ̈/∂θ > 0) and the
  // cart's acceleration depends on the pole angle; the relinearised model's A has neither.
  EXPECT_GT(A(3, 1), 1.0);
  EXPECT_NE(A(2, 1), 0.0);
  // Uniform rod of mass m = 0.1 kg and length L = 1 m on a cart of 1 kg, pole's inertia m L²/3
  // about the pivot: θ̈ = (M + m) g (L/2) m / ((M + m) m L²/3 − (m L/2)²) θ (the classic result).
  const double mc = 1.0, mp = 0.1, L = 1.0, g = 9.81;
  const double expected = (mc + mp) * g * (L / 2) * mp / ((mc + mp) * mp * L * L / 3 - std::pow(mp * L / 2, 2));
  EXPECT_NEAR(A(3, 1), expected, 1e-6 * expected);
  const MultibodyPlant exact = plantOf("cartpole.urdf", ModelLinearization::kRelinearized);
  LinearModel r;
  exact.modelAt(Eigen::VectorXd::Zero(4), &r);
  EXPECT_EQ(Eigen::MatrixXd(r.A)(3, 1), 0.0);
}

}  // namespace
