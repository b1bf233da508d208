#include "dynamics/PointMass.h"

#include <cmath>
#include <stdexcept>

#include "dynamics/detail/OperatorDynamics.h"
#include "dynamics/detail/SampleAndHold.h"

namespace dynamics {

using namespace SimTK;

struct PointMass::Impl : detail::DerivativeSource {
  explicit Impl(double massKg, const IntegratorSettings& s)
      : mass(massKg),
        matter(system),
        forces(system),
        // Translation only: the rotational inertia never enters the motion; any valid one will do.
        body(MassProperties(massKg, Vec3(0), Inertia(massKg))),
        slider(matter.Ground(), Transform(), body, Transform()),
        force(forces, slider, MobilizerUIndex(0), 0.0),
        disturbanceForce(new detail::DisturbanceMobilityForces(
            matter, {slider.getMobilizedBodyIndex()}, forces.getMySubsystemIndex())),
        disturbance(forces, disturbanceForce),  // the force subsystem owns the implementation
        integ(system, s, /*useInfinityNorm=*/false) {
    state = system.realizeTopology();
    A.resize(2, 2);
    A.insert(0, 1) = 1.0;
    A.makeCompressed();
    x.setZero(2);
    appliedMobility.resize(1);
    appliedBodies.resize(matter.getNumBodies());
    appliedBodies = SpatialVec(Vec3(0), Vec3(0));
    udot.resize(1);
    A_GB.resize(matter.getNumBodies());
    if (s.forwardDynamics != ForwardDynamics::kRealize) integ.setDerivativeSource(this);
    State probe = state;
    system.realize(probe, Stage::Instance);
    if (s.forwardDynamics == ForwardDynamics::kOperator && detail::kinematicsOnlySuffices(matter, probe))
      stages = detail::MatterStages::kKinematicsOnly;
  }

  // ForwardDynamics::kOperator (MultibodyPlant's path, detail/OperatorDynamics.h): the matter
  // subsystem alone through Stage::Dynamics, then Simbody's operator on 0 + u + d.
  const Real* calcYDot(State& s) override {
    detail::realizeMatterThroughDynamics(system, matter, s, /*systemToPosition=*/false, stages);
    appliedMobility = 0;
    slider.applyOneMobilityForce(s, MobilizerUIndex(0), heldInput, appliedMobility);
    disturbanceForce->calcForce(s, appliedBodies, noParticles, appliedMobility);
    matter.calcAccelerationIgnoringConstraints(s, appliedMobility, appliedBodies, udot, A_GB);
    ydot[0] = s.getU()[0];
    ydot[1] = udot[0];
    return ydot;
  }
  void realizeVelocity(State& s) override {
    detail::realizeMatter(system, matter, s, Stage::Velocity, /*systemToPosition=*/false, stages);
  }
  // Only a sinusoidal disturbance (non-zero amplitudes in its terms) reads the time.
  bool dependsOnTime(const State& s) const override {
    return detail::anyAmplitude(disturbanceForce->terms(), s);
  }

  void restart(double px, double vx, double t0) {
    state.setTime(t0);
    slider.setQ(state, px);
    slider.setU(state, vx);
    force.setMobilityForce(state, 0.0);
    heldInput = 0.0;
    system.realize(state, Stage::Acceleration);
    integ.initialize(state);
    readState();
  }

  void readState() {
    const State& s = integ.getState();
    x[0] = slider.getQ(s);
    x[1] = slider.getU(s);
  }

  double mass;
  MultibodySystem system;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  Body::Rigid body;
  MobilizedBody::Slider slider;
  Force::MobilityDiscreteForce force;
  detail::DisturbanceMobilityForces* disturbanceForce;  // owned by `disturbance`
  Force::Custom disturbance;  // InputDisturbance on the slider, added to `force`
  detail::SampleAndHoldIntegrator integ;
  State state;  // template state for reset()
  // kOperator: the held force (also in `force`, for System::realize) and work storage.
  double heldInput = 0.0;
  // The matter's stages on the operator path (kinematics only with kOperator).
  detail::MatterStages stages = detail::MatterStages::kRealize;
  Vector appliedMobility, udot;
  Vector_<SpatialVec> appliedBodies, A_GB;
  Vector_<Vec3> noParticles;
  double ydot[2] = {0.0, 0.0};
  ::Eigen::SparseMatrix<double> A;
  ::Eigen::VectorXd x;
};

PointMass::PointMass(double massKg, IntegratorSettings settings) : Plant(settings) {
  requirePlantParameter(massKg, "PointMass mass", "kg");
  impl_ = std::make_unique<Impl>(massKg, settings_);
  impl_->restart(0.0, 0.0, 0.0);
}

PointMass::~PointMass() = default;
PointMass::PointMass(PointMass&&) noexcept = default;
PointMass& PointMass::operator=(PointMass&&) noexcept = default;

void PointMass::reset(const ::Eigen::VectorXd& x0, double t0) {
  requireFiniteVector(x0, 2, "PointMass initial state x0");
  if (!std::isfinite(t0)) throw std::invalid_argument("PointMass initial time t0 must be finite");
  impl_->restart(x0[0], x0[1], t0);
  t0_ = t0;
  k_ = 0;
}

void PointMass::step(const ::Eigen::VectorXd& u) {
  requireFiniteVector(u, 1, "PointMass input u");
  Impl& m = *impl_;
  const double tNext = t0_ + static_cast<double>(k_ + 1) * settings_.sampleTime;
  detail::requireProgress(m.integ, tNext);
  m.force.setMobilityForce(m.integ.updInputState(), u[0]);
  m.heldInput = u[0];
  m.integ.advanceSample(*this, k_, tNext, disturbance_, m.disturbanceForce->terms());
  ++k_;
  m.readState();
}

const ::Eigen::VectorXd& PointMass::state() const { return impl_->x; }

void PointMass::model(LinearModel* out) const {
  detail::assignSparse(impl_->A, &out->A);
  detail::zeroed(&out->B, 2, 1);
  out->B(1, 0) = 1.0 / impl_->mass;
  detail::zeroed(&out->g, 2);
}

IntegratorStats PointMass::integratorStats() const { return impl_->integ.stats(); }

double PointMass::mass() const { return impl_->mass; }

}  // namespace dynamics
