#include "dynamics/MultibodyPlant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/detail/OperatorDynamics.h"
#include "dynamics/detail/SampleAndHold.h"

namespace dynamics {

using namespace SimTK;

namespace {

// ---- Validation (before Simbody sees anything: Debian's Simbody aborts on some misuse) ----

[[noreturn]] void refuse(const RobotDescription& d, const std::string& what) {
  std::ostringstream msg;
  msg << "robot '" << d.name << "'";
  if (!d.source.empty()) msg << " (" << d.source << ")";
  msg << ": " << what;
  throw std::invalid_argument(msg.str());
}

std::string jointText(const RobotDescription& d, int j) {
  return "joint '" + d.joints[static_cast<size_t>(j)].name + "'";
}

std::string bodyText(const RobotDescription& d, int b) {
  return "link '" + d.joints[static_cast<size_t>(b)].childLink + "' (the body of " +
         jointText(d, b) + ")";
}

bool allFinite(const ::Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

// A proper rotation to rounding: RᵀR = I and det R = +1 within 1e-9.
bool isRotation(const ::Eigen::Matrix3d& R) {
  return (R.transpose() * R - ::Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-9 &&
         std::abs(R.determinant() - 1.0) <= 1e-9;
}

// Joints in an order where every parent body comes before its children (Simbody builds a tree
// parent-first), otherwise in description order. Refuses a parent out of range and a loop.
std::vector<int> buildOrder(const RobotDescription& d) {
  const int n = d.numJoints();
  for (int j = 0; j < n; ++j) {
    const int p = d.joints[static_cast<size_t>(j)].parentBody;
    if (p < -1 || p >= n) {
      std::ostringstream what;
      what << jointText(d, j) << ": parent body " << p << " is not -1 (ground) or in [0, " << n
           << ")";
      refuse(d, what.str());
    }
    if (p == j) refuse(d, jointText(d, j) + " moves its own parent body (a loop)");
  }
  std::vector<int> order;
  std::vector<bool> built(static_cast<size_t>(n), false);
  while (static_cast<int>(order.size()) < n) {
    bool progress = false;
    for (int j = 0; j < n; ++j) {
      const int p = d.joints[static_cast<size_t>(j)].parentBody;
      if (!built[static_cast<size_t>(j)] && (p < 0 || built[static_cast<size_t>(p)])) {
        built[static_cast<size_t>(j)] = true;
        order.push_back(j);
        progress = true;
      }
    }
    if (!progress) {
      for (int j = 0; j < n; ++j)
        if (!built[static_cast<size_t>(j)])
          refuse(d, jointText(d, j) + " is on a loop of bodies that never reaches the ground");
    }
  }
  return order;
}

void validate(const RobotDescription& d, const MultibodyPlantOptions& o) {
  const int n = d.numJoints();
  if (n == 0) refuse(d, "has no movable joint (a fixed robot has nothing to control)");
  if (d.bodies.size() != d.joints.size()) {
    std::ostringstream what;
    what << "has " << d.joints.size() << " movable joints but " << d.bodies.size()
         << " bodies (one body per joint expected)";
    refuse(d, what.str());
  }
  for (int j = 0; j < n; ++j) {
    const RobotJoint& J = d.joints[static_cast<size_t>(j)];
    if (J.type != RobotJointType::kRevolute && J.type != RobotJointType::kContinuous &&
        J.type != RobotJointType::kPrismatic) {
      refuse(d, jointText(d, j) + ": unknown joint type");
    }
    if (!allFinite(J.X_PJ)) refuse(d, jointText(d, j) + ": the joint origin is not finite");
    if (!isRotation(J.X_PJ.linear()))
      refuse(d, jointText(d, j) + ": the joint origin's rotation is not a rotation matrix");
    if (!J.axis.allFinite()) refuse(d, jointText(d, j) + ": the axis is not finite");
    if (!(J.axis.norm() > 1e-12)) refuse(d, jointText(d, j) + ": the axis is zero");
    if (!(std::isfinite(J.damping) && J.damping >= 0)) {
      std::ostringstream what;
      what << jointText(d, j) << ": damping must be finite and >= 0, got " << J.damping;
      refuse(d, what.str());
    }
    const RobotBody& B = d.bodies[static_cast<size_t>(j)];
    if (!(std::isfinite(B.mass) && B.mass >= 0)) {
      std::ostringstream what;
      what << bodyText(d, j) << ": mass must be finite and >= 0 kg, got " << B.mass;
      refuse(d, what.str());
    }
    if (!B.com.allFinite()) refuse(d, bodyText(d, j) + ": the centre of mass is not finite");
    if (!B.inertiaAboutCom.allFinite())
      refuse(d, bodyText(d, j) + ": the inertia is not finite");
    const double scale = std::max(1.0, B.inertiaAboutCom.cwiseAbs().maxCoeff());
    if ((B.inertiaAboutCom - B.inertiaAboutCom.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
      refuse(d, bodyText(d, j) + ": the inertia is not symmetric");
    if (B.mass == 0 && B.inertiaAboutCom.cwiseAbs().maxCoeff() != 0)
      refuse(d, bodyText(d, j) + ": mass 0 with a non-zero inertia (a massless body has none)");
  }
  for (size_t f = 0; f < d.frames.size(); ++f) {
    const RobotFrame& F = d.frames[f];
    if (F.body < -1 || F.body >= n) {
      std::ostringstream what;
      what << "frame '" << F.name << "': body " << F.body << " is not -1 (ground) or in [0, " << n
           << ")";
      refuse(d, what.str());
    }
    if (!allFinite(F.X_BF) || !isRotation(F.X_BF.linear()))
      refuse(d, "frame '" + F.name + "': its placement is not a finite rigid transform");
  }
  if (!o.gravity.allFinite()) refuse(d, "gravity must be finite");
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (size_t k = 0; k < o.actuatedJoints.size(); ++k) {
    const int j = o.actuatedJoints[k];
    if (j < 0 || j >= n) {
      std::ostringstream what;
      what << "actuated joint " << k << " has index " << j << ", not a joint index in [0, " << n
           << ")";
      refuse(d, what.str());
    }
    if (seen[static_cast<size_t>(j)])
      refuse(d, jointText(d, j) + " is listed twice as an actuated joint");
    seen[static_cast<size_t>(j)] = true;
  }
  // A movable joint that moves no mass has a zero row and column in M: refuse it by name.
  std::vector<double> subtreeMass(static_cast<size_t>(n), 0.0);
  const std::vector<int> order = buildOrder(d);
  for (auto it = order.rbegin(); it != order.rend(); ++it) {  // children before parents
    const size_t b = static_cast<size_t>(*it);
    subtreeMass[b] += d.bodies[b].mass;
    const int p = d.joints[b].parentBody;
    if (p >= 0) subtreeMass[static_cast<size_t>(p)] += subtreeMass[b];
  }
  for (int j = 0; j < n; ++j) {
    if (!(subtreeMass[static_cast<size_t>(j)] > 0)) {
      refuse(d, jointText(d, j) + " moves no mass (link '" +
                    d.joints[static_cast<size_t>(j)].childLink +
                    "' and everything it carries are massless): its row of the mass matrix M is "
                    "zero, M is singular");
    }
  }
}

// ---- Conversions ----

Vec3 toSimbody(const ::Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }

// Exactly the identity where the Eigen transform has an identity rotation (the arm's frames),
// so that the Simbody system is bitwise the one the arm always built.
Transform toSimbody(const ::Eigen::Isometry3d& X) {
  const ::Eigen::Matrix3d R = X.linear();
  if (R == ::Eigen::Matrix3d::Identity()) return Transform(toSimbody(X.translation()));
  Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = R(i, k);
  return Transform(Rotation(m, true), toSimbody(X.translation()));
}

// Mass properties about the body origin in the body frame (Simbody's convention): the central
// inertia given in the body axes, shifted from the mass centre (shared/simbody-notes.md).
MassProperties massProperties(const RobotBody& b) {
  const ::Eigen::Matrix3d& I = b.inertiaAboutCom;
  const Vec3 com = toSimbody(b.com);
  const Inertia central(I(0, 0), I(1, 1), I(2, 2), (I(0, 1) + I(1, 0)) / 2,
                        (I(0, 2) + I(2, 0)) / 2, (I(1, 2) + I(2, 1)) / 2);
  return MassProperties(b.mass, com, central.shiftFromMassCenter(com, b.mass));
}

// A rotation R whose `axis` (z for a Pin, x for a Slider) is the joint axis a: F = X_PJ·R and
// M = R make the mobilizer's axis a in J and the child frame coincide with J at q = 0. The
// identity where a already is that axis (no rounding in the arm's frames).
Rotation axisFrame(const ::Eigen::Vector3d& a, CoordinateAxis axis) {
  const ::Eigen::Vector3d unit = a.normalized();
  const ::Eigen::Vector3d e = axis == XAxis ? ::Eigen::Vector3d::UnitX() : ::Eigen::Vector3d::UnitZ();
  if (unit == e) return Rotation();
  return Rotation(UnitVec3(toSimbody(unit)), axis);
}

// ---- Relinearisation (pure functions of M and the bias h = c + G) ----

// A's values for the fixed pattern [0 I; 0 −M⁻¹D]: column n + j holds row j (the identity, 1)
// and, for a damped joint j, rows n..2n−1 (−M⁻¹(:, j)·d_j), in that order.
void writeDampingBlock(const ::Eigen::MatrixXd& Minv, const std::vector<int>& damped,
                       const std::vector<double>& damping, ::Eigen::SparseMatrix<double>* A) {
  const ::Eigen::Index n = Minv.rows();
  for (size_t k = 0; k < damped.size(); ++k) {
    const int j = damped[k];
    double* v = A->valuePtr() + A->outerIndexPtr()[n + j];
    for (::Eigen::Index i = 0; i < n; ++i) v[1 + i] = -Minv(i, j) * damping[k];
  }
}

// M⁻¹ with Eigen's fixed-size closed-form inverse (n ≤ 4): the arithmetic the two-link arm's
// model always used, so its controller sees bitwise the same model; g = −M⁻¹h fixed-size too.
template <int N>
void invertFixed(const ::Eigen::MatrixXd& M, const ::Eigen::VectorXd& h, ::Eigen::MatrixXd* Minv,
                 ::Eigen::VectorXd* Minvh) {
  const ::Eigen::Matrix<double, N, N> m = M;
  const ::Eigen::Matrix<double, N, N> inv = m.inverse();
  const ::Eigen::Matrix<double, N, 1> hf = h;
  const ::Eigen::Matrix<double, N, 1> g = -inv * hf;
  // Entry by entry: a whole-matrix copy into the dynamic storage is vectorised by Eigen in a
  // way g++ cannot prove in bounds for N = 1 (-Warray-bounds).
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) (*Minv)(i, j) = inv(i, j);
    (*Minvh)[j] = g[j];
  }
}

}  // namespace

struct MultibodyPlant::Impl : detail::DerivativeSource {
  Impl(RobotDescription d, MultibodyPlantOptions o, const IntegratorSettings& s)
      : description(std::move(d)), options(std::move(o)), matter(system), forces(system) {
    const RobotDescription& D = description;
    const int n = D.numJoints();
    if (options.actuatedJoints.empty())
      for (int j = 0; j < n; ++j) options.actuatedJoints.push_back(j);

    // Bodies and mobilizers, parents first.
    mobods.resize(static_cast<size_t>(n));
    for (int j : buildOrder(D)) {
      const RobotJoint& J = D.joints[static_cast<size_t>(j)];
      const RobotBody& b = D.bodies[static_cast<size_t>(j)];
      MobilizedBody& parent =
          J.parentBody < 0 ? matter.updGround() : mobods[static_cast<size_t>(J.parentBody)];
      Body body;
      try {
        body = b.mass > 0 ? Body(Body::Rigid(massProperties(b))) : Body(Body::Massless());
      } catch (const std::exception& e) {
        refuse(D, bodyText(D, j) + ": Simbody refuses its mass properties: " + e.what());
      }
      const bool slider = J.type == RobotJointType::kPrismatic;
      const Rotation R = slider ? axisFrame(J.axis, XAxis) : axisFrame(J.axis, ZAxis);
      const Transform X_PF = toSimbody(J.X_PJ) * Transform(R);
      const Transform X_BM(R);
      if (slider) {
        mobods[static_cast<size_t>(j)] = MobilizedBody::Slider(parent, X_PF, body, X_BM);
      } else {
        mobods[static_cast<size_t>(j)] = MobilizedBody::Pin(parent, X_PF, body, X_BM);
      }
    }
    // Forces, in the order the two-link arm always added them (inputs, then the disturbance on
    // the same joints), then the dampers and gravity (which the arm has not).
    std::vector<MobilizedBodyIndex> channels;
    for (int j : options.actuatedJoints) {
      const MobilizedBody& m = mobods[static_cast<size_t>(j)];
      inputs.emplace_back(forces, m, MobilizerUIndex(0), 0.0);
      channels.push_back(m.getMobilizedBodyIndex());
    }
    disturbanceForce = new detail::DisturbanceMobilityForces(matter, std::move(channels),
                                                             forces.getMySubsystemIndex());
    disturbance = Force::Custom(forces, disturbanceForce);  // the subsystem owns it
    for (int j = 0; j < n; ++j) {
      const double c = D.joints[static_cast<size_t>(j)].damping;
      if (c == 0) continue;
      Force::MobilityLinearDamper(forces, mobods[static_cast<size_t>(j)], MobilizerUIndex(0), c);
      damped.push_back(j);
      damping.push_back(c);
    }
    hasGravity = options.gravity != ::Eigen::Vector3d::Zero();
    if (hasGravity) gravity = Force::Gravity(forces, matter, toSimbody(options.gravity));

    state = system.realizeTopology();
    system.realizeModel(state);
    for (int j = 0; j < n; ++j) {
      qIndex.push_back(mobods[static_cast<size_t>(j)].getFirstQIndex(state));
      uIndex.push_back(mobods[static_cast<size_t>(j)].getFirstUIndex(state));
    }
    scratch = state;

    // Work storage, sized once. Full-size zero inputs: with empty ones Simbody builds zero
    // vectors on every call.
    noMobilityForces.resize(n);
    noMobilityForces = 0;
    zeroUdot.resize(n);
    zeroUdot = 0;
    noBodyForces.resize(matter.getNumBodies());
    noBodyForces = SpatialVec(Vec3(0), Vec3(0));
    Msb.resize(n, n);
    residual.resize(n);
    generalized.resize(n);
    unitSpeed.resize(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      unitSpeed[static_cast<size_t>(k)].resize(n);
      unitSpeed[static_cast<size_t>(k)] = 0;
      unitSpeed[static_cast<size_t>(k)][k] = 1;
    }
    stationProduct.resize(1);
    stationJacobian.resize(1, n);
    M.setZero(n, n);
    Minv.setZero(n, n);
    h.setZero(n);
    Minvh.setZero(n);
    // Sized by a first factorisation (copying an LLT built with LLT(n) reads its unset status).
    llt.compute(::Eigen::MatrixXd::Identity(n, n));
    x.setZero(2 * n);

    // A's fixed pattern: the identity block, and the full −M⁻¹D column of every damped joint.
    A.resize(2 * n, 2 * n);
    std::vector<::Eigen::Triplet<double>> entries;
    for (int i = 0; i < n; ++i) entries.emplace_back(i, n + i, 1.0);
    const bool taylor = options.linearization == ModelLinearization::kTaylor;
    for (int c = 0; c < 2 * n; ++c) {
      const bool denseColumn = taylor || (c >= n && std::find(damped.begin(), damped.end(), c - n) != damped.end());
      if (denseColumn)
        for (int i = 0; i < n; ++i) entries.emplace_back(n + i, c, 0.0);
    }
    lastInput.setZero(static_cast<::Eigen::Index>(options.actuatedJoints.size()));
    if (taylor) {
      fdScratch = state;
      fdState.setZero(2 * n);
      fdPoint.setZero(2 * n);
      fdPlus.setZero(n);
      fdMinus.setZero(n);
      fdRhs.setZero(n);
      fdBase.setZero(n);
      Ataylor.setZero(2 * n, 2 * n);
    }
    A.setFromTriplets(entries.begin(), entries.end());
    A.makeCompressed();  // column n + j: row j, then rows n..2n−1 (writeDampingBlock)

    integ = std::make_unique<detail::SampleAndHoldIntegrator>(system, s, /*useInfinityNorm=*/false);
    // The operator path's storage (ForwardDynamics::kOperator; the System has no constraint and
    // no prescribed motion, which MersonStepper checks).
    heldInput.setZero(static_cast<::Eigen::Index>(options.actuatedJoints.size()));
    appliedMobility.resize(n);
    appliedBodies.resize(matter.getNumBodies());
    appliedBodies = SpatialVec(Vec3(0), Vec3(0));
    noParticles.resize(0);
    udot.resize(n);
    A_GB.resize(matter.getNumBodies());
    ydot.assign(static_cast<size_t>(2 * n), 0.0);
    operatorPath = (s.forwardDynamics == ForwardDynamics::kOperator ||
                    s.forwardDynamics == ForwardDynamics::kOperatorRealizedStages) &&
                   s.method == IntegratorMethod::kRungeKuttaMerson;
    {
      State probe = state;
      system.realize(probe, Stage::Instance);
      kinematicsOnly = detail::kinematicsOnlySuffices(matter, probe);
      if (hasGravity) gravityBodies = detail::GravityBodyForces(matter, gravity, probe);
    }
    if (operatorPath && s.forwardDynamics == ForwardDynamics::kOperator)
      matterStages = stagesFor(ForwardDynamics::kOperator);
    if (operatorPath) integ->setDerivativeSource(this);
  }

  // ydot = [q̇; u̇] at s for held input `input` (r): Simbody's forward-dynamics operator on the
  // forces the System's force elements would apply, summed in their order (inputs, disturbance,
  // dampers: 0 + u + d − c·q̇ per joint, Force::MobilityLinearDamper's −c·u; gravity's cached body
  // forces), after realizing the matter subsystem alone (detail/OperatorDynamics.h; gravity needs
  // the System at Stage::Position). q̇ = u (Pin and Slider).
  const Real* yDotWith(const State& s, const ::Eigen::VectorXd& input,
                       detail::MatterStages stages) {
    // With the kinematics-only stages, gravity's body forces come from the matter's kinematics
    // (detail::GravityBodyForces: Simbody's arithmetic, bitwise) and the System stays at
    // Instance; Simbody's own stages keep Force::Gravity's cache (the System to Position).
    const bool gravityByHand = hasGravity && stages == detail::MatterStages::kKinematicsOnly;
    detail::realizeMatterThroughDynamics(system, matter, s,
                                         /*systemToPosition=*/hasGravity && !gravityByHand, stages);
    // Raw pointers into the contiguous Vectors: SimTK element access is an out-of-line call per
    // element. applyOneMobilityForce(s, MobilizerUIndex(0), f, F) is F[that joint's u] += f
    // (MobilizedBody::updOneFromUPartition), written so here: the same sums in the same order.
    // Measured on the arm: 172.8 k -> 171.1 k instructions per sample.
    appliedMobility = 0;
    Real* F = appliedMobility.updContiguousScalarData();
    for (size_t k = 0; k < inputs.size(); ++k)
      F[uIndex[static_cast<size_t>(options.actuatedJoints[k])]] +=
          input[static_cast<::Eigen::Index>(k)];
    disturbanceForce->calcForce(s, appliedBodies, noParticles, appliedMobility);
    const Real* speeds = s.getU().getContiguousScalarData();
    for (size_t k = 0; k < damped.size(); ++k) {
      const int ju = uIndex[static_cast<size_t>(damped[k])];
      F[ju] += -damping[k] * speeds[ju];
    }
    const Vector_<SpatialVec>& bodies = !hasGravity ? appliedBodies
                                        : gravityByHand ? gravityBodies.calc(s)
                                                     : gravity.getBodyForces(s);
    matter.calcAccelerationIgnoringConstraints(s, appliedMobility, bodies, udot, A_GB);
    const int nu = s.getNU();
    const Real* a = udot.getContiguousScalarData();
    std::copy(speeds, speeds + nu, ydot.begin());
    std::copy(a, a + nu, ydot.begin() + nu);
    return ydot.data();
  }
  const Real* calcYDot(State& s) override { return yDotWith(s, heldInput, matterStages); }
  // The matter's stages for an operator path `how` (kOperator: kinematics only where that
  // suffices).
  detail::MatterStages stagesFor(ForwardDynamics how) const {
    return how == ForwardDynamics::kOperator && kinematicsOnly ? detail::MatterStages::kKinematicsOnly
                                                               : detail::MatterStages::kRealize;
  }
  void realizeVelocity(State& s) override { realizeFor(s, Stage::Velocity); }
  // Only a sinusoidal disturbance (non-zero amplitudes in its terms) reads the time.
  bool dependsOnTime(const State& s) const override {
    return detail::anyAmplitude(disturbanceForce->terms(), s);
  }

  // What the queries and a step's end state need realized: with the operator path, the matter
  // subsystem alone (and the System to Position for gravity's cached forces): Simbody's matter
  // queries check the matter's stage; with kRealize the whole System, as before.
  // With the kinematics-only stages the queries take gravity's body forces from
  // gravityBodies too (ownGravity()), so nothing but the potential energy needs the System at
  // Position, and the step's end state stays at Instance for the other subsystems (callgrind
  // per sample over `--duration 0.5`: ur5-circle's model 60.6 k -> 56.8 k instructions, the
  // cart-pole's Taylor model 301.4 k -> 264.2 k; the steps in detail/OperatorDynamics.h).
  void realizeFor(const State& s, Stage g) const {
    realizeFor(s, g, /*systemToPosition=*/hasGravity && !ownGravity());
  }
  void realizeFor(const State& s, Stage g, bool systemToPosition) const {
    if (operatorPath) {
      detail::realizeMatter(system, matter, s, g, systemToPosition, matterStages);
    } else {
      system.realize(s, g);
    }
  }

  // Gravity's body forces from detail::GravityBodyForces (bitwise Force::Gravity's) rather than
  // from Force::Gravity's cache, which needs the whole System at Stage::Position.
  bool ownGravity() const {
    return hasGravity && matterStages == detail::MatterStages::kKinematicsOnly;
  }
  const Vector_<SpatialVec>& gravityBodyForcesOf(const State& s) const {
    return ownGravity() ? gravityBodies.calc(s) : gravity.getBodyForces(s);
  }

  int n() const { return description.numJoints(); }

  void writeState(const ::Eigen::VectorXd& xs, State& s) const {
    Vector& q = s.updQ();
    Vector& u = s.updU();
    const int nj = n();
    for (int j = 0; j < nj; ++j) {
      q[qIndex[static_cast<size_t>(j)]] = xs[j];
      u[uIndex[static_cast<size_t>(j)]] = xs[nj + j];
    }
  }

  void readState() {
    const State& s = integ->getState();
    const Vector& q = s.getQ();
    const Vector& u = s.getU();
    const int nj = n();
    for (int j = 0; j < nj; ++j) {
      x[j] = q[qIndex[static_cast<size_t>(j)]];
      x[nj + j] = u[uIndex[static_cast<size_t>(j)]];
    }
  }

  void restart(const ::Eigen::VectorXd& x0, double t0) {
    state.setTime(t0);
    writeState(x0, state);
    for (Force::MobilityDiscreteForce& f : inputs) f.setMobilityForce(state, 0.0);
    heldInput.setZero();
    system.realize(state, Stage::Acceleration);
    integ->initialize(state);
    readState();
  }

  const State& current() const { return integ->getState(); }

  const State& scratchAt(const ::Eigen::VectorXd& xs, const std::string& what) const {
    MultibodyPlant::requireFiniteVector(xs, 2 * n(), what.c_str());
    writeState(xs, scratch);
    realizeFor(scratch, Stage::Velocity);
    return scratch;
  }

  // The state to evaluate x on: the simulated one when x is its state, else the scratch state.
  const State& stateFor(const ::Eigen::VectorXd& xs, const std::string& what) const {
    if (xs.size() == x.size() && xs == x) return current();
    return scratchAt(xs, what);
  }

  void requireFrame(int frame) const {
    const int nf = static_cast<int>(description.frames.size());
    if (frame < 0 || frame >= nf) {
      std::ostringstream msg;
      msg << options.name << ": frame index " << frame << " is not in [0, " << nf << ")";
      throw std::invalid_argument(msg.str());
    }
  }

  // M(q) in joint order into this->M.
  void massMatrixOf(const State& s) const {
    realizeFor(s, Stage::Position);
    matter.calcM(s, Msb);
    const int nj = n();
    for (int j = 0; j < nj; ++j)
      for (int i = 0; i < nj; ++i)
        M(i, j) = Msb(uIndex[static_cast<size_t>(i)], uIndex[static_cast<size_t>(j)]);
  }

  // Simbody's inverse-dynamics residual at zero acceleration, M·0 + c − (applied forces), into
  // this->h in joint order: with no applied force it is c = C(q, q̇) q̇; with gravity's body
  // forces it is c + G.
  void residualOf(const State& s, bool withGravity) const {
    realizeFor(s, Stage::Velocity);
    const Vector_<SpatialVec>& bodyForces =
        withGravity && hasGravity ? gravityBodyForcesOf(s) : noBodyForces;
    matter.calcResidualForceIgnoringConstraints(s, noMobilityForces, bodyForces, zeroUdot,
                                                residual);
    const int nj = n();
    for (int j = 0; j < nj; ++j) h[j] = residual[uIndex[static_cast<size_t>(j)]];
  }

  // G = −Jᵀ F_gravity (Simbody's system Jacobian transpose on gravity's body forces).
  ::Eigen::VectorXd gravityForcesOf(const State& s) const {
    const int nj = n();
    ::Eigen::VectorXd G = ::Eigen::VectorXd::Zero(nj);
    if (!hasGravity) return G;
    realizeFor(s, Stage::Position);
    matter.multiplyBySystemJacobianTranspose(s, gravityBodyForcesOf(s), generalized);
    for (int j = 0; j < nj; ++j) G[j] = -generalized[uIndex[static_cast<size_t>(j)]];
    return G;
  }

  // q̈ = M⁻¹(S u − (c + G) − D q̇) at the state xs (on fdScratch), into *qdd. Overwrites h, and
  // with newPositions M and llt (without, xs has the positions fdScratch and llt were last set at:
  // M does not depend on q̇, so only the speeds are written and c evaluated again).
  void accelerationAt(const ::Eigen::VectorXd& xs, const ::Eigen::VectorXd& u, ::Eigen::VectorXd* qdd,
                      bool newPositions = true) const {
    if (newPositions) {
      writeState(xs, fdScratch);
      massMatrixOf(fdScratch);
    } else {  // only the speeds: Simbody keeps the Position stage realized
      Vector& speeds = fdScratch.updU();
      for (int j = 0; j < n(); ++j) speeds[uIndex[static_cast<size_t>(j)]] = xs[n() + j];
    }
    residualOf(fdScratch, /*withGravity=*/true);
    const int nj = n();
    fdRhs = -h;
    for (size_t k = 0; k < options.actuatedJoints.size(); ++k)
      fdRhs[options.actuatedJoints[k]] += u[static_cast<::Eigen::Index>(k)];
    for (size_t k = 0; k < damped.size(); ++k) fdRhs[damped[k]] -= damping[k] * xs[nj + damped[k]];
    if (newPositions) {
      llt.compute(M);
      if (llt.info() != ::Eigen::Success)
        throw std::runtime_error(options.name + ": the mass matrix is not positive definite at this state");
    }
    *qdd = fdRhs;
    llt.solveInPlace(*qdd);
  }

  // The Taylor model (ModelLinearization::kTaylor) at Simbody state s, u = lastInput.
  void taylorModelOf(const State& s, LinearModel* out) const {
    const int nj = n();
    const Vector& q = s.getQ();
    const Vector& qd = s.getU();
    for (int j = 0; j < nj; ++j) {
      fdState[j] = q[qIndex[static_cast<size_t>(j)]];
      fdState[nj + j] = qd[uIndex[static_cast<size_t>(j)]];
    }
    fdPoint = fdState;  // the expansion point (fdState is perturbed below)
    const ::Eigen::VectorXd& xs = fdPoint;
    // ε^(1/3) ≈ 6.1e-6: central differences balance truncation (h²) and rounding (ε/h).
    constexpr double kRelativeStep = 6.0554544523933395e-06;
    Ataylor.setZero();
    for (int i = 0; i < nj; ++i) Ataylor(i, nj + i) = 1.0;
    // The expansion point first: M⁻¹ for B, and llt at x's positions for the speed columns,
    // which need c (and D) only (measured: the cart-pole's model 40 → 31 µs per sample).
    accelerationAt(xs, lastInput, &fdBase);
    Minv.setIdentity();
    llt.solveInPlace(Minv);
    for (int c = 2 * nj - 1; c >= 0; --c) {  // speeds first (llt still at x), then positions
      const bool position = c < nj;
      const double step = kRelativeStep * (1.0 + std::abs(xs[c]));
      fdState = xs;
      fdState[c] = xs[c] + step;
      accelerationAt(fdState, lastInput, &fdPlus, position);
      fdState[c] = xs[c] - step;
      accelerationAt(fdState, lastInput, &fdMinus, position);
      Ataylor.block(nj, c, nj, 1) = (fdPlus - fdMinus) / (2.0 * step);
    }
    for (int c = 0; c < 2 * nj; ++c) {  // the fixed pattern: the identity and the lower half
      double* v = A.valuePtr() + A.outerIndexPtr()[c];
      const int count = A.outerIndexPtr()[c + 1] - A.outerIndexPtr()[c];
      for (int k = 0; k < count; ++k) v[k] = Ataylor(A.innerIndexPtr()[A.outerIndexPtr()[c] + k], c);
    }
    detail::assignSparse(A, &out->A);
    const int r = static_cast<int>(options.actuatedJoints.size());
    detail::zeroed(&out->B, 2 * nj, r);
    for (int k = 0; k < r; ++k)
      out->B.col(k).tail(nj) = Minv.col(options.actuatedJoints[static_cast<size_t>(k)]);
    // g = f(x, u) − A x − B u: the upper half (q̇ − I q̇) is exactly 0.
    detail::zeroed(&out->g, 2 * nj);
    out->g.tail(nj) = fdBase;
    out->g.tail(nj).noalias() -= Ataylor.bottomRows(nj) * xs;
    out->g.tail(nj).noalias() -= out->B.bottomRows(nj) * lastInput;
  }

  // A = [0 I; 0 −M⁻¹D], B = [0; M⁻¹S], g = [0; −M⁻¹(c + G)] at Simbody state s.
  void modelOf(const State& s, LinearModel* out) const {
    if (options.linearization == ModelLinearization::kTaylor) return taylorModelOf(s, out);
    massMatrixOf(s);
    residualOf(s, /*withGravity=*/true);
    const int nj = n();
    switch (nj) {
      case 1: invertFixed<1>(M, h, &Minv, &Minvh); break;
      case 2: invertFixed<2>(M, h, &Minv, &Minvh); break;
      case 3: invertFixed<3>(M, h, &Minv, &Minvh); break;
      case 4: invertFixed<4>(M, h, &Minv, &Minvh); break;
      default: {
        llt.compute(M);
        if (llt.info() != ::Eigen::Success) {
          throw std::runtime_error(options.name +
                                   ": the mass matrix is not positive definite at this state");
        }
        Minv.setIdentity();
        llt.solveInPlace(Minv);
        Minvh.noalias() = Minv * h;
        Minvh = -Minvh;
      }
    }
    writeDampingBlock(Minv, damped, damping, &A);
    detail::assignSparse(A, &out->A);
    const int r = static_cast<int>(options.actuatedJoints.size());
    detail::zeroed(&out->B, 2 * nj, r);
    for (int k = 0; k < r; ++k)
      out->B.col(k).tail(nj) = Minv.col(options.actuatedJoints[static_cast<size_t>(k)]);
    detail::zeroed(&out->g, 2 * nj);
    out->g.tail(nj) = Minvh;
  }

  // The frame's body (ground: an invalid index) and its origin in that body, m.
  Vec3 station(int frame) const {
    return toSimbody(description.frames[static_cast<size_t>(frame)].X_BF.translation());
  }
  int bodyOf(int frame) const { return description.frames[static_cast<size_t>(frame)].body; }

  ::Eigen::Vector3d framePositionOf(const State& s, int frame) const {
    requireFrame(frame);
    const int b = bodyOf(frame);
    if (b < 0) return description.frames[static_cast<size_t>(frame)].X_BF.translation();
    realizeFor(s, Stage::Position);
    const Vec3 p = mobods[static_cast<size_t>(b)].findStationLocationInGround(s, station(frame));
    return ::Eigen::Vector3d(p[0], p[1], p[2]);
  }

  // Simbody's station Jacobian JS (∂v/∂u; q̇ = u for Pin and Slider, so also ∂p/∂q). Up to 4
  // joints column by column, JS e_j through multiplyByStationJacobian (its many-station form,
  // with our preallocated one-entry output: the one-station form builds that vector per call);
  // above, formed at once by calcStationJacobian into a preallocated 1 × n Matrix_<Vec3>.
  // Measured (callgrind): arm 6.3 k instructions and 4 allocations by columns against 11.8 k and
  // 11 formed; UR5-like (n = 6) 22.6 k and 12 by columns against 16.4 k and 11 formed.
  void frameJacobianOf(const State& s, int frame, ::Eigen::MatrixXd* J) const {
    requireFrame(frame);
    const int nj = n();
    if (J->rows() != 3 || J->cols() != nj) J->resize(3, nj);
    const int b = bodyOf(frame);
    if (b < 0) {
      J->setZero();
      return;
    }
    realizeFor(s, Stage::Position);
    const MobilizedBodyIndex body = mobods[static_cast<size_t>(b)].getMobilizedBodyIndex();
    const Vec3 p = station(frame);
    const ArrayViewConst_<MobilizedBodyIndex> bodies(&body, &body + 1);
    const ArrayViewConst_<Vec3> stations(&p, &p + 1);
    const auto column = [&](int j, const Vec3& col) {
      (*J)(0, j) = col[0];
      (*J)(1, j) = col[1];
      (*J)(2, j) = col[2];
    };
    if (nj > kMaxColumnwiseJacobian) {
      matter.calcStationJacobian(s, bodies, stations, stationJacobian);
      for (int j = 0; j < nj; ++j) column(j, stationJacobian(0, uIndex[static_cast<size_t>(j)]));
      return;
    }
    for (int j = 0; j < nj; ++j) {
      matter.multiplyByStationJacobian(
          s, bodies, stations, unitSpeed[static_cast<size_t>(uIndex[static_cast<size_t>(j)])],
          stationProduct);
      column(j, stationProduct[0]);
    }
  }
  static constexpr int kMaxColumnwiseJacobian = 4;

  ::Eigen::Vector3d frameVelocityOf(const State& s, int frame) const {
    requireFrame(frame);
    const int b = bodyOf(frame);
    if (b < 0) return ::Eigen::Vector3d::Zero();
    realizeFor(s, Stage::Velocity);
    const Vec3 v = mobods[static_cast<size_t>(b)].findStationVelocityInGround(s, station(frame));
    return ::Eigen::Vector3d(v[0], v[1], v[2]);
  }

  double kineticEnergyOf(const State& s) const {
    realizeFor(s, Stage::Velocity);
    return matter.calcKineticEnergy(s);
  }

  // Σ m_b g_height(p_com,b): zero where every mass centre is at the height of the ground origin.
  double potentialEnergyOf(const State& s) const {
    if (!hasGravity) return 0.0;
    realizeFor(s, Stage::Position, /*systemToPosition=*/true);  // Force::Gravity's own cache
    return gravity.getPotentialEnergy(s);
  }

  RobotDescription description;
  MultibodyPlantOptions options;
  MultibodySystem system;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  std::vector<MobilizedBody> mobods;  // joint order (handles into matter)
  std::vector<Force::MobilityDiscreteForce> inputs;  // input order
  detail::DisturbanceMobilityForces* disturbanceForce = nullptr;  // owned by `disturbance`
  Force::Custom disturbance;  // InputDisturbance on the actuated joints, added to the inputs
  Force::Gravity gravity;     // empty handle without gravity
  mutable detail::GravityBodyForces gravityBodies;  // its body forces (ownGravity())
  bool hasGravity = false;
  std::vector<int> damped;        // joints with damping > 0
  std::vector<double> damping;    // their damping
  std::vector<int> qIndex, uIndex;  // Simbody's Q and U index of each joint
  std::unique_ptr<detail::SampleAndHoldIntegrator> integ;
  State state;            // template state for reset()
  mutable State scratch;  // for the *At() queries, never integrated
  // Simbody-side outputs, sized once (constructing a SimTK::Vector allocates).
  mutable Matrix Msb;
  mutable Vector residual, generalized;
  std::vector<Vector> unitSpeed;  // e_k in speed space, for the Jacobian's columns
  mutable Vector_<Vec3> stationProduct;   // JS e_k, one station
  mutable Matrix_<Vec3> stationJacobian;  // JS, one station (1 × n)
  Vector noMobilityForces, zeroUdot;
  Vector_<SpatialVec> noBodyForces;
  // Eigen-side work, sized once.
  mutable ::Eigen::MatrixXd M, Minv;
  mutable ::Eigen::VectorXd h, Minvh;
  mutable ::Eigen::LLT<::Eigen::MatrixXd> llt;
  mutable ::Eigen::SparseMatrix<double> A;
  ::Eigen::VectorXd x;
  ::Eigen::VectorXd lastInput;  // u held over the last sample (0 after reset), r
  // kTaylor's work storage, sized once.
  mutable State fdScratch;
  mutable ::Eigen::VectorXd fdState, fdPoint, fdPlus, fdMinus, fdRhs, fdBase;
  mutable ::Eigen::MatrixXd Ataylor;
  // ForwardDynamics::kOperator: the held input (also in the MobilityDiscreteForces, for
  // System::realize), the applied forces and the operator's outputs, sized once.
  bool operatorPath = false;
  // detail::kinematicsOnlySuffices() for this System, and the stages the operator path and the
  // queries realize (kKinematicsOnly with ForwardDynamics::kOperator where it suffices).
  bool kinematicsOnly = false;
  detail::MatterStages matterStages = detail::MatterStages::kRealize;
  ::Eigen::VectorXd heldInput;
  Vector appliedMobility, udot;
  Vector_<SpatialVec> appliedBodies, A_GB;  // appliedBodies stays zero (no element writes it)
  Vector_<Vec3> noParticles;
  std::vector<double> ydot;
  std::unique_ptr<State> derivativeScratch;  // derivativeAt()'s, made on first use
  // Messages of the size/finiteness checks, built once.
  std::string inputWhat, resetWhat, queryWhat;
};

MultibodyPlant::MultibodyPlant(RobotDescription description, MultibodyPlantOptions options,
                               IntegratorSettings settings)
    : Plant(settings) {
  validate(description, options);
  impl_ = std::make_unique<Impl>(std::move(description), std::move(options), settings_);
  Impl& a = *impl_;
  a.inputWhat = a.options.name + " input u (actuated joint forces)";
  a.resetWhat = a.options.name + " initial state x0";
  a.queryWhat = a.options.name + " query state x";
  // M at q = 0 must be positive definite (a massive subtree is necessary, not sufficient: a
  // point mass on its own joint's axis has no inertia about it). Name the joint that moves
  // least inertia: the largest component of the eigenvector of M's smallest eigenvalue.
  a.massMatrixOf(a.state);  // the template state, x = 0
  const ::Eigen::SelfAdjointEigenSolver<::Eigen::MatrixXd> eig(a.M);
  const double largest = eig.eigenvalues().cwiseAbs().maxCoeff();
  if (!(eig.eigenvalues()[0] > 1e-12 * largest)) {
    ::Eigen::Index j = 0;
    eig.eigenvectors().col(0).cwiseAbs().maxCoeff(&j);
    std::ostringstream msg;
    msg << "robot '" << a.description.name << "'";
    if (!a.description.source.empty()) msg << " (" << a.description.source << ")";
    msg << ": the mass matrix M is singular at q = 0 (smallest eigenvalue " << eig.eigenvalues()[0]
        << " of largest " << largest << "), mostly along " << jointText(a.description, int(j))
        << ": it moves no inertia about its own axis";
    throw std::invalid_argument(msg.str());
  }
  a.restart(::Eigen::VectorXd::Zero(2 * a.n()), 0.0);
}

MultibodyPlant::~MultibodyPlant() = default;
MultibodyPlant::MultibodyPlant(MultibodyPlant&&) noexcept = default;
MultibodyPlant& MultibodyPlant::operator=(MultibodyPlant&&) noexcept = default;

std::string MultibodyPlant::name() const { return impl_->options.name; }
int MultibodyPlant::numStates() const { return 2 * impl_->n(); }
int MultibodyPlant::numInputs() const {
  return static_cast<int>(impl_->options.actuatedJoints.size());
}
int MultibodyPlant::numJoints() const { return impl_->n(); }

void MultibodyPlant::reset(const ::Eigen::VectorXd& x0, double t0) {
  requireFiniteVector(x0, numStates(), impl_->resetWhat.c_str());
  if (!std::isfinite(t0))
    throw std::invalid_argument(impl_->options.name + " initial time t0 must be finite");
  impl_->restart(x0, t0);
  impl_->lastInput.setZero();
  t0_ = t0;
  k_ = 0;
}

void MultibodyPlant::step(const ::Eigen::VectorXd& u) {
  Impl& a = *impl_;
  requireFiniteVector(u, numInputs(), a.inputWhat.c_str());
  const double tNext = t0_ + static_cast<double>(k_ + 1) * settings_.sampleTime;
  detail::requireProgress(*a.integ, tNext);
  State& s = a.integ->updInputState();
  for (size_t k = 0; k < a.inputs.size(); ++k)
    a.inputs[k].setMobilityForce(s, u[static_cast<::Eigen::Index>(k)]);
  a.heldInput = u;
  a.integ->advanceSample(*this, k_, tNext, disturbance_, a.disturbanceForce->terms());
  ++k_;
  a.lastInput = u;
  a.readState();
}

const ::Eigen::VectorXd& MultibodyPlant::state() const { return impl_->x; }

void MultibodyPlant::model(LinearModel* out) const { impl_->modelOf(impl_->current(), out); }

void MultibodyPlant::modelAt(const ::Eigen::VectorXd& x, LinearModel* out) const {
  impl_->modelOf(impl_->scratchAt(x, impl_->queryWhat), out);
}

IntegratorStats MultibodyPlant::integratorStats() const { return impl_->integ->stats(); }

const RobotDescription& MultibodyPlant::description() const { return impl_->description; }
const MultibodyPlantOptions& MultibodyPlant::options() const { return impl_->options; }
const std::vector<int>& MultibodyPlant::actuatedJoints() const {
  return impl_->options.actuatedJoints;
}

::Eigen::MatrixXd MultibodyPlant::massMatrix() const {
  impl_->massMatrixOf(impl_->current());
  return impl_->M;
}
::Eigen::VectorXd MultibodyPlant::coriolis() const {
  impl_->residualOf(impl_->current(), false);
  return impl_->h;
}
::Eigen::VectorXd MultibodyPlant::gravityForces() const {
  return impl_->gravityForcesOf(impl_->current());
}
::Eigen::Vector3d MultibodyPlant::framePosition(int frame) const {
  return impl_->framePositionOf(impl_->current(), frame);
}
::Eigen::MatrixXd MultibodyPlant::frameJacobian(int frame) const {
  ::Eigen::MatrixXd J;
  impl_->frameJacobianOf(impl_->current(), frame, &J);
  return J;
}
::Eigen::Vector3d MultibodyPlant::frameVelocity(int frame) const {
  return impl_->frameVelocityOf(impl_->current(), frame);
}
double MultibodyPlant::kineticEnergy() const { return impl_->kineticEnergyOf(impl_->current()); }
double MultibodyPlant::potentialEnergy() const {
  return impl_->potentialEnergyOf(impl_->current());
}

::Eigen::MatrixXd MultibodyPlant::massMatrixAt(const ::Eigen::VectorXd& x) const {
  impl_->massMatrixOf(impl_->scratchAt(x, impl_->queryWhat));
  return impl_->M;
}
::Eigen::VectorXd MultibodyPlant::coriolisAt(const ::Eigen::VectorXd& x) const {
  impl_->residualOf(impl_->scratchAt(x, impl_->queryWhat), false);
  return impl_->h;
}
::Eigen::VectorXd MultibodyPlant::gravityForcesAt(const ::Eigen::VectorXd& x) const {
  return impl_->gravityForcesOf(impl_->scratchAt(x, impl_->queryWhat));
}
::Eigen::Vector3d MultibodyPlant::framePositionAt(const ::Eigen::VectorXd& x, int frame) const {
  return impl_->framePositionOf(impl_->scratchAt(x, impl_->queryWhat), frame);
}
::Eigen::MatrixXd MultibodyPlant::frameJacobianAt(const ::Eigen::VectorXd& x, int frame) const {
  ::Eigen::MatrixXd J;
  impl_->frameJacobianOf(impl_->scratchAt(x, impl_->queryWhat), frame, &J);
  return J;
}
::Eigen::Vector3d MultibodyPlant::frameVelocityAt(const ::Eigen::VectorXd& x, int frame) const {
  return impl_->frameVelocityOf(impl_->scratchAt(x, impl_->queryWhat), frame);
}
double MultibodyPlant::kineticEnergyAt(const ::Eigen::VectorXd& x) const {
  return impl_->kineticEnergyOf(impl_->scratchAt(x, impl_->queryWhat));
}
double MultibodyPlant::potentialEnergyAt(const ::Eigen::VectorXd& x) const {
  return impl_->potentialEnergyOf(impl_->scratchAt(x, impl_->queryWhat));
}

void MultibodyPlant::framePositionAndJacobianInto(const ::Eigen::VectorXd& x, int frame,
                                                  ::Eigen::Vector3d* p, ::Eigen::MatrixXd* J) const {
  const State& s = impl_->stateFor(x, impl_->queryWhat);
  *p = impl_->framePositionOf(s, frame);
  impl_->frameJacobianOf(s, frame, J);
}

::Eigen::VectorXd MultibodyPlant::derivativeAt(double t, const ::Eigen::VectorXd& x,
                                               const ::Eigen::VectorXd& u, long k,
                                               ForwardDynamics how) const {
  Impl& a = *impl_;
  requireFiniteVector(x, numStates(), a.queryWhat.c_str());
  requireFiniteVector(u, numInputs(), a.inputWhat.c_str());
  if (!a.derivativeScratch) a.derivativeScratch = std::make_unique<State>(a.state);
  State& s = *a.derivativeScratch;
  s.setTime(t);
  a.writeState(x, s);
  for (size_t i = 0; i < a.inputs.size(); ++i)
    a.inputs[i].setMobilityForce(s, u[static_cast<::Eigen::Index>(i)]);
  a.disturbanceForce->terms().write(s, disturbance_, k, t);
  const Real* f = nullptr;
  if (how != ForwardDynamics::kRealize) {
    f = a.yDotWith(s, u, a.stagesFor(how));
  } else {
    a.system.realize(s, Stage::Acceleration);
    f = s.getYDot().getContiguousScalarData();
  }
  const int nj = a.n(), nq = s.getNQ();
  ::Eigen::VectorXd xdot(2 * nj);
  for (int j = 0; j < nj; ++j) {
    xdot[j] = f[a.qIndex[static_cast<size_t>(j)]];
    xdot[nj + j] = f[nq + a.uIndex[static_cast<size_t>(j)]];
  }
  return xdot;
}

void MultibodyPlant::frameJacobianInto(const ::Eigen::VectorXd& x, int frame,
                                       ::Eigen::MatrixXd* J) const {
  impl_->frameJacobianOf(impl_->stateFor(x, impl_->queryWhat), frame, J);
}

}  // namespace dynamics
