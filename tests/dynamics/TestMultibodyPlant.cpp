// MultibodyPlant: M(q), the bias c(q, q̇), gravity and frame kinematics of spatial models against
// an independent model written in the test (tests/dynamics/RobotModels.h: Eigen forward
// kinematics, M = Σ m Jvᵀ Jv + Jωᵀ I Jω, c from the Lagrangian); energy conservation under
// gravity, damping's dissipated power, the relinearised model of an underactuated robot, the
// description's joint order, and the validation messages.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "dynamics/MultibodyPlant.h"
#include "dynamics/TwoLinkArm.h"
#include "DynamicsTestSupport.h"
#include "RobotModels.h"

namespace {

using dynamics::IntegratorSettings;
using dynamics::LinearModel;
using dynamics::MultibodyPlant;
using dynamics::MultibodyPlantOptions;
using dynamics::RobotDescription;
using dyntest::thrownMessage;

// For RecordProperty (shown in --gtest_output=xml): the measured figures the comments quote.
std::string scientific(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(2) << v;
  return s.str();
}

double relErr(const Eigen::MatrixXd& got, const Eigen::MatrixXd& exact) {
  return (got - exact).cwiseAbs().maxCoeff() / std::max(1.0, exact.cwiseAbs().maxCoeff());
}

Eigen::VectorXd randomState(std::mt19937& rng, int n, double rate = 2.0) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-rate, rate);
  Eigen::VectorXd x(2 * n);
  for (int i = 0; i < n; ++i) x[i] = angle(rng);
  for (int i = 0; i < n; ++i) x[n + i] = speed(rng);
  return x;
}

MultibodyPlantOptions withGravity(const Eigen::Vector3d& g) {
  MultibodyPlantOptions o;
  o.gravity = g;
  return o;
}

const Eigen::Vector3d kGravity(0, 0, -9.81);
// A gravity off the coordinate axes, so that every component of G is exercised.
const Eigen::Vector3d kOddGravity(1.5, -2.0, -9.0);

struct Model {
  const char* name;
  RobotDescription (*make)();
};
const Model kModels[] = {{"spatial", robottest::spatialRobot}, {"ur5", robottest::ur5LikeRobot}};

class SpatialModels : public ::testing::TestWithParam<Model> {};

TEST_P(SpatialModels, MassMatrixBiasAndGravityMatchAnIndependentModel) {
  const RobotDescription d = GetParam().make();
  const MultibodyPlant plant(d, withGravity(kOddGravity));
  const int n = d.numJoints();
  std::mt19937 rng(19);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = randomState(rng, n);
    const Eigen::VectorXd q = x.head(n), qd = x.tail(n);
    const Eigen::MatrixXd M = plant.massMatrixAt(x);
    const Eigen::MatrixXd Mref = robottest::kinematics(d, q).M;
    ASSERT_LE(relErr(M, Mref), 1e-12) << "x = " << x.transpose() << "\nM =\n" << M
                                      << "\nexpected\n" << Mref;
    // c from the Lagrangian by central differences of the independent M (h = 1e-5: error ~1e-10).
    const Eigen::VectorXd c = plant.coriolisAt(x);
    ASSERT_LE(relErr(c, robottest::lagrangeBias(d, q, qd)), 1e-8) << "x = " << x.transpose();
    // c is quadratic in q̇: c(q, 2 q̇) = 4 c(q, q̇) (no gravity or damping inside it).
    Eigen::VectorXd x2 = x;
    x2.tail(n) *= 2;
    ASSERT_LE(relErr(plant.coriolisAt(x2), 4 * c), 1e-12);
    // G against the independent −Σ m Jvᵀ g, and against −∂V/∂q of Simbody's potential energy.
    const Eigen::VectorXd G = plant.gravityForcesAt(x);
    ASSERT_LE(relErr(G, robottest::gravityForces(d, q, kOddGravity)), 1e-12);
    const double h = 1e-6;
    Eigen::VectorXd dV(n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      dV[k] = (plant.potentialEnergyAt(xp) - plant.potentialEnergyAt(xm)) / (2 * h);
    }
    ASSERT_LE(relErr(G, dV), 1e-8) << "G = " << G.transpose() << "\n∂V/∂q = " << dV.transpose();
    // T = ½ q̇ᵀ M q̇.
    ASSERT_NEAR(plant.kineticEnergyAt(x), 0.5 * qd.dot(Mref * qd),
                1e-12 * std::max(1.0, plant.kineticEnergyAt(x)));
  }
  // The queries on a scratch state leave the simulated state alone.
  EXPECT_EQ(plant.state().norm(), 0.0);
}

