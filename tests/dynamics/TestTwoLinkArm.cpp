// TwoLinkArm: Simbody's H and c against the closed-form two-link (slender rod) expressions,
// energy conservation, forward kinematics, the relinearised model, input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>

#include "dynamics/TwoLinkArm.h"
#include "DynamicsTestSupport.h"

namespace dynamics {
// Readable parameter names in gtest's output.
void PrintTo(const TwoLinkArmParameters& p, std::ostream* os) {
  *os << "{l1=" << p.l1 << ", l2=" << p.l2 << ", m1=" << p.m1 << ", m2=" << p.m2 << "}";
}
}  // namespace dynamics

namespace {

using dynamics::IntegratorSettings;
using dynamics::LinearModel;
using dynamics::TwoLinkArm;
using dynamics::TwoLinkArmParameters;

using dyntest::thrownMessage;

// Closed form for two uniform slender rods, derived from the kinetic energy
//   T = ½(I1 + m1 a1²) θ̇1² + ½ m2 |v_c2|² + ½ I2 (θ̇1 + θ̇2)²,
//   |v_c2|² = l1² θ̇1² + a2² (θ̇1 + θ̇2)² + 2 l1 a2 cos θ2 θ̇1 (θ̇1 + θ̇2),
// with a_i = l_i / 2 (centre of mass) and I_i = m_i l_i² / 12 (central inertia).
struct ClosedForm {
  explicit ClosedForm(const TwoLinkArmParameters& p)
      : l1(p.l1),
        a1(p.l1 / 2),
        a2(p.l2 / 2),
        m1(p.m1),
        m2(p.m2),
        I1(p.m1 * p.l1 * p.l1 / 12),
        I2(p.m2 * p.l2 * p.l2 / 12),
        l2(p.l2) {}

  Eigen::Matrix2d H(double th2) const {
    const double c2 = std::cos(th2);
    Eigen::Matrix2d h;
    h(0, 0) = I1 + I2 + m1 * a1 * a1 + m2 * (l1 * l1 + a2 * a2 + 2 * l1 * a2 * c2);
    h(0, 1) = h(1, 0) = I2 + m2 * (a2 * a2 + l1 * a2 * c2);
    h(1, 1) = I2 + m2 * a2 * a2;
    return h;
  }
  Eigen::Vector2d c(double th2, double w1, double w2) const {
    const double h = m2 * l1 * a2 * std::sin(th2);
    return Eigen::Vector2d(-h * (2 * w1 * w2 + w2 * w2), h * w1 * w1);
  }
  Eigen::Vector2d tip(double th1, double th2) const {
    return Eigen::Vector2d(l1 * std::cos(th1) + l2 * std::cos(th1 + th2),
                           l1 * std::sin(th1) + l2 * std::sin(th1 + th2));
  }
  Eigen::Vector2d tipVelocity(double th1, double th2, double w1, double w2) const {
    return Eigen::Vector2d(-l1 * std::sin(th1) * w1 - l2 * std::sin(th1 + th2) * (w1 + w2),
                           l1 * std::cos(th1) * w1 + l2 * std::cos(th1 + th2) * (w1 + w2));
  }
  // ∂tip/∂(θ1, θ2), rows x, y.
  Eigen::Matrix2d tipJacobian(double th1, double th2) const {
    const double s1 = std::sin(th1), c1 = std::cos(th1);
    const double s12 = std::sin(th1 + th2), c12 = std::cos(th1 + th2);
    Eigen::Matrix2d J;
    J << -l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12;
    return J;
  }
  double kinetic(double th2, double w1, double w2) const {
    const Eigen::Vector2d w(w1, w2);
    return 0.5 * w.dot(H(th2) * w);
  }
  double l1, a1, a2, m1, m2, I1, I2, l2;
};

double relErr(const Eigen::MatrixXd& got, const Eigen::MatrixXd& exact) {
  return (got - exact).cwiseAbs().maxCoeff() / std::max(1.0, exact.cwiseAbs().maxCoeff());
}

Eigen::VectorXd randomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-4.0, 4.0);
  Eigen::VectorXd x(4);
  x << angle(rng), angle(rng), rate(rng), rate(rng);
  return x;
}

const TwoLinkArmParameters kDefault{};
const TwoLinkArmParameters kUneven{0.7, 1.3, 2.0, 0.45};

class ArmWithParameters : public ::testing::TestWithParam<TwoLinkArmParameters> {};

