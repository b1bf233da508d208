#include "dynamics/TwoLinkArm.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/detail/SampleAndHold.h"

namespace dynamics {

using namespace SimTK;

namespace {

// A uniform slender rod of mass m and length l lying along the body's +x axis from the origin.
// Simbody wants the inertia about the body origin, so the central inertia (m l²/12 about y and z,
// zero about the rod axis) is shifted from the mass centre at (l/2, 0, 0).
MassProperties slenderRod(double m, double l) {
  const Vec3 com(l / 2, 0, 0);
  const Real iCentral = m * l * l / 12;
  return MassProperties(m, com, Inertia(0, iCentral, iCentral).shiftFromMassCenter(com, m));
}

}  // namespace

struct TwoLinkArm::Impl {
  Impl(const TwoLinkArmParameters& prm, const IntegratorSettings& s)
      : p(prm),
        matter(system),
        forces(system),
        link1(matter.Ground(), Transform(), Body::Rigid(slenderRod(p.m1, p.l1)), Transform()),
        link2(link1, Transform(Vec3(p.l1, 0, 0)), Body::Rigid(slenderRod(p.m2, p.l2)), Transform()),
        tau1(forces, link1, MobilizerUIndex(0), 0.0),
        tau2(forces, link2, MobilizerUIndex(0), 0.0),
        disturbanceForce(new detail::DisturbanceMobilityForces(
            matter, {link1.getMobilizedBodyIndex(), link2.getMobilizedBodyIndex()},
            forces.getMySubsystemIndex())),
        disturbance(forces, disturbanceForce),  // the force subsystem owns the implementation
        tip_B(p.l2, 0, 0),
        integ(system, s, /*useInfinityNorm=*/false) {
    // No gravity element is added: the arm moves in the horizontal plane.
    state = system.realizeTopology();
    scratch = state;
    // Full-size zero inputs: with empty ones Simbody builds zero vectors on every call.
    noMobilityForces.resize(2);
    noMobilityForces = 0;
    zeroUdot.resize(2);
    zeroUdot = 0;
    noBodyForces.resize(matter.getNumBodies());
    noBodyForces = SpatialVec(Vec3(0), Vec3(0));
    M.resize(2, 2);
    c.resize(2);
    for (int j = 0; j < 2; ++j) {
      unitSpeed[j].resize(2);
      unitSpeed[j] = 0;
      unitSpeed[j][j] = 1;
    }
    A.resize(4, 4);
    A.insert(0, 2) = 1.0;
    A.insert(1, 3) = 1.0;
    A.makeCompressed();
    x.setZero(4);
  }

  // Puts x = [θ1, θ2, θ̇1, θ̇2] into s (Q and U of the two pins, in mobilizer order).
  static void writeState(const ::Eigen::VectorXd& xs, State& s) {
    Vector& q = s.updQ();
    q[0] = xs[0];
    q[1] = xs[1];
    Vector& u = s.updU();
    u[0] = xs[2];
    u[1] = xs[3];
  }

  void restart(const ::Eigen::VectorXd& x0, double t0) {
    state.setTime(t0);
    writeState(x0, state);
    tau1.setMobilityForce(state, 0.0);
    tau2.setMobilityForce(state, 0.0);
    system.realize(state, Stage::Acceleration);
    integ.initialize(state);
    readState();
  }

  void readState() {
    const State& s = integ.getState();
    const Vector& q = s.getQ();
    const Vector& u = s.getU();
    x[0] = q[0];
    x[1] = q[1];
    x[2] = u[0];
    x[3] = u[1];
  }

  const State& current() const { return integ.getState(); }

  const State& scratchAt(const ::Eigen::VectorXd& xs) const {
    TwoLinkArm::requireFiniteVector(xs, 4, "TwoLinkArm query state x");
    writeState(xs, scratch);
    system.realize(scratch, Stage::Velocity);
    return scratch;
  }

  ::Eigen::Matrix2d massMatrixOf(const State& s) const {
    system.realize(s, Stage::Position);
    matter.calcM(s, M);
    ::Eigen::Matrix2d H;
    H << M(0, 0), M(0, 1), M(1, 0), M(1, 1);
    return H;
  }

  // c = C(q, q̇) q̇: Simbody's inverse dynamics residual with zero applied force and zero
  // acceleration is exactly the velocity-dependent (Coriolis/centrifugal) generalized force.
  ::Eigen::Vector2d coriolisOf(const State& s) const {
    system.realize(s, Stage::Velocity);
    matter.calcResidualForceIgnoringConstraints(s, noMobilityForces, noBodyForces, zeroUdot, c);
    return ::Eigen::Vector2d(c[0], c[1]);
  }