TEST_P(SpatialModels, FramePositionsJacobiansAndVelocitiesMatchForwardKinematics) {
  const RobotDescription d = GetParam().make();
  const MultibodyPlant plant(d, withGravity(kGravity));
  const int n = d.numJoints();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd x = randomState(rng, n);
    const Eigen::VectorXd q = x.head(n);
    for (int f = 0; f < static_cast<int>(d.frames.size()); ++f) {
      const Eigen::Vector3d p = plant.framePositionAt(x, f);
      ASSERT_LE(relErr(p, robottest::framePosition(d, q, f)), 1e-13) << d.frames[f].name;
      // The Jacobian is ∂p/∂q: central differences of Simbody's own positions.
      const Eigen::MatrixXd J = plant.frameJacobianAt(x, f);
      ASSERT_EQ(J.rows(), 3);
      ASSERT_EQ(J.cols(), n);
      const double h = 1e-6;
      Eigen::MatrixXd Jfd(3, n);
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        Jfd.col(k) = (plant.framePositionAt(xp, f) - plant.framePositionAt(xm, f)) / (2 * h);
      }
      ASSERT_LE(relErr(J, Jfd), 1e-8) << d.frames[f].name << "\nJ =\n" << J << "\nfd\n" << Jfd;
      // And maps joint speeds to the frame's velocity.
      ASSERT_LE(relErr(plant.frameVelocityAt(x, f), J * x.tail(n)), 1e-13) << d.frames[f].name;
      // The allocation-free form agrees (on the scratch state here).
      Eigen::Vector3d pInto;
      Eigen::MatrixXd JInto;
      plant.framePositionAndJacobianInto(x, f, &pInto, &JInto);
      ASSERT_EQ(pInto, p);
      ASSERT_EQ(JInto, J);
    }
  }
  // The base frame is the ground's: fixed, zero Jacobian.
  EXPECT_EQ(plant.frameJacobian(0).norm(), 0.0);
  EXPECT_THROW(plant.framePosition(static_cast<int>(d.frames.size())), std::invalid_argument);
}

TEST_P(SpatialModels, FreeMotionUnderGravityConservesEnergyFor2s) {
  // No damping, zero input: T + V is constant. Measured worst relative drift over 2 s at the
  // default accuracy 1e-10 (property relative_energy_drift): spatial 2.6e-11, UR5-like 7.0e-12.
  const RobotDescription d = GetParam().make();
  MultibodyPlant plant(d, withGravity(kGravity));
  const int n = d.numJoints();
  std::mt19937 rng(3);
  const Eigen::VectorXd x0 = randomState(rng, n, 1.0);
  plant.reset(x0, 0.0);
  const double e0 = plant.kineticEnergy() + plant.potentialEnergy();
  // Scale: the energy that moves (initial kinetic energy plus the potential energy range a
  // body's mass centre could swing through, m g · 1 m).
  double scale = plant.kineticEnergy();
  for (const auto& b : d.bodies) scale += b.mass * kGravity.norm() * 1.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(plant.numInputs());
  double worst = 0.0, vMin = 1e300, vMax = -1e300;
  for (int k = 0; k < 2000; ++k) {
    plant.step(zero);
    const double v = plant.potentialEnergy();
    vMin = std::min(vMin, v);
    vMax = std::max(vMax, v);
    worst = std::max(worst, std::abs(plant.kineticEnergy() + v - e0) / scale);
  }
  EXPECT_LE(worst, 1e-8) << "relative energy drift";
  RecordProperty("relative_energy_drift", scientific(worst));
  // It really fell: the potential energy changed by a good part of the scale.
  EXPECT_GT(vMax - vMin, 0.05 * scale);
}