TEST_P(ArmWithParameters, MassMatrixAndCoriolisMatchClosedFormAt100RandomStates) {
  const TwoLinkArmParameters p = GetParam();
  TwoLinkArm arm(p);
  const ClosedForm cf(p);
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd x = randomState(rng);
    const Eigen::Matrix2d H = arm.massMatrixAt(x);
    const Eigen::Vector2d c = arm.coriolisAt(x);
    ASSERT_LE(relErr(H, cf.H(x[1])), 1e-10) << "x = " << x.transpose() << "\nH =\n" << H;
    ASSERT_LE(relErr(c, cf.c(x[1], x[2], x[3])), 1e-10)
        << "x = " << x.transpose() << "\nc = " << c.transpose();
    ASSERT_NEAR(arm.kineticEnergyAt(x), cf.kinetic(x[1], x[2], x[3]),
                1e-10 * std::max(1.0, cf.kinetic(x[1], x[2], x[3])));
  }
  // The queries on a scratch state leave the simulated state alone.
  EXPECT_EQ(arm.state().norm(), 0.0);
  EXPECT_EQ(arm.time(), 0.0);
}

TEST_P(ArmWithParameters, EndEffectorMatchesForwardKinematics) {
  const TwoLinkArmParameters p = GetParam();
  TwoLinkArm arm(p);
  const ClosedForm cf(p);
  std::mt19937 rng(77);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd x = randomState(rng);
    ASSERT_LE(relErr(arm.endEffectorPositionAt(x), cf.tip(x[0], x[1])), 1e-12);
    ASSERT_LE(relErr(arm.endEffectorVelocityAt(x), cf.tipVelocity(x[0], x[1], x[2], x[3])), 1e-12);
  }
  // And at the simulated state, after some motion.
  Eigen::VectorXd x0(4);
  x0 << 0.2, 0.9, 0.6, -0.3;
  arm.reset(x0, 0.0);
  Eigen::VectorXd tau(2);
  tau << 0.4, -0.2;
  for (int k = 0; k < 200; ++k) arm.step(tau);
  const Eigen::VectorXd& x = arm.state();
  EXPECT_LE(relErr(arm.endEffectorPosition(), cf.tip(x[0], x[1])), 1e-12);
  EXPECT_LE(relErr(arm.endEffectorVelocity(), cf.tipVelocity(x[0], x[1], x[2], x[3])), 1e-12);
  EXPECT_LE(relErr(arm.massMatrix(), cf.H(x[1])), 1e-10);
  EXPECT_LE(relErr(arm.coriolis(), cf.c(x[1], x[2], x[3])), 1e-10);
  EXPECT_NEAR(arm.kineticEnergy(), cf.kinetic(x[1], x[2], x[3]), 1e-12);
}

TEST_P(ArmWithParameters, EndEffectorJacobianMatchesClosedFormAndFiniteDifferences) {
  const TwoLinkArmParameters p = GetParam();
  TwoLinkArm arm(p);
  const ClosedForm cf(p);
  std::mt19937 rng(4242);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd x = randomState(rng);
    const Eigen::Matrix2d J = arm.endEffectorJacobianAt(x);
    ASSERT_LE(relErr(J, cf.tipJacobian(x[0], x[1])), 1e-12) << "x = " << x.transpose();
    // Central differences of Simbody's own forward kinematics, step h: truncation O(h²) ≈ 1e-12
    // and rounding ≈ 1e-16 / h ≈ 1e-10 relative.
    const double h = 1e-6;
    Eigen::Matrix2d Jfd;
    for (int j = 0; j < 2; ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      Jfd.col(j) = (arm.endEffectorPositionAt(xp) - arm.endEffectorPositionAt(xm)) / (2 * h);
    }
    ASSERT_LE(relErr(J, Jfd), 1e-8) << "x = " << x.transpose();
    // The Jacobian maps joint rates to the tip velocity.
    ASSERT_LE(relErr(J * x.tail<2>(), arm.endEffectorVelocityAt(x)), 1e-12);
  }
  // At the simulated state, after some motion; the queries leave it alone.
  Eigen::VectorXd x0(4);
  x0 << -0.6, 2.1, 0.9, 1.4;
  arm.reset(x0, 0.0);
  for (int k = 0; k < 150; ++k) arm.step(Eigen::Vector2d(0.3, -0.7));
  const Eigen::VectorXd x = arm.state();
  EXPECT_LE(relErr(arm.endEffectorJacobian(), cf.tipJacobian(x[0], x[1])), 1e-12);
  EXPECT_EQ(arm.state(), x);
  // Linearising a wall p_y(q) <= y_w: over a small joint move the first-order prediction
  // p_y(q_k) + J_y (q − q_k) is off by O(|q − q_k|²) only.
  const Eigen::Vector2d dq(2e-3, -1e-3);
  Eigen::VectorXd xq = x;
  xq.head<2>() += dq;
  const double predicted = arm.endEffectorPosition()[1] + arm.endEffectorJacobian().row(1) * dq;
  EXPECT_LE(std::abs(arm.endEffectorPositionAt(xq)[1] - predicted), 4 * dq.squaredNorm());
}

