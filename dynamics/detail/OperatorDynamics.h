// Internal (not installed): the realizations Simbody's forward-dynamics operator needs, and no
// others (issue 20).
//
// System::realize(Stage::Acceleration) on a MultibodySystem realizes four subsystems (the
// system's default one, the global force accumulator, the matter, the forces) through five
// stages, and every SimbodyMatterSubsystem stage re-fetches all its cache entries through
// dynamic_cast (SBStateDigest::fillThroughStage: a third of the arm's instructions). A plant
// whose forces are known data (held inputs, the disturbance, dampers, gravity) needs only the
// matter's kinematics: SimbodyMatterSubsystem::calcAccelerationIgnoringConstraints() checks
// that the *matter* subsystem is at Stage::Dynamics (its Dynamics cache entry), not the System,
// and takes the applied forces as arguments. So: the matter subsystem alone through Time,
// Position, Velocity and Dynamics, and the whole System to Position only when a force element
// needs it there (Force::Gravity's cached body forces check the System's stage).
//
// Measured (callgrind, Simbody 3.7, -O2/-O3) on one two-link arm evaluation at a fixed time
// (a standalone System like TwoLinkArm's, tried before choosing):
//   System::realize(Stage::Acceleration)                                71.4 k instr., 2 allocs
//   System::realize(Stage::Dynamics) + the operator on the System's forces  62.0 k,   7
//   System to Velocity + the operator                                  throws: the operator
//     reads the matter's Dynamics cache entry ("expected stage Dynamics, was Velocity")
//   System to Position, the global and matter subsystems by hand to Dynamics, our forces
//     written into the global force cache, the matter's own Stage::Acceleration  61.1 k, 2
//     (and udot is then readable only through State::updUDot(): dropped)
//   the matter alone through Dynamics + the operator (this file)           43.0 k,   7
//   the same with the System to Position first (needed with gravity)       48.9 k,   7
// The operator's 5 extra allocations are its own temporaries (a Vector and Array_s per call),
// not avoidable through the public API. The results are bitwise those of realize(Stage::
// Acceleration) at the same forces (the operator is what that realize calls for a tree without
// constraints; tests/dynamics/TestOperatorDynamics.cpp: 400 random states of four robots, and
// every scenario CSV, byte-identical).
// In lpctl (per 1 ms sample, callgrind over `arm-circle --duration 2`): the step 375.7 k
// instructions → 239.5 k with this; → 226.8 k with the step's end state and the plant's queries
// also realized matter-only (MultibodyPlant::Impl::realizeFor); → 220.5 k with the inner stages
// left at the step's start time when nothing depends on time (MersonStepper's
// DerivativeSource::dependsOnTime). The whole closed loop 411.5 k → 256 k; ur5-circle's step
// 582.8 k → 441.5 k, the point mass's 332.6 k → 180.1 k.
// MatterStages::kKinematicsOnly (below; issue 20, second round). With the matter alone realized,
// 38 % of the arm's step was still SBStateDigest::fillThroughStage (every matter stage and
// every kinematics call fills a digest: 6 per evaluation, ~2.5-3 k instructions each, mostly
// __dynamic_cast in the cache look-ups), and the stage bodies compute nothing on a tree without
// constraints, Motions, locks or quaternions (realizeSubsystemDynamicsImpl: 3.4 k, of which
// 3.0 k the digest and ~1 instruction per node). Position and Velocity through the public
// realizePositionKinematics()/realizeVelocityKinematics() and the stages advanced with
// State::advanceSubsystemToStage() leave 3 digests per evaluation (the two kinematics and the
// operator's). Callgrind per 1 ms sample over `lpctl arm-circle --duration 0.5` (toggle on
// MultibodyPlant::step): arm 222.0 k -> 172.8 k; the forces written straight into the applied
// Vector instead of through applyOneMobilityForce (the same sums) -> 171.1 k. With gravity
// (System to Position for Force::Gravity's cached body forces) the matter's kinematics first,
// then System::realize(Position) for the other subsystems only: ur5-circle 445.6 k -> 386.7 k,
// cartpole-balance 271.8 k -> 222.0 k (its Taylor model 342.0 k -> 303.9 k); the point mass
// (`mass`) 181.5 k -> 133.3 k. The whole arm-circle loop (app::runClosedLoop per sample)
// 258.5 k -> 207.5 k, arm-offset 651.8 k -> 596.4 k, arm-wall 847.3 k -> 796.3 k.
// Per arm evaluation now: position kinematics 7.2 k, velocity kinematics 5.9 k, the operator
// 19.0 k (calcTreeAccelerations 14.8 k with the articulated-body inertias 5.7 k; the handle's
// own temporaries, 3 Vectors and 2 arrays, 4.2 k).
// GravityBodyForces (below; issue 20, third round). With gravity, the UR5's step (386.7 k per
// sample) spent 24.4 k in System::realize(Position) for Force::Gravity's cache and 23.3 k in
// the cache itself (getBodyForces/ensureForceCacheValid; ~4.8 k and ~4.7 k per evaluation).
// The same body forces from the matter's kinematics, the System left at Instance on this path
// (derivatives, the step's end state and the queries; only the potential energy realizes it):
// callgrind per 1 ms sample over `lpctl SCENARIO --duration 0.5` (toggle on
// MultibodyPlant::step): ur5-circle 386.7 k -> 345.7 k -> 341.9 k with the MobilizedBody
// handles held (getMobilizedBody() is ~120 instructions a call, getBodyTransform() ~240: 6
// bodies x 5 evaluations), cartpole-balance 222.0 k -> 181.2 k; the arm (arm-wall 171.2 k) and
// the point mass (133.3 k) have no gravity and are unchanged. Whole loop per sample
// (app::runClosedLoop): ur5-circle 628.7 k -> 580.0 k, cartpole-balance 882.2 k -> 804.6 k.
// Where the arm's 171.2 k go now (per sample, 5 evaluations): the operator 94.9 k (its
// handle's 3 Vector and 2 Array_ temporaries ~15 k: VectorBase(int) alone is ~680
// instructions), position kinematics 35.8 k, velocity kinematics 29.7 k; of all these, the
// ~16 SBStateDigest fills 42.3 k; everything else (the stepper, the forces, the State writes)
// ~10 k. Looked at for the arm and not possible through the public API with bitwise results:
// sharing q-only work (the articulated-body inertias) between Merson stages (no two stages
// share q: stage 2's q differs from stage 1's by h²/18·u̇0); fewer digests (position and
// velocity kinematics have no combined public call, and the operator needs the matter's
// Dynamics stage); the operator's temporaries (the Rep's calcTreeAccelerations takes caller
// storage but its class is not in the installed headers); multiplyByMInv() on (f − c) (a
// different association from the articulated-body recursion: not bitwise).
// Tried and dropped: M column by column through multiplyByM on preallocated Vectors (bitwise
// calcM's columns): the arm's model 20.1 k -> 19.5 k only, because multiplyByM's handle builds
// 2 Vector temporaries per call (4 allocations per column against calcM's 3 n + 4: more for
// n = 6). Not available through the public API: the operator's handle temporaries (its Rep's
// calcTreeAccelerations takes caller arrays but is internal) and the residual's (10
// allocations, 4.8 k of its 10.4 k per arm model).
// Not pursued: fewer force elements or the inputs as plain data in one Force::Custom on the
// realize path (the whole GeneralForceSubsystem Dynamics stage is 5 k of the 67 k per
// evaluation; this path does not realize the force subsystem at all); linking with -z now
// (the 4 % of _dl_lookup_symbol_x in a whole-program profile is start-up relocation under
// _dl_relocate_object, ~47 M instructions once, none inside the step).
#pragma once

