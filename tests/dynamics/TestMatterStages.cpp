// detail::MatterStages::kKinematicsOnly (dynamics/detail/OperatorDynamics.h, issue 20) on Simbody
// systems built here: the matter subsystem's stages realized as its kinematics only must leave
// (a) every matter query and operator bitwise what Simbody's own stage realizations give, and
// (b) a State on which a later System::realize(Stage::Acceleration) computes bitwise the
// accelerations of a freshly realized copy; kinematicsOnlySuffices() refuses trees where the
// skipped stage bodies would compute something (a constraint, a Motion, a lock, quaternions).
// This file includes Simbody's headers, so it is compiled with NDEBUG undefined like
// lpctl_dynamics (shared/simbody-notes.md; tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <random>

#include "dynamics/detail/OperatorDynamics.h"

namespace {

using namespace SimTK;
using dynamics::detail::kinematicsOnlySuffices;
using dynamics::detail::MatterStages;
using dynamics::detail::realizeMatter;

// A spatial three-link chain (Pin, Slider, Pin about tilted axes) with a held joint force and a
// damper, so that the Dynamics and Acceleration stages have forces to sum.
struct Chain {
  Chain() : matter(system), forces(system) {
    const Body::Rigid body(MassProperties(1.3, Vec3(0.2, 0.05, -0.1), Inertia(0.3, 0.2, 0.25)));
    MobilizedBody::Pin a(matter.updGround(), Transform(Rotation(0.3, XAxis), Vec3(0, 0, 0.1)),
                         body, Transform(Vec3(-0.1, 0, 0)));
    MobilizedBody::Slider b(a, Transform(Rotation(-0.4, YAxis), Vec3(0.5, 0, 0)), body,
                            Transform());
    MobilizedBody::Pin c(b, Transform(Rotation(0.7, ZAxis), Vec3(0.3, 0.1, 0)), body,
                         Transform(Vec3(-0.2, 0.05, 0)));
    tip = c;
    input = Force::MobilityDiscreteForce(forces, a, MobilizerUIndex(0), 0.0);
    Force::MobilityLinearDamper(forces, c, MobilizerUIndex(0), 0.4);
    state = system.realizeTopology();
    system.realizeModel(state);
  }
  MultibodySystem system;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  MobilizedBody tip;
  Force::MobilityDiscreteForce input;
  State state;
};

void randomize(State& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> v(-1.5, 1.5);
  s.setTime(v(rng) + 2.0);
  for (int i = 0; i < s.getNQ(); ++i) s.updQ()[i] = v(rng);
  for (int i = 0; i < s.getNU(); ++i) s.updU()[i] = 2 * v(rng);
}

TEST(MatterStages, KinematicsOnlySufficesForAnUnconstrainedPinSliderTree) {
  Chain c;
  State s = c.state;
  c.system.realize(s, Stage::Instance);
  EXPECT_TRUE(kinematicsOnlySuffices(c.matter, s));
}

TEST(MatterStages, QueriesAndOperatorsAreBitwiseThoseOfTheRealizedStages) {
  Chain c;
  std::mt19937 rng(7);
  const int n = c.matter.getNumMobilities(), nb = c.matter.getNumBodies();
  Vector f(n), udotA(n), udotB(n), resA(n), resB(n), zero(n, 0.0);
  Vector_<SpatialVec> bodies(nb, SpatialVec(Vec3(0.1, -0.2, 0.3), Vec3(1, 2, -3))), agbA, agbB;
  Matrix mA, mB;
  for (int trial = 0; trial < 50; ++trial) {
    State a = c.state, b = c.state;
    randomize(a, rng);
    b = a;
    for (int i = 0; i < n; ++i) f[i] = 0.5 * i - 1.0 + 0.01 * trial;
    realizeMatter(c.system, c.matter, a, Stage::Dynamics, false, MatterStages::kKinematicsOnly);
    realizeMatter(c.system, c.matter, b, Stage::Dynamics, false, MatterStages::kRealize);
    ASSERT_EQ(a.getSubsystemStage(c.matter.getMySubsystemIndex()), Stage::Dynamics);
    c.matter.calcAccelerationIgnoringConstraints(a, f, bodies, udotA, agbA);
    c.matter.calcAccelerationIgnoringConstraints(b, f, bodies, udotB, agbB);
    for (int i = 0; i < n; ++i) ASSERT_EQ(udotA[i], udotB[i]) << trial;
    for (int i = 0; i < nb; ++i) ASSERT_EQ(agbA[i], agbB[i]) << trial;
    c.matter.calcM(a, mA);
    c.matter.calcM(b, mB);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) ASSERT_EQ(mA(i, j), mB(i, j)) << trial;
    c.matter.calcResidualForceIgnoringConstraints(a, zero, Vector_<SpatialVec>(), zero, resA);
    c.matter.calcResidualForceIgnoringConstraints(b, zero, Vector_<SpatialVec>(), zero, resB);
    for (int i = 0; i < n; ++i) ASSERT_EQ(resA[i], resB[i]) << trial;
    ASSERT_EQ(c.tip.findStationLocationInGround(a, Vec3(0.3, 0, 0)),
              c.tip.findStationLocationInGround(b, Vec3(0.3, 0, 0)));
    ASSERT_EQ(c.tip.findStationVelocityInGround(a, Vec3(0.3, 0, 0)),
              c.tip.findStationVelocityInGround(b, Vec3(0.3, 0, 0)));
    ASSERT_EQ(c.matter.calcKineticEnergy(a), c.matter.calcKineticEnergy(b));
  }
}