TEST_P(ArmWithParameters, ModelIsTheRelinearisationAtTheCurrentState) {
  const TwoLinkArmParameters p = GetParam();
  TwoLinkArm arm(p);
  const ClosedForm cf(p);
  Eigen::VectorXd x0(4);
  x0 << -0.4, 1.9, 1.1, 2.3;
  arm.reset(x0, 0.0);
  LinearModel model;
  arm.model(&model);

  const Eigen::MatrixXd A = Eigen::MatrixXd(model.A);
  Eigen::MatrixXd Aexpected = Eigen::MatrixXd::Zero(4, 4);
  Aexpected.topRightCorner<2, 2>().setIdentity();
  EXPECT_EQ(A, Aexpected);
  EXPECT_EQ(model.A.nonZeros(), 2);

  const Eigen::Matrix2d Hinv = cf.H(x0[1]).inverse();
  ASSERT_EQ(model.B.rows(), 4);
  ASSERT_EQ(model.B.cols(), 2);
  EXPECT_EQ(model.B.topRows<2>().norm(), 0.0);
  EXPECT_LE(relErr(model.B.bottomRows<2>(), Hinv), 1e-10);
  ASSERT_EQ(model.g.size(), 4);
  EXPECT_EQ(model.g.head<2>().norm(), 0.0);
  EXPECT_LE(relErr(model.g.tail<2>(), -Hinv * cf.c(x0[1], x0[2], x0[3])), 1e-10);

  // The model's acceleration B u + g is what the plant does: over one short sample the
  // measured velocity change matches (B u + g) dt to first order.
  Eigen::VectorXd tau(2);
  tau << 0.8, -0.5;
  const Eigen::Vector4d xdotModel = Eigen::Vector4d(model.A * x0 + model.B * tau + model.g);
  arm.step(tau);
  const Eigen::Vector2d dv = (arm.state().tail<2>() - x0.tail<2>()) / arm.sampleTime();
  EXPECT_LE(relErr(dv, xdotModel.tail<2>()), 1e-2);

  // The model follows the state and reuses storage.
  const double* bData = model.B.data();
  arm.model(&model);
  EXPECT_EQ(model.B.data(), bData);
  EXPECT_LE(relErr(model.B.bottomRows<2>(), cf.H(arm.state()[1]).inverse()), 1e-10);
}