  ::Eigen::Vector2d tipPositionOf(const State& s) const {
    system.realize(s, Stage::Position);
    const Vec3 p_GE = link2.findStationLocationInGround(s, tip_B);
    return ::Eigen::Vector2d(p_GE[0], p_GE[1]);
  }

  // Simbody's station Jacobian JS of the tip (d v_GE / d u; for Pin joints q̇ = u, so it is also
  // d p_GE / d q), column j as JS e_j through multiplyByStationJacobian: the same operator as
  // calcStationJacobian at half its cost (measured: 7.4 k instructions and 8 allocations inside
  // Simbody for both columns, against 15.3 k and 19 for calcStationJacobian into a Matrix and
  // 10.9 k and 11 into a RowVector_<Vec3>). The planar part is the x and y rows.
  ::Eigen::Matrix2d tipJacobianOf(const State& s) const {
    system.realize(s, Stage::Position);
    ::Eigen::Matrix2d J;
    for (int j = 0; j < 2; ++j) {
      const Vec3 col = matter.multiplyByStationJacobian(s, link2.getMobilizedBodyIndex(), tip_B,
                                                        unitSpeed[j]);
      J(0, j) = col[0];
      J(1, j) = col[1];
    }
    return J;
  }

  ::Eigen::Vector2d tipVelocityOf(const State& s) const {
    system.realize(s, Stage::Velocity);
    const Vec3 v_GE = link2.findStationVelocityInGround(s, tip_B);
    return ::Eigen::Vector2d(v_GE[0], v_GE[1]);
  }

  double kineticEnergyOf(const State& s) const {
    system.realize(s, Stage::Velocity);
    return matter.calcKineticEnergy(s);
  }

  // A = [0 I; 0 0], B = [0; H⁻¹], g = [0; −H⁻¹ c] at Simbody state s.
  void modelOf(const State& s, LinearModel* out) const {
    const ::Eigen::Matrix2d Hinv = massMatrixOf(s).inverse();  // closed-form 2 × 2
    const ::Eigen::Vector2d cs = coriolisOf(s);
    detail::assignSparse(A, &out->A);
    detail::zeroed(&out->B, 4, 2);
    out->B.bottomRows<2>() = Hinv;
    detail::zeroed(&out->g, 4);
    out->g.tail<2>() = -Hinv * cs;
  }