TEST(MatterStages, ALaterSystemRealizeComputesBitwiseTheFreshAccelerations) {
  Chain c;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    State a = c.state;
    randomize(a, rng);
    c.input.setMobilityForce(a, 0.3 * trial - 4.0);
    State fresh = a;
    // Up to each stage, then the whole System from there.
    const Stage upTo = trial % 3 == 0 ? Stage::Position
                       : trial % 3 == 1 ? Stage::Velocity
                                        : Stage::Dynamics;
    realizeMatter(c.system, c.matter, a, upTo, false, MatterStages::kKinematicsOnly);
    c.system.realize(a, Stage::Acceleration);
    c.system.realize(fresh, Stage::Acceleration);
    for (int i = 0; i < a.getNY(); ++i) ASSERT_EQ(a.getYDot()[i], fresh.getYDot()[i]) << trial;
    // And again after only the speeds change (the Position stage and kinematics stay).
    a.updU()[0] += 0.25;
    fresh.updU()[0] += 0.25;
    realizeMatter(c.system, c.matter, a, Stage::Dynamics, false, MatterStages::kKinematicsOnly);
    c.system.realize(a, Stage::Acceleration);
    c.system.realize(fresh, Stage::Acceleration);
    for (int i = 0; i < a.getNY(); ++i) ASSERT_EQ(a.getYDot()[i], fresh.getYDot()[i]) << trial;
  }
}

TEST(MatterStages, KinematicsOnlyDoesNotSufficeWhereTheStagesComputeMore) {
  {  // a constraint
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    const Body::Rigid body(MassProperties(1, Vec3(0.1, 0, 0), Inertia(0.1)));
    MobilizedBody::Pin a(matter.updGround(), Transform(), body, Transform());
    MobilizedBody::Pin b(a, Transform(Vec3(1, 0, 0)), body, Transform());
    Constraint::ConstantAngle(a, UnitVec3(XAxis), b, UnitVec3(YAxis));
    State s = system.realizeTopology();
    system.realize(s, Stage::Instance);
    EXPECT_FALSE(kinematicsOnlySuffices(matter, s));
  }
  {  // a Motion (prescribed)
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    const Body::Rigid body(MassProperties(1, Vec3(0.1, 0, 0), Inertia(0.1)));
    MobilizedBody::Pin a(matter.updGround(), Transform(), body, Transform());
    Motion::Steady(a, 1.0);
    State s = system.realizeTopology();
    system.realize(s, Stage::Instance);
    EXPECT_FALSE(kinematicsOnlySuffices(matter, s));
  }
  {  // a locked mobilizer
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    const Body::Rigid body(MassProperties(1, Vec3(0.1, 0, 0), Inertia(0.1)));
    MobilizedBody::Pin a(matter.updGround(), Transform(), body, Transform());
    State s = system.realizeTopology();
    system.realizeModel(s);
    a.lock(s);
    system.realize(s, Stage::Instance);
    EXPECT_FALSE(kinematicsOnlySuffices(matter, s));
  }
  {  // quaternions (a Ball's normalization equation)
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    const Body::Rigid body(MassProperties(1, Vec3(0.1, 0, 0), Inertia(0.1)));
    MobilizedBody::Ball a(matter.updGround(), Transform(), body, Transform());
    State s = system.realizeTopology();
    system.realize(s, Stage::Instance);
    EXPECT_FALSE(kinematicsOnlySuffices(matter, s));
  }
}