TEST_P(ArmWithParameters, ModelAtAnyStateIsTheClosedFormThereAndLeavesTheSimulationAlone) {
  const TwoLinkArmParameters p = GetParam();
  TwoLinkArm arm(p);
  const ClosedForm cf(p);
  Eigen::VectorXd x0(4), xq(4);
  x0 << -0.4, 1.9, 1.1, 2.3;
  xq << 0.7, -1.2, -0.3, 0.9;
  arm.reset(x0, 0.0);
  LinearModel at, here;
  arm.modelAt(xq, &at);
  const Eigen::Matrix2d Hinv = cf.H(xq[1]).inverse();
  EXPECT_LE(relErr(at.B.bottomRows<2>(), Hinv), 1e-10);
  EXPECT_LE(relErr(at.g.tail<2>(), -Hinv * cf.c(xq[1], xq[2], xq[3])), 1e-10);
  arm.model(&here);  // still the model at x0
  EXPECT_LE(relErr(here.B.bottomRows<2>(), cf.H(x0[1]).inverse()), 1e-10);
  EXPECT_EQ(arm.state(), x0);
  arm.modelAt(x0, &at);
  EXPECT_EQ(at.B, here.B);
  EXPECT_EQ(at.g, here.g);
  EXPECT_THROW(arm.modelAt(Eigen::VectorXd::Zero(3), &at), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(Parameters, ArmWithParameters, ::testing::Values(kDefault, kUneven));

TEST(TwoLinkArm, ZeroTorqueConservesKineticEnergyOver10s) {
  TwoLinkArm arm;
  Eigen::VectorXd x0(4);
  x0 << 0.3, 1.2, 1.5, -2.0;
  arm.reset(x0, 0.0);
  const double e0 = arm.kineticEnergy();
  ASSERT_GT(e0, 0.1);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    arm.step(zero);
    worst = std::max(worst, std::abs(arm.kineticEnergy() - e0) / e0);
  }
  EXPECT_LE(worst, 1e-8);
  EXPECT_EQ(arm.time(), 10000 * 1e-3);
  // The arm really moved (energy is not trivially conserved by standing still).
  EXPECT_GT((arm.state() - x0).norm(), 1.0);
}

TEST(TwoLinkArm, AtRestWithZeroTorqueStaysAtRest) {
  TwoLinkArm arm;
  Eigen::VectorXd x0(4);
  x0 << 0.5, -1.0, 0.0, 0.0;
  arm.reset(x0, 1.0);
  for (int k = 0; k < 100; ++k) arm.step(Eigen::VectorXd::Zero(2));
  EXPECT_EQ(arm.state(), x0);
  EXPECT_EQ(arm.time(), 1.0 + 100 * 1e-3);
}

TEST(TwoLinkArm, ConstantTorqueFromRestMatchesInitialAcceleration) {
  // From rest c = 0, so over the first sample q̈ ≈ H⁻¹ τ: θ̇(dt) ≈ H⁻¹ τ dt (to O(dt²)).
  TwoLinkArm arm(kUneven);
  const ClosedForm cf(kUneven);
  Eigen::VectorXd x0(4);
  x0 << 0.1, 0.7, 0.0, 0.0;
  arm.reset(x0, 0.0);
  Eigen::VectorXd tau(2);
  tau << 1.0, 0.3;
  arm.step(tau);
  const Eigen::Vector2d expected = cf.H(0.7).inverse() * Eigen::Vector2d(tau) * 1e-3;
  EXPECT_LE(relErr(arm.state().tail<2>() / 1e-3, expected / 1e-3), 1e-3);
}

TEST(TwoLinkArm, TimeIsExactlyKTimesDt) {
  const double dt = 1e-3;
  TwoLinkArm arm({}, IntegratorSettings{dt, 1e-10});
  Eigen::VectorXd tau(2);
  tau << 0.1, 0.1;
  for (int k = 0; k < 1000; ++k) arm.step(tau);
  EXPECT_EQ(arm.time(), 0.0 + 1000 * dt);
  EXPECT_GE(arm.integratorStats().stepsTaken, 1000);
}

TEST(TwoLinkArm, ReportsParametersAndSizes) {
  TwoLinkArm arm(kUneven);
  EXPECT_EQ(arm.parameters().l1, kUneven.l1);
  EXPECT_EQ(arm.parameters().l2, kUneven.l2);
  EXPECT_EQ(arm.parameters().m1, kUneven.m1);
  EXPECT_EQ(arm.parameters().m2, kUneven.m2);
  EXPECT_EQ(arm.numStates(), 4);
  EXPECT_EQ(arm.numInputs(), 2);
  EXPECT_EQ(arm.name(), "arm");
}

TEST(TwoLinkArm, RejectsBadInput) {
  EXPECT_NE(thrownMessage([] { TwoLinkArm({0.0, 1.0, 1.0, 1.0}); }).find("l1"), std::string::npos);
  EXPECT_NE(thrownMessage([] { TwoLinkArm({1.0, -1.0, 1.0, 1.0}); }).find("l2"), std::string::npos);
  EXPECT_NE(thrownMessage([] { TwoLinkArm({1.0, 1.0, 0.0, 1.0}); }).find("m1"), std::string::npos);
  EXPECT_NE(thrownMessage([] {
              TwoLinkArm({1.0, 1.0, 1.0, std::nan("")});
            }).find("m2"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              TwoLinkArm({}, IntegratorSettings{0.0, 1e-10});
            }).find("dt"),
            std::string::npos);
  EXPECT_NE(thrownMessage([] {
              TwoLinkArm({}, IntegratorSettings{1e-3, -1e-10});
            }).find("accuracy"),
            std::string::npos);

  TwoLinkArm arm;
  EXPECT_NE(thrownMessage([&] {
              arm.reset(Eigen::VectorXd::Zero(2), 0.0);
            }).find("must have size 4, got size 2"),
            std::string::npos);
  Eigen::VectorXd nanState = Eigen::VectorXd::Zero(4);
  nanState[3] = std::nan("");
  EXPECT_NE(thrownMessage([&] { arm.reset(nanState, 0.0); }).find("finite"), std::string::npos);
  EXPECT_NE(thrownMessage([&] { arm.step(Eigen::VectorXd::Zero(1)); }).find("size 2"),
            std::string::npos);
  Eigen::VectorXd nanTorque = Eigen::VectorXd::Zero(2);
  nanTorque[0] = std::nan("");
  EXPECT_NE(thrownMessage([&] { arm.step(nanTorque); }).find("finite"), std::string::npos);
  EXPECT_NE(thrownMessage([&] { arm.massMatrixAt(Eigen::VectorXd::Zero(3)); }).find("size 4"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] { arm.coriolisAt(nanState); }).find("finite"), std::string::npos);
  EXPECT_NE(thrownMessage([&] { arm.endEffectorJacobianAt(nanState); }).find("finite"),
            std::string::npos);
  EXPECT_EQ(arm.sampleIndex(), 0);
}

}  // namespace