TEST_P(SpatialModels, DampingDissipatesExactlyItsPower) {
  // dE/dt = −q̇ᵀ D q̇ with E = T + V and zero input: E(T) − E(0) = −∫ q̇ᵀ D q̇ dt, the integral by
  // Simpson's rule over 0.1 ms samples. The damping keeps every joint's decay time M_jj/d_j
  // above ~10 ms (the UR5's last wrist has M_jj ≈ 2.4e-4 kg·m²), so Simpson's error is
  // ~(dt/τ)⁴/180 ≈ 1e-11; the integration error is ~1e-11 too. Measured (property
  // relative_power_mismatch): spatial 2.0e-11, UR5-like 7.7e-13. (At 1 ms samples and 20×
  // the damping the UR5's wrist decays within a sample and Simpson's rule is off by 2e-5.)
  RobotDescription d = GetParam().make();
  for (size_t j = 0; j < d.joints.size(); ++j) d.joints[j].damping = 0.01 + 0.005 * j;
  MultibodyPlant plant(d, withGravity(kGravity), IntegratorSettings{1e-4});
  const int n = d.numJoints();
  Eigen::VectorXd D(n);
  for (int j = 0; j < n; ++j) D[j] = d.joints[j].damping;
  std::mt19937 rng(5);
  plant.reset(randomState(rng, n, 1.5), 0.0);
  const auto energy = [&] { return plant.kineticEnergy() + plant.potentialEnergy(); };
  const auto power = [&] {
    const Eigen::VectorXd qd = plant.state().tail(n);
    return qd.dot(D.asDiagonal() * qd);
  };
  const double e0 = energy();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(plant.numInputs());
  const double dt = plant.sampleTime();
  double integral = 0.0, pPrev = power();
  for (int k = 0; k < 2000; k += 2) {  // Simpson over pairs of samples: 0.2 s
    plant.step(zero);
    const double pMid = power();
    plant.step(zero);
    const double pEnd = power();
    integral += dt / 3 * (pPrev + 4 * pMid + pEnd);
    pPrev = pEnd;
  }
  const double lost = e0 - energy();
  EXPECT_GT(integral, 1e-3);  // it dissipated something measurable (J)
  EXPECT_LE(std::abs(lost - integral) / integral, 1e-8) << "lost " << lost << ", ∫ " << integral;
  RecordProperty("relative_power_mismatch", scientific(std::abs(lost - integral) / integral));

  // The model's A carries −M⁻¹D in its lower-right block.
  LinearModel m;
  plant.model(&m);
  const Eigen::MatrixXd A(m.A);
  const Eigen::MatrixXd Minv = plant.massMatrix().inverse();
  EXPECT_LE(relErr(A.bottomRightCorner(n, n), -Minv * D.asDiagonal()), 1e-12);
  EXPECT_EQ(A.topRightCorner(n, n), Eigen::MatrixXd::Identity(n, n));
  EXPECT_EQ(A.leftCols(n).norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Models, SpatialModels, ::testing::ValuesIn(kModels),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(MultibodyPlant, UnderactuatedModelHasTheActuatedColumnsOfMInverse) {
  const RobotDescription d = robottest::spatialRobot();
  MultibodyPlantOptions o = withGravity(kGravity);
  o.actuatedJoints = {3, 1};  // wrist, slide: input order differs from joint order
  MultibodyPlant plant(d, o);
  ASSERT_EQ(plant.numInputs(), 2);
  ASSERT_EQ(plant.numStates(), 8);
  const int n = 4;
  Eigen::VectorXd x0(8);
  x0 << 0.3, 0.05, -0.7, 1.1, 0.4, -0.2, 0.9, -1.3;
  plant.reset(x0, 0.0);
  LinearModel m;
  plant.model(&m);
  const Eigen::MatrixXd Mref = robottest::kinematics(d, x0.head(n)).M;
  const Eigen::MatrixXd Minv = Mref.inverse();
  ASSERT_EQ(m.B.rows(), 8);
  ASSERT_EQ(m.B.cols(), 2);
  EXPECT_EQ(m.B.topRows(n).norm(), 0.0);
  EXPECT_LE(relErr(m.B.bottomRows(n).col(0), Minv.col(3)), 1e-10);
  EXPECT_LE(relErr(m.B.bottomRows(n).col(1), Minv.col(1)), 1e-10);
  const Eigen::VectorXd h = robottest::lagrangeBias(d, x0.head(n), x0.tail(n)) +
                            robottest::gravityForces(d, x0.head(n), kGravity);
  EXPECT_EQ(m.g.head(n).norm(), 0.0);
  EXPECT_LE(relErr(m.g.tail(n), -Minv * h), 1e-8);
  // No damping: A = [0 I; 0 0] with only the identity stored.
  EXPECT_EQ(m.A.nonZeros(), n);

  // The plant does what the model says: the velocity change over one short sample is
  // (B u + g) dt to first order; u goes to the wrist and the slide only.
  const Eigen::Vector2d u(0.8, -3.0);
  const Eigen::VectorXd xdot = m.A * x0 + m.B * u + m.g;
  MultibodyPlant fine(d, o, IntegratorSettings{1e-5, 1e-12});
  fine.reset(x0, 0.0);
  fine.step(u);
  const Eigen::VectorXd dv = (fine.state().tail(n) - x0.tail(n)) / 1e-5;
  EXPECT_LE(relErr(dv, xdot.tail(n)), 1e-3);
}

TEST(MultibodyPlant, CartPoleMatchesItsClosedForm) {
  // A cart on a slider along x carrying a pole on an unactuated pin about y, upright at θ = 0
  // (the pole along +z): com at (x + l sin θ, 0, h + l cos θ), so
  //   M = [mc + mp, mp l cos θ; mp l cos θ, mp l² + I],  c = [−mp l sin θ θ̇², 0],
  //   G = ∂V/∂q = [0, −mp g l sin θ]   (V = mp g (h + l cos θ)).
  const double mc = 1.2, mp = 0.3, l = 0.4, h = 0.1, I = mp * 0.8 * 0.8 / 12, g = 9.81;
  RobotDescription d;
  d.name = "cart-pole";
  d.rootLink = "rail";
  d.joints = {robottest::joint("cart", dynamics::RobotJointType::kPrismatic, -1,
                               Eigen::Isometry3d::Identity(), {1, 0, 0}, "cart"),
              robottest::joint("pole", dynamics::RobotJointType::kContinuous, 0,
                               robottest::pose({0, 0, h}, Eigen::Matrix3d::Identity()), {0, 1, 0},
                               "pole")};
  d.bodies = {robottest::body(mc, {0, 0, 0}, {0.01, 0.01, 0.01}),
              robottest::body(mp, {0, 0, l}, {I, I, 0})};
  robottest::addLinkFrames(&d);
  MultibodyPlantOptions o = withGravity(Eigen::Vector3d(0, 0, -g));
  o.actuatedJoints = {0};
  MultibodyPlant plant(d, o);
  ASSERT_EQ(plant.numInputs(), 1);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = randomState(rng, 2);
    const double th = x[1], thd = x[3];
    Eigen::Matrix2d M;
    M << mc + mp, mp * l * std::cos(th), mp * l * std::cos(th), mp * l * l + I;
    ASSERT_LE(relErr(plant.massMatrixAt(x), M), 1e-14) << x.transpose();
    ASSERT_LE(relErr(plant.coriolisAt(x), Eigen::Vector2d(-mp * l * std::sin(th) * thd * thd, 0)),
              1e-14);
    ASSERT_LE(relErr(plant.gravityForcesAt(x), Eigen::Vector2d(0, -mp * g * l * std::sin(th))),
              1e-14);
    ASSERT_NEAR(plant.potentialEnergyAt(x), mp * g * (h + l * std::cos(th)), 1e-14);
    // B = [0; M⁻¹ e_cart]: the force reaches the pole only through the coupling.
    LinearModel m;
    plant.modelAt(x, &m);
    ASSERT_LE(relErr(m.B.bottomRows(2), M.inverse().col(0)), 1e-13);
  }
  // Upright at rest is an (unstable) equilibrium: no drift from exactly upright, a fall from
  // a tilt, towards the tilt.
  plant.reset(Eigen::VectorXd::Zero(4), 0.0);
  for (int k = 0; k < 100; ++k) plant.step(Eigen::VectorXd::Zero(1));
  EXPECT_EQ(plant.state().norm(), 0.0);
  plant.reset((Eigen::VectorXd(4) << 0, 0.05, 0, 0).finished(), 0.0);
  for (int k = 0; k < 300; ++k) plant.step(Eigen::VectorXd::Zero(1));
  EXPECT_GT(plant.state()[1], 0.1);
  EXPECT_LT(plant.state()[0], 0.0);  // the cart recoils as the pole falls forward
}

TEST(MultibodyPlant, JointOrderIsTheDescriptionsEvenWhenChildrenComeFirst) {
  // The spatial robot with its joints listed child-first: [elbow, yaw, wrist, slide]. The
  // plant builds parents first but keeps the description's order in x, M and the Jacobians.
  const RobotDescription d = robottest::spatialRobot();
  const int perm[4] = {2, 0, 3, 1};  // new index i holds old joint perm[i]
  int inverse[4];
  for (int i = 0; i < 4; ++i) inverse[perm[i]] = i;
  RobotDescription p = d;
  for (int i = 0; i < 4; ++i) {
    p.joints[i] = d.joints[perm[i]];
    p.bodies[i] = d.bodies[perm[i]];
    const int parent = d.joints[perm[i]].parentBody;
    p.joints[i].parentBody = parent < 0 ? -1 : inverse[parent];
  }
  for (auto& f : p.frames)
    if (f.body >= 0) f.body = inverse[f.body];
  const MultibodyPlant a(d, withGravity(kOddGravity)), b(p, withGravity(kOddGravity));
  std::mt19937 rng(11);
  const Eigen::VectorXd x = randomState(rng, 4);
  Eigen::VectorXd xp(8);
  for (int i = 0; i < 4; ++i) {
    xp[i] = x[perm[i]];
    xp[4 + i] = x[4 + perm[i]];
  }
  const Eigen::MatrixXd Ma = a.massMatrixAt(x), Mb = b.massMatrixAt(xp);
  const Eigen::VectorXd ca = a.coriolisAt(x), cb = b.coriolisAt(xp);
  const Eigen::VectorXd Ga = a.gravityForcesAt(x), Gb = b.gravityForcesAt(xp);
  const int tool = d.findFrame("tool");
  const Eigen::MatrixXd Ja = a.frameJacobianAt(x, tool), Jb = b.frameJacobianAt(xp, tool);
  // The same Simbody system underneath: bitwise the same numbers, permuted.
  for (int i = 0; i < 4; ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_EQ(Mb(i, k), Ma(perm[i], perm[k]));
    EXPECT_EQ(cb[i], ca[perm[i]]);
    EXPECT_EQ(Gb[i], Ga[perm[i]]);
    EXPECT_EQ(Jb.col(i), Ja.col(perm[i]));
  }
  EXPECT_EQ(a.framePositionAt(x, tool), b.framePositionAt(xp, tool));
}

TEST(MultibodyPlant, TheTwoLinkArmIsOneModelOfIt) {
  // TwoLinkArm is MultibodyPlant(twoLinkArmDescription, no gravity): the general queries and
  // the arm's planar ones agree bitwise.
  const dynamics::TwoLinkArm arm({0.7, 1.3, 2.0, 0.45});
  const MultibodyPlant& plant = arm;
  EXPECT_EQ(plant.name(), "arm");
  EXPECT_EQ(plant.numJoints(), 2);
  Eigen::VectorXd x(4);
  x << 0.4, -1.1, 0.8, 2.0;
  EXPECT_EQ(Eigen::MatrixXd(arm.massMatrixAt(x)), plant.massMatrixAt(x));
  const int tip = plant.description().findFrame("tip");
  EXPECT_EQ(Eigen::Vector2d(arm.endEffectorPositionAt(x)), plant.framePositionAt(x, tip).head<2>());
  EXPECT_EQ(plant.gravityForcesAt(x).norm(), 0.0);
  EXPECT_EQ(plant.potentialEnergyAt(x), 0.0);
  // In the plane: the tip never leaves z = 0 and its Jacobian has no z row.
  EXPECT_EQ(plant.framePositionAt(x, tip).z(), 0.0);
  EXPECT_EQ(plant.frameJacobianAt(x, tip).row(2).norm(), 0.0);
}

TEST(MultibodyPlant, ModelStorageIsReusedAndModelAtLeavesTheSimulationAlone) {
  MultibodyPlant plant(robottest::ur5LikeRobot(), withGravity(kGravity));
  std::mt19937 rng(2);
  const Eigen::VectorXd x0 = randomState(rng, 6), xq = randomState(rng, 6);
  plant.reset(x0, 0.0);
  LinearModel here, at;
  plant.model(&here);
  const double* b = here.B.data();
  plant.modelAt(xq, &at);
  EXPECT_EQ(plant.state(), x0);
  LinearModel again;
  plant.modelAt(x0, &again);
  EXPECT_EQ(again.B, here.B);
  EXPECT_EQ(again.g, here.g);
  plant.step(Eigen::VectorXd::Zero(6));
  plant.model(&here);
  EXPECT_EQ(here.B.data(), b);
  // The n > 4 path (Cholesky) against the independent M.
  const Eigen::VectorXd x = plant.state();
  const Eigen::MatrixXd Minv = robottest::kinematics(plant.description(), x.head(6)).M.inverse();
  EXPECT_LE(relErr(here.B.bottomRows(6), Minv), 1e-10);
}

// ---- Validation ----

TEST(MultibodyPlant, RefusesAMovableJointThatMovesNoMassNamingIt) {
  RobotDescription d = robottest::spatialRobot();
  d.bodies[3].mass = 0;  // the hand: a moving leaf without mass
  d.bodies[3].inertiaAboutCom.setZero();
  const std::string msg = thrownMessage([&] { MultibodyPlant p(d); });
  EXPECT_NE(msg.find("joint 'wrist'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
  // A massless middle body is fine while it carries mass (the carriage above); the joint
  // whose whole subtree is massless is the one named.
  d.bodies[2].mass = 0;
  d.bodies[2].inertiaAboutCom.setZero();
  const std::string msg2 = thrownMessage([&] { MultibodyPlant p(d); });
  EXPECT_NE(msg2.find("joint 'slide'"), std::string::npos) << msg2;
}

TEST(MultibodyPlant, RefusesAJointWithoutInertiaAboutItsAxisNamingIt) {
  // A point mass on the wrist's own axis: mass in the subtree, but none of it rotates.
  RobotDescription d = robottest::spatialRobot();
  d.bodies[3].inertiaAboutCom.setZero();
  d.bodies[3].com = d.joints[3].axis * 0.1;
  const std::string msg = thrownMessage([&] { MultibodyPlant p(d); });
  EXPECT_NE(msg.find("joint 'wrist'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("singular"), std::string::npos) << msg;
}

TEST(MultibodyPlant, RefusesBadActuatedJointsNamingThem) {
  const RobotDescription d = robottest::spatialRobot();
  MultibodyPlantOptions o;
  o.actuatedJoints = {0, 4};
  const std::string out = thrownMessage([&] { MultibodyPlant p(d, o); });
  EXPECT_NE(out.find("index 4"), std::string::npos) << out;
  EXPECT_NE(out.find("[0, 4)"), std::string::npos) << out;
  o.actuatedJoints = {2, 0, 2};
  const std::string twice = thrownMessage([&] { MultibodyPlant p(d, o); });
  EXPECT_NE(twice.find("joint 'elbow'"), std::string::npos) << twice;
  EXPECT_NE(twice.find("twice"), std::string::npos) << twice;
}

TEST(MultibodyPlant, RefusesBadDescriptionsNamingTheJointOrLink) {
  const RobotDescription good = robottest::spatialRobot();
  const auto message = [](RobotDescription d) {
    return thrownMessage([&] { MultibodyPlant p(d); });
  };
  RobotDescription d = good;
  d.joints.clear();
  d.bodies.clear();
  EXPECT_NE(message(d).find("no movable joint"), std::string::npos);
  d = good;
  d.joints[2].axis.setZero();
  EXPECT_NE(message(d).find("joint 'elbow': the axis is zero"), std::string::npos) << message(d);
  d = good;
  d.joints[1].X_PJ.translation().x() = std::nan("");
  EXPECT_NE(message(d).find("joint 'slide'"), std::string::npos) << message(d);
  d = good;
  d.bodies[0].mass = -1;
  EXPECT_NE(message(d).find("link 'turret'"), std::string::npos) << message(d);
  d = good;
  d.bodies[2].inertiaAboutCom(0, 0) = 1.0;  // breaks the triangle inequality (Simbody's check)
  EXPECT_NE(message(d).find("link 'forearm'"), std::string::npos) << message(d);
  d = good;
  d.joints[3].damping = -0.1;
  EXPECT_NE(message(d).find("joint 'wrist': damping"), std::string::npos) << message(d);
  d = good;
  d.joints[0].parentBody = 2;  // yaw hangs from the forearm, which hangs from yaw: a loop
  EXPECT_NE(message(d).find("loop"), std::string::npos) << message(d);
  // Every message says which robot.
  EXPECT_NE(message(d).find("spatial-test"), std::string::npos);

  MultibodyPlant plant(good);
  EXPECT_NE(thrownMessage([&] { plant.step(Eigen::VectorXd::Zero(3)); }).find("size 4"),
            std::string::npos);
  EXPECT_NE(thrownMessage([&] { plant.massMatrixAt(Eigen::VectorXd::Zero(7)); }).find("size 8"),
            std::string::npos);
}

}  // namespace