  TwoLinkArmParameters p;
  MultibodySystem system;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  MobilizedBody::Pin link1;  // θ1 about ground z
  MobilizedBody::Pin link2;  // θ2 about link 1's z at its tip, relative to link 1
  Force::MobilityDiscreteForce tau1, tau2;
  detail::DisturbanceMobilityForces* disturbanceForce;  // owned by `disturbance`
  Force::Custom disturbance;  // InputDisturbance on both joints, added to tau1, tau2
  Vec3 tip_B;  // end effector in link 2's frame, m
  detail::SampleAndHoldIntegrator integ;
  State state;            // template state for reset()
  mutable State scratch;  // for the *At() queries, never integrated
  mutable Matrix M;       // calcM output, 2 × 2, kept to avoid reallocation
  mutable Vector c;       // residual force output, 2
  Vector unitSpeed[2];    // e_1, e_2 in speed space, for the Jacobian's columns
  // Zero applied forces and zero udot for calcResidualForceIgnoringConstraints, sized once:
  // constructing a SimTK::Vector allocates, and so does Simbody for empty ("all zero") inputs.
  // (Simbody's calcM and residual still allocate 10 times each per call internally; computing
  // H from kinetic energies and g from zero-torque forward dynamics on a scratch state allocates
  // only 2 times but costs ~10 µs instead of ~2 µs in realize() overhead: measured, rejected.)
  Vector noMobilityForces, zeroUdot;
  Vector_<SpatialVec> noBodyForces;
  ::Eigen::SparseMatrix<double> A;
  ::Eigen::VectorXd x;
};

namespace {

// Every parameter, then the inertia products that build H (H11 = m1 l1²/3 + m2 (l1² + l2²/3 +
// l1 l2 cos θ2), H22 = m2 l2²/3, the coupling m2 l1 l2 is their geometric mean), each within
// [kMinPlantParameter, kMaxPlantParameter], before Simbody sees them.
void requireArmParameters(const TwoLinkArmParameters& p) {
  TwoLinkArm::requirePlantParameter(p.l1, "TwoLinkArm link length l1", "m");
  TwoLinkArm::requirePlantParameter(p.l2, "TwoLinkArm link length l2", "m");
  TwoLinkArm::requirePlantParameter(p.m1, "TwoLinkArm link mass m1", "kg");
  TwoLinkArm::requirePlantParameter(p.m2, "TwoLinkArm link mass m2", "kg");
  const auto product = [](const char* name, double m, const char* mName, double l,
                          const char* lName) {
    std::ostringstream what;
    what << "TwoLinkArm inertia scale " << name << " (" << mName << " = " << m << " kg, " << lName
         << " = " << l << " m)";
    TwoLinkArm::requirePlantParameter(m * l * l, what.str(), "kg·m²");
  };
  product("m1·l1²", p.m1, "m1", p.l1, "l1");
  product("m2·l2²", p.m2, "m2", p.l2, "l2");
  product("m2·l1²", p.m2, "m2", p.l1, "l1");
}

}  // namespace

TwoLinkArm::TwoLinkArm(TwoLinkArmParameters p, IntegratorSettings settings) : Plant(settings) {
  requireArmParameters(p);
  impl_ = std::make_unique<Impl>(p, settings_);
  impl_->restart(::Eigen::VectorXd::Zero(4), 0.0);
}

TwoLinkArm::~TwoLinkArm() = default;
TwoLinkArm::TwoLinkArm(TwoLinkArm&&) noexcept = default;
TwoLinkArm& TwoLinkArm::operator=(TwoLinkArm&&) noexcept = default;

void TwoLinkArm::reset(const ::Eigen::VectorXd& x0, double t0) {
  requireFiniteVector(x0, 4, "TwoLinkArm initial state x0");
  if (!std::isfinite(t0)) throw std::invalid_argument("TwoLinkArm initial time t0 must be finite");
  impl_->restart(x0, t0);
  t0_ = t0;
  k_ = 0;
}

void TwoLinkArm::step(const ::Eigen::VectorXd& u) {
  requireFiniteVector(u, 2, "TwoLinkArm input u (joint torques)");
  Impl& a = *impl_;
  const double tNext = t0_ + static_cast<double>(k_ + 1) * settings_.sampleTime;
  detail::requireProgress(a.integ, tNext);
  State& s = a.integ.updInputState();
  a.tau1.setMobilityForce(s, u[0]);
  a.tau2.setMobilityForce(s, u[1]);
  a.integ.advanceSample(*this, k_, tNext, disturbance_, a.disturbanceForce->terms());
  ++k_;
  a.readState();
}

const ::Eigen::VectorXd& TwoLinkArm::state() const { return impl_->x; }

void TwoLinkArm::model(LinearModel* out) const { impl_->modelOf(impl_->current(), out); }

void TwoLinkArm::modelAt(const ::Eigen::VectorXd& x, LinearModel* out) const {
  impl_->modelOf(impl_->scratchAt(x), out);
}

IntegratorStats TwoLinkArm::integratorStats() const { return impl_->integ.stats(); }

::Eigen::Matrix2d TwoLinkArm::massMatrix() const { return impl_->massMatrixOf(impl_->current()); }
::Eigen::Vector2d TwoLinkArm::coriolis() const { return impl_->coriolisOf(impl_->current()); }
::Eigen::Vector2d TwoLinkArm::endEffectorPosition() const {
  return impl_->tipPositionOf(impl_->current());
}
::Eigen::Matrix2d TwoLinkArm::endEffectorJacobian() const {
  return impl_->tipJacobianOf(impl_->current());
}
::Eigen::Vector2d TwoLinkArm::endEffectorVelocity() const {
  return impl_->tipVelocityOf(impl_->current());
}
double TwoLinkArm::kineticEnergy() const { return impl_->kineticEnergyOf(impl_->current()); }

::Eigen::Matrix2d TwoLinkArm::massMatrixAt(const ::Eigen::VectorXd& x) const {
  return impl_->massMatrixOf(impl_->scratchAt(x));
}
::Eigen::Vector2d TwoLinkArm::coriolisAt(const ::Eigen::VectorXd& x) const {
  return impl_->coriolisOf(impl_->scratchAt(x));
}
::Eigen::Vector2d TwoLinkArm::endEffectorPositionAt(const ::Eigen::VectorXd& x) const {
  return impl_->tipPositionOf(impl_->scratchAt(x));
}
::Eigen::Matrix2d TwoLinkArm::endEffectorJacobianAt(const ::Eigen::VectorXd& x) const {
  return impl_->tipJacobianOf(impl_->scratchAt(x));
}
::Eigen::Vector2d TwoLinkArm::endEffectorVelocityAt(const ::Eigen::VectorXd& x) const {
  return impl_->tipVelocityOf(impl_->scratchAt(x));
}
double TwoLinkArm::kineticEnergyAt(const ::Eigen::VectorXd& x) const {
  return impl_->kineticEnergyOf(impl_->scratchAt(x));
}

const TwoLinkArmParameters& TwoLinkArm::parameters() const { return impl_->p; }

}  // namespace dynamics