#include <Simbody.h>

#include <vector>

namespace dynamics::detail {

// How the matter subsystem's stages are realized (realizeMatter()).
enum class MatterStages {
  // Through Simbody's own Subsystem::Guts stage realizations (each fills an SBStateDigest:
  // ~2.5 k instructions of dynamic_cast'ed cache look-ups apiece, whatever the stage computes).
  kRealize,
  // Only the kinematics Simbody computes for a tree without constraints, prescribed motion,
  // locks or quaternions: SimbodyMatterSubsystem::realizePositionKinematics() and
  // realizeVelocityKinematics() (public, the same node sweeps realizeSubsystemPosition/
  // VelocityImpl call first), and State::advanceSubsystemToStage() for the rest. What the
  // skipped stage bodies would do for such a tree is nothing (Simbody 3.7's
  // SimbodyMatterSubsystemRep.cpp): Time: the nodes' and constraints' realizeTime (prescribed q);
  // Position, after the kinematics: prescribed u into the PresUPool, constraint position errors
  // and marking the ConstrainedPositionCache (an entry computed by Stage::Position, so valid
  // once the stage is advanced); Velocity likewise (prescribed/constraint velocity errors, the
  // ConstrainedVelocityCache); Dynamics: "Probably nothing to do here" (empty node
  // realizeDynamics, prescribed udot, constraints). Only when kinematicsOnlySuffices().
  kKinematicsOnly,
};

// True when MatterStages::kKinematicsOnly gives the matter everything its full stages would:
// no constraint, no Motion, no locked mobilizer, and no constraint or quaternion equations in
// the State (s at Stage::Instance or later).
inline bool kinematicsOnlySuffices(const SimTK::SimbodyMatterSubsystem& matter,
                                   const SimTK::State& s) {
  if (matter.getNumConstraints() != 0) return false;
  if (s.getNQErr() != 0 || s.getNUErr() != 0 || s.getNUDotErr() != 0) return false;
  for (SimTK::MobilizedBodyIndex b(1); b < matter.getNumBodies(); ++b) {
    const SimTK::MobilizedBody& mobod = matter.getMobilizedBody(b);
    if (mobod.hasMotion() || mobod.isLocked(s)) return false;
  }
  return true;
}

// realizeMatter(): the System to Instance (to Position when systemToPosition), then the matter
// subsystem alone through `upTo` (Time..Dynamics). Enough for SimbodyMatterSubsystem's
// kinematic queries and operators (calcM, the residual, station Jacobians, energies), which
// check the matter's stage. realizeMatterThroughDynamics(): what the operator needs.
// Preconditions: the matter subsystem has no constraints and no prescribed motion (the operator
// ignores constraints); for kKinematicsOnly, kinematicsOnlySuffices(). Each stage is a no-op
// when the subsystem is already there, so a later System::realize() skips the matter's stages
// and realizes only the others.
inline void realizeMatter(const SimTK::System& system, const SimTK::SimbodyMatterSubsystem& matter,
                          const SimTK::State& s, SimTK::Stage upTo, bool systemToPosition,
                          MatterStages how = MatterStages::kRealize) {
  using SimTK::Stage;
  const SimTK::SubsystemIndex m = matter.getMySubsystemIndex();
  if (how == MatterStages::kKinematicsOnly) {
    // Instance: a fresh copy of a template state may be at Model (a no-op otherwise).
    system.realize(s, Stage::Instance);
    if (s.getSubsystemStage(m) < Stage::Time) s.advanceSubsystemToStage(m, Stage::Time);
    if ((upTo >= Stage::Position || systemToPosition) &&
        s.getSubsystemStage(m) < Stage::Position) {
      matter.realizePositionKinematics(s);  // returns at once when q has not changed
      s.advanceSubsystemToStage(m, Stage::Position);
    }
    // The other subsystems to Position (gravity's body forces): System::realize skips the
    // matter's stages, which are already there.
    if (systemToPosition) system.realize(s, Stage::Position);
    if (upTo >= Stage::Velocity && s.getSubsystemStage(m) < Stage::Velocity) {
      matter.realizeVelocityKinematics(s);
      s.advanceSubsystemToStage(m, Stage::Velocity);
    }
    if (upTo >= Stage::Dynamics && s.getSubsystemStage(m) < Stage::Dynamics)
      s.advanceSubsystemToStage(m, Stage::Dynamics);
    return;
  }
  system.realize(s, systemToPosition ? Stage::Position : Stage::Instance);
  const SimTK::Subsystem::Guts& guts = matter.getSubsystemGuts();
  if (s.getSubsystemStage(m) < Stage::Time) guts.realizeSubsystemTime(s);
  if (upTo >= Stage::Position && s.getSubsystemStage(m) < Stage::Position)
    guts.realizeSubsystemPosition(s);
  if (upTo >= Stage::Velocity && s.getSubsystemStage(m) < Stage::Velocity)
    guts.realizeSubsystemVelocity(s);
  if (upTo >= Stage::Dynamics && s.getSubsystemStage(m) < Stage::Dynamics)
    guts.realizeSubsystemDynamics(s);
}

inline void realizeMatterThroughDynamics(const SimTK::System& system,
                                         const SimTK::SimbodyMatterSubsystem& matter,
                                         const SimTK::State& s, bool systemToPosition,
                                         MatterStages how = MatterStages::kRealize) {
  realizeMatter(system, matter, s, SimTK::Stage::Dynamics, systemToPosition, how);
}

// Force::Gravity's body forces from the matter's position kinematics alone (issue 20, third
// round). Force::Gravity::getBodyForces() refuses a State whose *System* stage is below
// Position, so a plant with gravity realized the whole System to Position for every derivative
// (System::realize: the default, global and force subsystems' Time and Position stages) and
// then filled Gravity's lazy force cache (~20 dynamic_cast'ed look-ups): per UR5 evaluation
// ~4.9 k + ~4.6 k instructions. This is the same computation on the same data, in the same
// operations as Simbody 3.7's Force::GravityImpl::ensureForceCacheValid() (Force_Gravity.cpp):
// gravity = g·d (getGravityVector()), and per body not excluded, with m and the mass centre
// p_CB from the body's mass properties and R_GB from its transform in Ground,
//   F_GB = SpatialVec(p_CB_G % (m·gravity), m·gravity),  p_CB_G = R_GB·p_CB,
// Ground and excluded bodies zero, all zero when g = 0. The SimTK expressions are the same
// inline templates, so the results are bitwise Simbody's (tests/dynamics/TestMatterStages.cpp
// on raw systems, TestOperatorDynamics.cpp on the robots, every scenario CSV).
// Preconditions: the gravity parameters (vector, excluded bodies) and the bodies' mass
// properties are those of the State given to the constructor (Instance stage data that the
// plants never change); calc() needs the matter's position kinematics (Stage::Position of the
// matter subsystem, or realizePositionKinematics()).
class GravityBodyForces {
 public:
  GravityBodyForces() = default;
  // s at Stage::Instance or later.
  GravityBodyForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::Force::Gravity& g,
                    const SimTK::State& s) {
    using namespace SimTK;
    gravity_ = g.getGravityVector(s);
    const int nb = matter.getNumBodies();
    forces_.resize(nb);
    forces_ = SpatialVec(Vec3(0), Vec3(0));
    const bool none = g.getMagnitude(s) == 0;
    for (MobilizedBodyIndex b(1); b < nb; ++b) {
      if (none || g.getBodyIsExcluded(s, b)) continue;  // stays zero, as Simbody precalculates
      const MobilizedBody& mobod = matter.getMobilizedBody(b);
      const MassProperties& mp = mobod.getBodyMassProperties(s);
      bodies_.push_back({&mobod, b, mp.getMass(), mp.getMassCenter()});
    }
  }
  // F_GB for every body (Ground first), valid until the next calc().
  const SimTK::Vector_<SimTK::SpatialVec>& calc(const SimTK::State& s) {
    using namespace SimTK;
    SpatialVec* F = &forces_[0];
    for (const Body& body : bodies_) {
      const Transform& X_GB = body.mobod->getBodyTransform(s);
      const Vec3 p_CB_G = X_GB.R() * body.p_CB;
      const Vec3 F_CB_G = body.mass * gravity_;
      F[body.index] = SpatialVec(p_CB_G % F_CB_G, F_CB_G);
    }
    return forces_;
  }

 private:
  struct Body {
    // The matter's own handle (fixed with the topology): SimbodyMatterSubsystem::
    // getMobilizedBody() is an out-of-line look-up of ~120 instructions per call.
    const SimTK::MobilizedBody* mobod;
    SimTK::MobilizedBodyIndex index;
    SimTK::Real mass;
    SimTK::Vec3 p_CB;  // mass centre in B
  };
  SimTK::Vec3 gravity_{0};
  std::vector<Body> bodies_;  // the bodies gravity acts on, in index order
  SimTK::Vector_<SimTK::SpatialVec> forces_;
};

}  // namespace dynamics::detail