// detail::GravityBodyForces against Force::Gravity::getBodyForces (its cache, after the System's
// Position stage) on a tilted four-body chain: gravity off the axes, a massless body, a body
// excluded from gravity, a zero-gravity variant and a body added after the Gravity element.
// Bitwise, on random states, and whether the System or only the matter's kinematics is realized.
TEST(MatterStages, OwnGravityBodyForcesAreBitwiseForceGravitys) {
  for (const bool zeroGravity : {false, true}) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    const Body::Rigid body(MassProperties(1.3, Vec3(0.2, 0.05, -0.1), Inertia(0.3, 0.2, 0.25)));
    const Body::Rigid heavy(MassProperties(7.1, Vec3(-0.03, 0.4, 0.11), Inertia(2.5, 1.2, 2.2)));
    MobilizedBody::Pin a(matter.updGround(), Transform(Rotation(0.3, XAxis), Vec3(0, 0, 0.1)),
                         body, Transform(Vec3(-0.1, 0, 0)));
    MobilizedBody::Slider b(a, Transform(Rotation(-0.4, YAxis), Vec3(0.5, 0, 0)), heavy,
                            Transform());
    MobilizedBody::Pin c(b, Transform(Rotation(0.7, ZAxis), Vec3(0.3, 0.1, 0)), Body::Massless(),
                         Transform(Vec3(-0.2, 0.05, 0)));
    Force::Gravity gravity(forces, matter,
                           zeroGravity ? Vec3(0) : Vec3(1.5, -2.0, -9.0) / 3.0);
    MobilizedBody::Pin d(c, Transform(Rotation(-1.1, XAxis), Vec3(0.1, 0.2, 0.3)), heavy,
                         Transform(Vec3(0.05, 0, 0)));  // after the Gravity element
    MobilizedBody::Pin e(d, Transform(Vec3(0.4, 0, 0)), body, Transform());
    gravity.setDefaultBodyIsExcluded(e, true);
    State s = system.realizeTopology();
    system.realize(s, Stage::Instance);
    dynamics::detail::GravityBodyForces own(matter, gravity, s);
    std::mt19937 rng(13);
    for (int trial = 0; trial < 50; ++trial) {
      State x = s;
      randomize(x, rng);
      State y = x;
      const bool systemToPosition = trial % 2 == 0;
      realizeMatter(system, matter, x, Stage::Velocity, systemToPosition,
                    MatterStages::kKinematicsOnly);
      system.realize(y, Stage::Position);
      const Vector_<SpatialVec>& mine = own.calc(x);
      const Vector_<SpatialVec>& simbody = gravity.getBodyForces(y);
      ASSERT_EQ(mine.size(), simbody.size());
      for (int i = 0; i < mine.size(); ++i) {
        for (int k = 0; k < 2; ++k) {
          for (int j = 0; j < 3; ++j) {  // the same bits, signed zeros included
            ASSERT_EQ(std::signbit(mine[i][k][j]), std::signbit(simbody[i][k][j])) << trial;
          }
        }
        ASSERT_EQ(mine[i], simbody[i]) << "body " << i << " trial " << trial;
      }
      if (!zeroGravity) {
        ASSERT_NE(mine[d.getMobilizedBodyIndex()][1], Vec3(0));
      }
      ASSERT_EQ(mine[e.getMobilizedBodyIndex()], SpatialVec(Vec3(0), Vec3(0)));
    }
  }
}

}  // namespace
